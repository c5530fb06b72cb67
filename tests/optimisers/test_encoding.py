"""The slot search space: sizes, symmetry, bounds around an initial solution."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.robot import build_robot
from tests.conftest import shared_file

R = build_robot(0)


def test_dimensions_match_the_dissertation():
    assert SlotEncoding(R, 3).dimension == 63  # 3 slots x (20 joints + delta)
    assert SlotEncoding(R, 5, symmetric=True).dimension == 55  # 5 x (10 + delta)
    assert SlotEncoding(R, 10).dimension == 210


def test_symmetric_decoding_mirrors_with_the_right_signs():
    enc = SlotEncoding(R, 1, symmetric=True)
    b = enc.decode(np.random.default_rng(0).uniform(0, 1, enc.dimension))
    t = b.slots[0].targets
    assert len(t) == 20
    assert t["rlj3"] == pytest.approx(t["llj3"])  # pitch: same
    assert t["rlj2"] == pytest.approx(-t["llj2"])  # roll: flips
    assert t["raj2"] == pytest.approx(-t["laj2"]) and t["raj3"] == pytest.approx(-t["laj3"])
    for j, v in t.items():
        lo, hi = R.joint[j].range_deg
        assert lo - 1e-9 <= v <= hi + 1e-9


def test_encode_decode_round_trip():
    enc = SlotEncoding(R, 4)
    x = np.random.default_rng(1).uniform(0, 1, enc.dimension)
    assert enc.encode(enc.decode(x)) == pytest.approx(x)


def test_init_file_bounds_are_the_search_radius_within_the_range():
    init = xml_io.load(shared_file("fcp", "behaviors", "slot", "r0", "Kick_Motion.xml"), R)
    enc = SlotEncoding(R, 99, init=init, search_radius=45.0)
    assert enc.slots == 2  # the init's own count
    # unlisted joints are not searched: slot 0 lists 7 joints, slot 1 six (+ one delta each)
    assert enc.dimension == 7 + 1 + 6 + 1
    k = enc.names.index("s0.llj3")
    assert (enc.lower[k], enc.upper[k]) == pytest.approx((-5.0, 85.0))  # 40 +- 45
    k = enc.names.index("s1.rlj1")
    assert (enc.lower[k], enc.upper[k]) == pytest.approx((-90.0, 0.0))  # -45 +- 45 (the range is [-90, 1])
    decoded = enc.decode(enc.initial())
    assert decoded.slots[0].targets["rlj3"] == pytest.approx(65.0)
    assert set(decoded.slots[0].targets) == set(init.slots[0].targets)


def test_bad_bounds_are_refused():
    with pytest.raises(ValueError, match="delta bounds"):
        SlotEncoding(R, 2, delta_min=0.5, delta_max=0.1)
