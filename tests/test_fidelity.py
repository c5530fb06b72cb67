"""``make fidelity`` in short, so that a physics change that breaks it fails CI: the faithful
preset stands as the server does and FC Portugal's r0 back get-up stands in replay."""

from __future__ import annotations

import pytest

from nao_lab.config import preset
from nao_lab.fidelity import measure
from tests.conftest import shared_file


def test_the_faithful_preset_replays_the_stand_and_the_r0_back_get_up():
    folder = shared_file("reference", "simspark_traces", "r0_stand.csv").parent
    results = measure(preset("sim", "pybullet"), types=[0], experiments=("stand", "getup_back"), folder=folder)
    stand, getup = results["stand"]["r0"], results["getup_back"]["r0"]
    # bench/fidelity.json: head +1.0 mm, joints 0.03 deg; the back get-up stands, head RMS 0.012 / 0.008 m
    assert abs(stand["head_height_error_m"]) < 0.003 and stand["joint_rms_deg"] < 0.1
    assert getup["server_stands"]
    for start in ("from_fall", "from_getup_zero"):
        assert getup[start]["stands"], start
        assert getup[start]["head_rms_m"] == pytest.approx(0.01, abs=0.01), start
