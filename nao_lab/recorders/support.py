"""What a legged motion's balance looks like from above, from an episode's records: the centre of
mass over the ground, the support polygon (the convex hull of the feet's corners on the ground),
and the footsteps (where and when each foot was put down). Pure functions of ``CycleRecord``s;
the Rerun episode (``recorders.rerun``) and the top-view plot (``plot_support``) draw them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nao_lab.recorders.records import CycleRecord

GROUND_GAP = 0.005  # m: a foot whose lowest corner is this close to the ground stands on it


def convex_hull(points: np.ndarray) -> np.ndarray:
    """The 2-D convex hull of ``points`` (n, 2), counter-clockwise, without repeating the first
    (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, float)))
    if len(pts) <= 2:
        return np.array(pts)

    def cross(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def inside(polygon: np.ndarray, p) -> bool:
    """Is ``p`` within the counter-clockwise convex ``polygon`` (on its edge counts)?"""
    n = len(polygon)
    if n < 3:
        return False
    for k in range(n):
        a, b = polygon[k], polygon[(k + 1) % n]
        if (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < -1e-12:
            return False
    return True


def centre_of_mass(masses: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """The mass-weighted mean of the bodies' centres (n, 3)."""
    m = np.asarray(masses, float)
    return (m[:, None] * np.asarray(positions, float)).sum(0) / m.sum()


def box_corners(centre: np.ndarray, rot: np.ndarray, half: np.ndarray) -> np.ndarray:
    """The 8 corners (8, 3) of a box of half extents ``half`` at ``centre`` turned by ``rot``."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    return centre + (signs * half) @ np.asarray(rot).T


@dataclass(frozen=True)
class Footstep:
    time: float  # s, when the foot was put down
    foot: str  # its body's name
    xy: tuple[float, float]  # m, the foot's centre on the ground, world


@dataclass(frozen=True)
class SupportTrack:
    """Per cycle of an episode: the centre of mass's ground point, the support polygon (empty in
    the air or lying) and whether the first is within the second; and the footsteps."""

    times: np.ndarray  # (T,) s
    com_xy: np.ndarray  # (T, 2) m
    polygons: list  # T arrays (k, 2) m
    over_support: np.ndarray  # (T,) bool
    steps: list  # Footstep, in order


def support_track(robot, records: list[CycleRecord], feet: tuple[str, ...] = ("lfoot", "rfoot")) -> SupportTrack:
    """The episode's balance from above (a NAO's records: its bodies' centres and rotations)."""
    names = [b.name for b in robot.bodies]
    masses = np.array([b.mass for b in robot.bodies])
    half = robot.box_half
    idx = {f: names.index(f) for f in feet if f in names}
    times, com, polygons, over, steps = [], [], [], [], []
    down_before = {f: False for f in idx}
    for r in records:
        c = centre_of_mass(masses, r.body_pos)
        corners = []
        for f, i in idx.items():
            box = box_corners(r.body_pos[i], r.body_rot[i], half[f])
            down = float(box[:, 2].min()) < GROUND_GAP
            if down:
                corners.append(box[box[:, 2] < GROUND_GAP + 0.01, :2])  # the corners on the ground
                if not down_before[f]:
                    steps.append(Footstep(float(r.time), f, (float(r.body_pos[i][0]), float(r.body_pos[i][1]))))
            down_before[f] = down
        hull = convex_hull(np.concatenate(corners)) if corners else np.zeros((0, 2))
        times.append(r.time)
        com.append(c[:2])
        polygons.append(hull)
        over.append(inside(hull, c[:2]))
    return SupportTrack(np.array(times), np.array(com).reshape(-1, 2), polygons, np.array(over, bool), steps)


def plot_support(out, track: SupportTrack, ball: np.ndarray | None, title: str):
    """A top view of one episode: each footstep (left blue, right red), the support polygon every
    half second, the centre of mass's path (green where it is over the polygon) and the ball's."""
    from pathlib import Path

    from nao_lab.plots import pyplot, save

    if not len(track.times):
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(11, 4.5))
    every = max(1, int(round(0.5 / max(1e-9, float(np.median(np.diff(track.times))) if len(track.times) > 1 else 0.02))))
    for k in range(0, len(track.polygons), every):
        poly = track.polygons[k]
        if len(poly) >= 3:
            ax.fill(poly[:, 0], poly[:, 1], color="0.85", zorder=0)
    for s in track.steps:
        ax.plot(*s.xy, marker="s", ms=5, color="tab:blue" if s.foot.startswith("l") else "tab:red", zorder=2)
    c = track.com_xy
    ax.scatter(c[:, 0], c[:, 1], s=3, c=np.where(track.over_support, "tab:green", "tab:orange"), zorder=3)
    if ball is not None and len(ball):
        ax.plot(ball[:, 0], ball[:, 1], color="black", lw=1, label="ball")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    share = 100 * float(track.over_support.mean())
    ax.set_title(f"{title}: {len(track.steps)} footsteps (left blue, right red); centre of mass over the support "
                 f"polygon (grey) in {share:.0f}% of cycles (green; orange: outside)", fontsize=9)
    return save(fig, Path(out))
