"""Margins of ours that the tasks subtract from the dissertation's rewards (not equations).

A skill that comes within a millimetre of a foul, or tilts far, fouls or falls in some noisy
trials; the count of those is too coarse a signal once most trials are clean, so the tasks can
charge how close each trial came instead.
"""

from __future__ import annotations

NO_BOXES_MET = -1.0  # m: the deepest-penetration record of an episode in which no collider boxes came near


def near_foul_mm(deepest: float, free_depth: float) -> float:
    """mm of self-penetration beyond ``free_depth`` (both m, beyond the pair's resting overlap); 0 for less."""
    return max(0.0, deepest - free_depth) * 1000.0
