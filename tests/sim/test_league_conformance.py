"""The league's physics in process is the league's server: one command stream, one trajectory.

The same stream (the robot and the ball placed by the monitor, a PD stand, a squat that falls,
a leg swung at the ball) played for 10 s on a real ``rcssservermj`` (``ServerLink``), on
rcsssmj's simulation stepped in a child of .venv/league (``InProcessLink``) and on the lean world
(``LeanLink``: no perception text, vision, audio or referee): every joint angle and speed, the
torso's position, orientation, gyro and accelerometer, as the server prints them, are the same
numbers on every cycle after the placement takes hold. The cycles before it may differ: the
server's world steps freely before the robot joins, and the first perception after a placement
still shows the sensors of the step before it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim.league_link import InProcessLink, LeanLink, ServerLink
from tests.conftest import needs_league_server

pytestmark = needs_league_server

CYCLES = 500  # 10 s
PLACED = 1  # the cycle whose reply carries the placement (applied at that cycle's end)
SETTLED = PLACED + 3  # from here on every cycle must match


def _command(layout, cycle: int) -> np.ndarray:
    """One cycle's (5, joints) command: stand at zero, from 3 s bend the knees and hips (the
    robot sits down and falls), from 6 s swing the right hip at the ball in front of it."""
    out = np.zeros((5, len(layout.joints)))
    squat = min(1.0, max(0.0, (cycle - 150) / 100))
    for k, name in enumerate(layout.joints):
        joint = name[2:]
        q = {"llj4": 60, "rlj4": 60, "llj1": -30, "rlj1": -30, "llj5": -30, "rlj5": -30}.get(joint, 0) * squat
        if cycle > 300 and joint == "rlj1":
            q = -30 + 40 * math.sin((cycle - 300) * 0.2)
        out[0, k] = q
        out[2:4, k] = (200, 5) if joint[1] == "l" else (20, 1)  # legs stiff enough to stand
    return out


def _play(link, spec, layout, text: bool) -> np.ndarray:
    seen = []
    with link:
        for cycle in range(CYCLES):
            got = link.perceive()
            seen.append(layout.perception(got) if text else got)
            if cycle == PLACED:
                link.monitor(f"(agent (unum 1) (team Left) (move3d -3 0 {spec.torso_height + 0.02:.3f} 1 0 0 0))".encode())
                link.monitor(b"(ball (pos -2.75 -0.1 0.11) (vel 0 0 0))")
            command = _command(layout, cycle)
            link.act(layout.commands(command) if text else command)
    return np.array(seen)


@pytest.fixture(scope="module")
def worlds():
    spec = read_league_robot("T1")
    lean = LeanLink("T1")
    layout = lean.layout
    return spec, layout, {"lean": _play(lean, spec, layout, text=False),
                          "in process": _play(InProcessLink("T1"), spec, layout, text=True),
                          "server": _play(ServerLink("T1"), spec, layout, text=True)}


@pytest.mark.parametrize("world", ["in process", "lean"])
def test_the_world_gives_the_servers_perceptions_to_the_last_digit(worlds, world):
    spec, layout, seen = worlds
    here, there = seen[world][SETTLED:], seen["server"][SETTLED:]
    assert here.shape == there.shape == (CYCLES - SETTLED, layout.size)
    assert layout.joints == tuple(f"q_{j.perceptor}" for j in spec.joints)
    readings = slice(layout.slices["q"].start, layout.size)  # not the time: the server's started earlier
    assert not np.isnan(here[:, readings]).any() and not np.isnan(there[:, readings]).any()
    differ = np.nonzero((here[:, readings] != there[:, readings]).any(axis=1))[0]
    assert differ.size == 0, f"{world}: first differing cycle {SETTLED + differ[0]}"


def test_the_stream_moves_the_robot_a_conformance_can_see(worlds):
    """A stream that left the robot still would pass the test above on two broken worlds."""
    _, layout, seen = worlds
    run = seen["lean"][SETTLED:]
    height = run[:, layout.slices["pos"]][:, 2]
    knee = run[:, layout.slices["q"]][:, layout.joints.index("q_rlj4")]
    assert height[:140].min() > 0.6 and height.min() < 0.3  # stood 3 s, then fell
    assert knee.max() - knee.min() > 30  # degrees
