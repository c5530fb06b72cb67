"""experiments/kick/hit.py, the README's measure of how hard a kick hits: it plays a file as
mode=evaluate does and finds the kicking foot's touch (it once hooked a method the slot tasks no
longer call and answered "never met the ball" for every kick)."""

from __future__ import annotations

import importlib.util

from nao_lab.paths import ROOT


def _hit():
    spec = importlib.util.spec_from_file_location("hit", ROOT / "experiments" / "kick" / "hit.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.hit


def test_the_committed_kick_meets_the_ball_with_its_right_foot():
    row = _hit()(str(ROOT / "experiments" / "kick" / "best_kick.xml"))
    assert row["touched_by"] == "rfoot"
    assert 1.0 < row["foot_mps"] < 6.2  # a swing, within the leg's kinematic bound (experiments/kick/reach.py)
    assert 0.5 < row["ratio"] < 2.0
    assert row["dx"] > 1.0
