"""The league's physics in process is the league's server: one command stream, one trajectory.

The same stream (the robot and the ball placed by the monitor, a PD stand, a squat that falls,
a leg swung at the ball) played on ``InProcessLink`` (rcsssmj's simulation stepped in a child of
.venv/league) and on ``ServerLink`` (a real ``rcssservermj``) for 10 s: every joint angle and
speed, the torso's position, orientation, gyro and accelerometer, as the server prints them, are
the same bytes on every cycle after the placement takes hold. The cycles before it differ by
design: the server's world steps freely before the robot joins, and the first perception after a
placement still shows the sensors of the step before it.
"""

from __future__ import annotations

import math

import pytest

from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim.league_link import InProcessLink, ServerLink
from nao_lab.sim.sexp import parse
from tests.conftest import needs_league_server

pytestmark = needs_league_server

CYCLES = 500  # 10 s
PLACED = 1  # the cycle whose reply carries the placement (applied at that cycle's end)
SETTLED = PLACED + 3  # from here on every cycle must match


def _stream(spec, cycle: int) -> bytes:
    """The commands of one cycle: stand at zero, from 3 s bend the knees and hips (the robot sits
    down and falls), from 6 s swing the right hip at the ball in front of it."""
    out = []
    squat = min(1.0, max(0.0, (cycle - 150) / 100))
    for j in spec.joints:
        q = {"llj4": 60, "rlj4": 60, "llj1": -30, "rlj1": -30, "llj5": -30, "rlj5": -30}.get(j.perceptor, 0) * squat
        if cycle > 300 and j.perceptor == "rlj1":
            q = -30 + 40 * math.sin((cycle - 300) * 0.2)
        gains = "200 5" if j.perceptor[1] == "l" else "20 1"  # legs stiff enough to stand
        out.append(f"({j.effector} {q:.2f} 0 {gains} 0)")
    return "".join(out).encode()


def _play(link, spec) -> list[bytes]:
    seen = []
    with link:
        for cycle in range(CYCLES):
            seen.append(link.perceive())
            if cycle == PLACED:
                link.monitor(f"(agent (unum 1) (team Left) (move3d -3 0 {spec.torso_height + 0.02:.3f} 1 0 0 0))".encode())
                link.monitor(b"(ball (pos -2.75 -0.1 0.11) (vel 0 0 0))")
            link.act(_stream(spec, cycle))
    return seen


def _proprioception(message: bytes) -> dict:
    out = {}
    for e in parse(message):
        if isinstance(e, list) and e and e[0] == b"HJ":
            fields = {f[0]: f[1] for f in e[1:]}
            out[fields[b"n"]] = (fields[b"ax"], fields[b"vx"])
        elif isinstance(e, list) and e and e[0] in (b"pos", b"quat", b"GYR", b"ACC"):
            out[e[0]] = tuple(e[2][1:])
    return out


@pytest.fixture(scope="module")
def both():
    spec = read_league_robot("T1")
    return spec, _play(InProcessLink("T1"), spec), _play(ServerLink("T1"), spec)


def test_the_in_process_world_gives_the_servers_perceptions_byte_for_byte(both):
    spec, here, there = both
    assert len(here) == len(there) == CYCLES
    for cycle in range(SETTLED, CYCLES):
        a, b = _proprioception(here[cycle]), _proprioception(there[cycle])
        assert len(a) == len(spec.joints) + 4, cycle
        assert a == b, f"cycle {cycle}: {[(k, a[k], b.get(k)) for k in a if a[k] != b.get(k)][:3]}"


def test_the_stream_moves_the_robot_a_conformance_can_see(both):
    """A stream that left the robot still would pass the test above on two broken worlds."""
    spec, here, _ = both
    height = [float(_proprioception(m)[b"pos"][2]) for m in here[SETTLED:]]
    knee = [float(_proprioception(m)[b"q_rlj4"][0]) for m in here[SETTLED:]]
    assert min(height[:140]) > 0.6 and min(height) < 0.3  # stood 3 s, then fell
    assert max(knee) - min(knee) > 30  # degrees
