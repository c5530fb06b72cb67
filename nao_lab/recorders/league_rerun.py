"""A league 2026 robot's episode in Rerun, drawn with its real shapes: the meshes its MJCF draws
it with (``LeagueRobotSpec.visuals``, the installed package's STL files), each at its place in
its body, the bodies where the lean world put them each cycle (``LeanLink(poses=True)``), the
ball, and the torso's height and every joint's angle as series."""

from __future__ import annotations

import numpy as np

from nao_lab.robot.league_robots import LeagueRobotSpec

_BALL = (255, 140, 0)


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    return np.concatenate([wxyz[..., 1:], wxyz[..., :1]], axis=-1)


def log_meshes(rec, spec: LeagueRobotSpec, robot: str) -> None:
    """Every mesh the MJCF draws the robot with, static, at its place under ``robot/<body>``
    (each body's entity then moves with its pose)."""
    import rerun as rr

    for k, v in enumerate(spec.visuals):
        path = f"{robot}/{v.body}/mesh{k}"
        rec.log(path, rr.Transform3D(translation=v.pos, quaternion=rr.Quaternion(xyzw=_xyzw(np.array(v.quat))),
                                     scale=v.scale), static=True)
        rec.log(path, rr.Asset3D(path=v.mesh), static=True)


def send_league_episode(rec, spec: LeagueRobotSpec, layout, perceptions: np.ndarray, root: str) -> None:
    """``perceptions``: (cycles, layout.size) from a lean world that reports body poses."""
    import rerun as rr  # the SDK's import only when recording

    if not layout.bodies:
        raise ValueError("a recording needs the bodies' poses: LeanLink(poses=True)")
    p = np.asarray(perceptions, dtype=float)
    cycles = len(p)
    index = [rr.TimeColumn("sim_time", duration=p[:, 0] - p[0, 0]), rr.TimeColumn("cycle", sequence=np.arange(cycles))]
    s = layout.slices
    pos = p[:, s["body_pos"]].reshape(cycles, -1, 3)
    quat = _xyzw(p[:, s["body_quat"]].reshape(cycles, -1, 4))
    robot = f"{root}/{spec.name}"
    for i, body in enumerate(layout.bodies):
        rec.send_columns(f"{robot}/{body}", indexes=index,
                         columns=rr.Transform3D.columns(translation=pos[:, i], quaternion=quat[:, i]))
    log_meshes(rec, spec, robot)
    rec.send_columns(f"{root}/ball", indexes=index, columns=rr.Points3D.columns(positions=p[:, s["ball"]]))
    rec.log(f"{root}/ball", rr.Points3D.from_fields(radii=0.11, colors=[_BALL]), static=True)
    rec.send_columns(f"{root}/series/torso_height", indexes=index,
                     columns=rr.Scalars.columns(scalars=p[:, s["pos"]][:, 2]))
    q = p[:, s["q"]]
    for j, name in enumerate(layout.joints):
        rec.send_columns(f"{root}/series/joints/{name.removeprefix('q_')}", indexes=index,
                         columns=rr.Scalars.columns(scalars=q[:, j]))
