"""The bench's workloads measure what they claim: every joint moves, nothing fouls, nobody falls."""

import numpy as np
import pytest

from nao_lab import bench
from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim import league_play
from nao_lab.sim.league_link import InProcessLink, Layout
from tests.conftest import needs_league_server


@pytest.mark.parametrize("preset", ["pybullet_fast", "mujoco"])
def test_sine_workload_moves_every_joint_without_fouls_or_falls(preset):
    settings = bench.preset("sim", preset)
    env, actions = bench._env_and_actions(settings, "sine", 400)
    env.reset(seed=0)
    swing = np.ptp(np.array(actions), axis=0)
    assert (swing > 2 * bench.SINE_AMPLITUDE * 0.9).all()  # every controlled joint swings ~ +-6 deg
    lowest = 1.0
    for a in actions:
        _, _, terminated, _, info = env.step(a)
        lowest = min(lowest, info["head_height"])
        assert not terminated
    assert env.sim.referee.colliding_cycles == 0
    assert lowest > 0.45
    env.close()


@needs_league_server
def test_the_league_workload_is_a_t1_standing():
    """The league table's workload: the T1 placed upright and held by PD at zero stays up 4 s
    (rcsssmj's own loop, the server's text)."""
    spec = read_league_robot("T1")
    layout = Layout.of(spec)
    zero = league_play.stance(spec, layout, "zero")
    assert not zero[0].any() and (zero[2] > 0).all()
    heights = []
    with InProcessLink("T1") as link:
        for cycle in range(200):
            heights.append(layout.perception(link.perceive())[layout.slices["pos"]][2])
            if cycle == 0:
                link.monitor(league_play.placement(spec))
            link.act(layout.commands(zero))
    assert min(heights[5:]) > 0.6


@needs_league_server
def test_the_league_worlds_own_bench_sees_the_t1_standing():
    """``league_world.py --bench`` reports whether its T1 stayed up (read from the layout's torso
    position: it once read the ball's x there and said "fallen" of a standing robot)."""
    import json
    import subprocess

    from nao_lab.sim.league_link import WORLD_PROGRAM, league_python

    spec = read_league_robot("T1")
    layout = Layout.of(spec)
    stand = layout.commands(league_play.stance(spec, layout, "zero"))
    run = subprocess.run([str(league_python()), str(WORLD_PROGRAM), "--bench", "100", stand.decode(),
                          league_play.placement(spec).decode()], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    result = json.loads(run.stdout.strip().splitlines()[-1])
    assert result["standing"] is True and result["lean_loop_cycles_per_s"] > 0
