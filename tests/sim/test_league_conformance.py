"""The league's physics in process is the league's server: one command stream, one trajectory.

The same stream (the robot placed by the monitor, a PD stand, the ball rolled at its foot by the
monitor, a leg swung, the robot laid on its back by the monitor and a get-up attempt) played for 10 s on a real ``rcssservermj`` (``ServerLink``), on
rcsssmj's simulation stepped in a child of .venv/league (``InProcessLink``) and on the lean world
(``LeanLink``: no perception text, vision, audio or referee): every joint angle and speed, the
torso's position, orientation, gyro and accelerometer, as the server prints them, are the same
numbers on every cycle after the placement takes hold. The cycles before it may differ: the
server's world steps freely before the robot joins, and the first perception after a placement
still shows the sensors of the step before it.
"""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim import league_play
from nao_lab.sim.league_link import InProcessLink, LeanLink, ServerLink
from tests.conftest import needs_league_server

pytestmark = needs_league_server

CYCLES = 500  # 10 s
PLACED = 1  # the cycle whose reply carries the first placement (applied at that cycle's end)
SETTLED = PLACED + 3  # from here on every cycle must match
ROLLED = 50  # the cycle whose reply rolls the ball at the standing robot's right foot
KICK = (100, 175)  # cycles: the right leg drawn back, then swung
LAID = 175  # the cycle whose reply lays the robot on its back; then a get-up attempt


def _ramp(cycle: int, start: int, end: int) -> float:
    return min(1.0, max(0.0, (cycle - start) / (end - start)))


def _command(layout, cycle: int) -> np.ndarray:
    """One cycle's (5, joints) command: stand for 2 s (the ball, rolled at the right foot, bounces
    off it); a swing of the right leg (hip and knee drawn back over 0.4 s, then swung through in
    0.2 s); then, laid on its back by the monitor, a get-up attempt (legs tucked, arms pushed)."""
    out = np.zeros((5, len(layout.joints)))
    back, swing = _ramp(cycle, 100, 120), _ramp(cycle, 125, 135)
    tuck, push = _ramp(cycle, 200, 300), _ramp(cycle, 300, 450)
    for k, name in enumerate(layout.joints):
        joint = name[2:]
        q = 0.0
        if cycle < LAID:
            if joint == "rlj1":
                q = 25 * back - 85 * swing  # hip pitch: back, then forward
            elif joint == "rlj4":
                q = 70 * back - 70 * swing  # knee: bent, then straightened as it swings
        else:
            q = {"llj1": -90 * tuck, "rlj1": -90 * tuck, "llj4": 120 * tuck, "rlj4": 120 * tuck,
                 "laj1": 60 * push, "raj1": 60 * push, "tj1": 0.0}.get(joint, 0.0)
        out[0, k] = q
        out[2:4, k] = (200, 5) if joint[1] == "l" else (40, 2)  # legs stiff enough to stand
    return out


def _play(link, spec, layout, text: bool) -> np.ndarray:
    seen = []
    with link:
        for cycle in range(CYCLES):
            got = link.perceive()
            seen.append(layout.perception(got) if text else got)
            if cycle == PLACED:
                link.monitor(league_play.placement(spec))
                link.monitor(b"(ball (pos 0 3 0.11) (vel 0 0 0))")  # out of the way
            if cycle == ROLLED:  # the ball rolled at the right foot: it bounces off
                link.monitor(b"(ball (pos -2.2 -0.1 0.11) (vel -2.5 0 0))")
            if cycle == LAID:
                link.monitor(league_play.placement(spec, "back"))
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
    # every reading but the time (the server's world started earlier) and the lean world's ball (no perception)
    readings = slice(layout.slices["q"].start, layout.slices["pos"].stop)
    assert not np.isnan(here[:, readings]).any() and not np.isnan(there[:, readings]).any()
    differ = np.nonzero((here[:, readings] != there[:, readings]).any(axis=1))[0]
    assert differ.size == 0, f"{world}: first differing cycle {SETTLED + differ[0]}"


def test_the_stream_stands_kicks_and_tries_to_get_up(worlds):
    """A stream that left the robot still would pass the test above on two broken worlds."""
    _, layout, seen = worlds
    run = seen["lean"]
    height = run[:, layout.slices["pos"]][:, 2]
    hip = run[:, layout.slices["q"]][:, layout.joints.index("q_rlj1")]
    ball = run[:, layout.slices["ball"]]
    assert height[SETTLED:KICK[0]].min() > 0.6  # stood
    assert hip[KICK[0]:KICK[1]].max() > 15 and hip[KICK[0]:KICK[1]].min() < -30  # drawn back, swung through
    nearest = ROLLED + int(np.argmin(ball[ROLLED + 2:KICK[0], 0])) + 2
    assert ball[nearest, 0] < -2.6 and ball[KICK[0], 0] > ball[nearest, 0] + 0.05  # it reached the foot and bounced
    assert height[LAID + 3] < 0.3  # laid down
    knee = run[:, layout.slices["q"]][:, layout.joints.index("q_llj4")]
    assert knee[LAID + 100:].max() > 90  # the legs tucked in the attempt
