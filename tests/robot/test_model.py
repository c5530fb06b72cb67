"""The NAO model against the league's numbers (fact sheet and FC Portugal's robot files)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

from nao_lab.robot import build_robot
from tests.conftest import shared_file


def test_type0_mass_and_zero_pose_heights():
    r = build_robot(0)
    assert r.total_mass == pytest.approx(4.6071, abs=1e-6)
    assert r.torso_height_zero_pose == pytest.approx(0.385, abs=1e-9)
    assert r.head_height_zero_pose == pytest.approx(0.54, abs=1e-9)


@pytest.mark.parametrize("type_id, joints", [(0, 22), (1, 22), (2, 22), (3, 22), (4, 24)])
def test_every_type_builds(type_id, joints):
    r = build_robot(type_id)
    assert len(r.joints) == joints
    assert len(r.controlled_joints) == joints - 2
    assert r.total_mass == pytest.approx(4.6071, abs=1e-6)  # the types redistribute, never add, mass


def test_unknown_type_is_refused():
    with pytest.raises(ValueError, match="types 0..4"):
        build_robot(7)


def test_type_specific_facts():
    assert build_robot(2).joint["llj5"].max_speed == pytest.approx(8.80667)
    assert build_robot(2).joint["rlj6"].max_speed == pytest.approx(3.47234)
    assert build_robot(0).joint["llj5"].max_speed == pytest.approx(6.1395)
    assert build_robot(0).joint["laj1"].max_speed == pytest.approx(6.139545, abs=1e-6)
    assert "llj7" in build_robot(4).joint and "llj7" not in build_robot(0).joint


def _sheet():
    return yaml.safe_load(shared_file("reference", "nao_model.yaml").read_text())


def test_bodies_match_the_fact_sheet():
    sheet = _sheet()
    r = build_robot(0)
    for part in sheet["body_parts"]:
        b = r.body[part["name"]]
        assert b.mass == pytest.approx(part["mass"], rel=1e-9), part["name"]
        assert b.centre == pytest.approx(tuple(part["centre_urdf"]), abs=1e-9), part["name"]
        assert b.collider == part["has_collider"], part["name"]
        assert b.inertia == pytest.approx(tuple(part["inertia_diag_urdf_about_centre"]), rel=1e-3), part["name"]
        if part["geometry"]["type"] == "box":
            assert b.size == pytest.approx(tuple(part["geometry"]["size_urdf_xyz"])), part["name"]


def test_joints_match_the_fact_sheet():
    sheet = _sheet()
    r = build_robot(0)
    for spec in sheet["joints"]["list"]:
        j = r.joint[spec["perceptor"]]
        assert j.fcp_id == spec["fcp_id"] and j.index == spec["fcp_array_index"]
        assert (j.parent, j.child) == (spec["parent"], spec["child"])
        assert j.anchor == pytest.approx(tuple(spec["anchor_urdf"]), abs=1e-9), j.name
        assert j.axis == pytest.approx(tuple(spec["axis_urdf"]), abs=1e-5), j.name
        assert j.range_deg == pytest.approx((spec["min_deg"], spec["max_deg"])), j.name
        assert j.max_speed == pytest.approx(spec["max_speed_rad_per_s"], abs=1e-4), j.name
        assert j.max_torque == spec["max_torque_Nm"]
    toe = {t["perceptor"]: t for t in sheet["joints"]["toe_joints_type4"]["list"]}
    r4 = build_robot(4)
    for name, spec in toe.items():
        j = r4.joint[name]
        ankle = np.array(r4.body[name[0] + "ankle"].centre)
        assert np.array(j.anchor) - ankle == pytest.approx(spec["anchor_rel_ankle_urdf"], abs=1e-6)
        assert j.axis == pytest.approx(tuple(spec["axis_urdf"]))


@pytest.mark.parametrize("type_id", range(5))
def test_anchors_match_fcp_robot_files(type_id):
    """FC Portugal's nao<N>.xml gives each hinge's anchor relative to two bodies.

    FCP writes anchors with x = left and y = forward (its reader swaps them), i.e. URDF (y, x, z).
    """
    root = ET.parse(shared_file("fcp", "world", "commons", "robots", f"nao{type_id}.xml")).getroot()
    r = build_robot(type_id)
    checked = 0
    for joint in root.iter("joint"):
        name = joint.get("perceptor")
        if name not in r.joint or name in ("hj2", "llj6", "rlj6"):
            continue  # FCP moves these anchors by 5 mm (fact sheet notes): the rsg is authoritative
        j = r.joint[name]
        mass = {p.get("name"): float(p.get("mass")) for p in root.iter("bodypart")}
        assert r.body[j.child].mass == pytest.approx(mass[j.child], abs=1e-3)
        for anchor in joint.iter("anchor"):
            fx, fy, fz = (float(anchor.get(k)) for k in "xyz")
            rel = (fy, fx, fz)
            centre = np.array(r.body[anchor.get("part")].centre)
            assert centre + rel == pytest.approx(j.anchor, abs=1e-6), (name, anchor.get("part"))
            checked += 1
    assert checked >= 30


def test_mirror_signs_follow_the_ranges():
    """A mirrored joint's range is its partner's range times the sign (roll and yaw joints flip)."""
    r = build_robot(0)
    flips = {n for n, (_, s) in r.mirror.items() if s < 0 and n[0] == "l"}
    assert flips == {"llj2", "llj6", "laj2", "laj3", "laj4"}
    for name, (other, sign) in r.mirror.items():
        lo, hi = r.joint[name].range_deg
        mirrored = sorted((sign * lo, sign * hi))
        assert mirrored == pytest.approx(sorted(r.joint[other].range_deg)), name


def test_summary_lists_every_joint():
    text = build_robot(0).summary()
    assert "4.6071 kg" in text and "head centre 0.540 m" in text
    assert all(name in text for name in build_robot(0).joint_names)
    assert math.isclose(build_robot(0).head_height_zero_pose, 0.54)


def _twin(name: str) -> str:
    return {"l": "r", "r": "l"}[name[0]] + name[1:]


@pytest.mark.parametrize("type_id", range(5))
def test_every_type_is_a_mirror_image_and_a_physical_body(type_id):
    """Without ../shared: what the league's robot files imply whatever their numbers. Left and
    right are mirror images in y (URDF y = left): each side's body has its twin's mass, size and
    centre, each hinge its twin's anchor and bodies; every body has a positive mass and an inertia
    a rigid body can have (positive, each moment at most the sum of the other two)."""
    r = build_robot(type_id)
    for name, b in r.body.items():
        assert b.mass > 0, name
        i = np.array(b.inertia)
        assert (i > 0).all() and (i <= i.sum() - i + 1e-12).all(), name
        if name[0] in "lr" and _twin(name) in r.body:
            t = r.body[_twin(name)]
            assert t.mass == b.mass and t.size == b.size, name
            assert t.centre == pytest.approx((b.centre[0], -b.centre[1], b.centre[2]), abs=1e-12), name
    for name, j in r.joint.items():
        if name[0] not in "lr":
            continue
        t = r.joint[_twin(name)]
        assert (t.parent, t.child) == (_twin(j.parent) if j.parent[0] in "lr" else j.parent, _twin(j.child)), name
        assert t.anchor == pytest.approx((j.anchor[0], -j.anchor[1], j.anchor[2]), abs=1e-12), name
        assert r.mirror[name][0] == t.name
