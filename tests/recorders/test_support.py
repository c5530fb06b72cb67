"""Balance from above: the hull, the centre of mass and the footsteps, against hand-worked cases and
a real walk."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.behaviours.gait import GaitBehaviour
from nao_lab.config import preset
from nao_lab.recorders.support import box_corners, centre_of_mass, convex_hull, inside, support_track
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.tasks.walk import WalkSettings


def test_the_hull_drops_inner_points_and_inside_holds_its_edges():
    square = np.array([[0, 0], [2, 0], [2, 2], [0, 2], [1, 1], [0.5, 1.5]], float)
    hull = convex_hull(square)
    assert len(hull) == 4 and {tuple(p) for p in hull} == {(0, 0), (2, 0), (2, 2), (0, 2)}
    assert inside(hull, (1, 1)) and inside(hull, (2, 1)) and not inside(hull, (2.1, 1))
    assert not inside(convex_hull(np.array([[0, 0], [1, 1]], float)), (0.5, 0.5))  # a line holds nothing


def test_the_centre_of_mass_weighs_the_bodies_and_a_box_has_its_corners():
    c = centre_of_mass([1.0, 3.0], [[0, 0, 0], [4, 0, 2]])
    assert c == pytest.approx([3.0, 0.0, 1.5])
    turned = np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]], float)  # 90 degrees about z
    corners = box_corners(np.array([1.0, 0, 0.01]), turned, np.array([0.08, 0.04, 0.01]))
    assert corners[:, 0].max() == pytest.approx(1.04) and corners[:, 1].max() == pytest.approx(0.08)
    assert corners[:, 2].min() == pytest.approx(0.0)


class _Keep:
    def __init__(self):
        self.records = []

    def on_reset(self, r):
        self.records = [r]

    def after_step(self, r):
        self.records.append(r)

    def on_episode_end(self, r):
        pass


def test_a_walk_puts_its_feet_down_in_turn_and_standing_holds_the_mass_over_the_feet():
    spec = WorldSpec(0, preset("sim", "mujoco"), RefereeSettings(), ServerSettings(), WalkSettings(distance=1.0,
                                                                                                    timeout=3.0), None)
    ev = SerialEvaluator(spec)
    keep = _Keep()
    ev.task.env.hooks.subscribe(keep)
    ev.task.run(GaitBehaviour({"sway": 6.0}), seed=0)
    track = support_track(ev.task.env.robot, keep.records)
    ev.close()
    assert track.over_support[0]  # standing still at the start: the mass is over the feet
    feet = [s.foot for s in track.steps]
    assert len(feet) >= 8  # 3 s at 0.5 s a stride: a dozen
    later = feet[2:]
    assert sum(a != b for a, b in zip(later, later[1:])) >= 0.8 * (len(later) - 1)  # left, right, left ...
    xs = [s.xy[0] for s in track.steps]
    assert xs[-1] - xs[0] > 0.2  # forward
