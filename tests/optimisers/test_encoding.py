"""The slot search space: sizes, symmetry, bounds around an initial solution."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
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
    with pytest.raises(ValueError, match=r"behaviour.slots=1 is fewer than the 2 slots"):  # never raised silently
        SlotEncoding(R, 1, init=init, search_radius=45.0)
    enc = SlotEncoding(R, 2, init=init, search_radius=45.0)
    assert enc.slots == 2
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


def test_search_all_joints_pads_slots_and_centres_unlisted_joints_on_what_they_carry():
    robot = build_robot(0)
    init = SlotBehaviour((Slot(0.2, {"rlj3": 40.0}), Slot(0.1, {"rlj4": -10.0})))
    start = {j: 0.0 for j in robot.joint_names} | {"llj3": 30.0, "rlj3": 30.0}
    enc = SlotEncoding(robot, 3, init=init, search_radius=45.0, delta_min=0.04, delta_max=0.5,
                       search_all=True, start=start)
    assert enc.slots == 3 and enc.dimension == 3 * 21  # 20 joints + delta per slot
    b = enc.decode(enc.initial())
    assert b.slots[0].targets["rlj3"] == pytest.approx(40.0)
    assert b.slots[0].targets["llj3"] == pytest.approx(30.0)  # from the stance
    assert b.slots[1].targets["rlj3"] == pytest.approx(40.0)  # carried from slot 1
    assert b.slots[1].targets["rlj4"] == pytest.approx(-10.0)
    assert b.slots[2].targets["rlj4"] == pytest.approx(-10.0)  # the added slot starts as a hold
    assert b.slots[2].delta == pytest.approx(0.27)  # the middle of the delta bounds
    i = enc.names.index("s1.llj3")  # an unlisted joint is searched within 45 deg of what it carries
    assert (enc.lower[i], enc.upper[i]) == pytest.approx((-15.0, 75.0))
    listed_only = SlotEncoding(robot, 2, init=init, search_radius=45.0)
    assert listed_only.dimension == 2 * 2  # one joint + delta per slot
