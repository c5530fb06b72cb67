"""Small statistics shared by the tasks' summaries.

The Wilson interval is written here rather than taken from scipy (``binomtest(...).proportion_ci
(method="wilson")``): scipy 1.17.1's wheel is 35 MB, for ten lines that a test checks against a
hand-worked interval."""

from __future__ import annotations

import math


def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95% Wilson score interval of a success proportion."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def finite_mean(values) -> float | None:
    """The mean of the finite values; None where there are none (the league server's kick trials
    have no fitness: it reports no contacts), rather than numpy's warning and a NaN."""
    finite = [float(v) for v in values if math.isfinite(v)]
    return sum(finite) / len(finite) if finite else None
