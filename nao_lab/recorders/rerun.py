"""Rerun recordings (``recorder=rerun``): episodes drawn from the robot's own model, time series,
fouls as events, and an optimisation's fitness curves.

One recording per run. Each recorded episode is a subtree ``episodes/<label>`` (``gen_0005``,
``result``, ``replay_0``): the robot's bodies drawn from its model (collider boxes, the neck's
capsule, the head's sphere; the mass-only spheres small and grey) placed every cycle, the ball,
the target, and series of head height, torso tilt, each joint's angle and target, the slot played
and the roll-out flag; fouls are text events naming the pair and depth; the episode's outcome is
a text event at its end. Timelines: ``sim_time`` (s since the episode's reset) and ``cycle``.
An optimisation adds ``run/fitness/{best,mean,median}`` and ``run/success_rate`` on the
``generation`` timeline. A blueprint lays out one 3D view and one plot per episode.

An episode is buffered and sent as columns at its end (``send_columns``: one call per entity,
not one per cycle), so recording costs little even for the kick's long roll-outs; with no
recorder subscribed the step loop builds no record at all.
"""

from __future__ import annotations

import logging
import os
import sys
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.settings import CONF, coerce_fields, defaults_from, within
from nao_lab.recorders.league_rerun import log_meshes
from nao_lab.recorders.records import CycleRecord, quaternions
from nao_lab.recorders.support import SupportTrack, plot_support, support_track
from nao_lab.robot.model import RobotModel

log = logging.getLogger("nao_lab")

_LIMB_COLOURS = {"torso": (70, 110, 200), "head": (200, 200, 210), "larm": (60, 170, 90), "rarm": (220, 120, 40),
                 "lleg": (60, 170, 90), "rleg": (220, 120, 40)}
_MASS_ONLY = (150, 150, 150)
_BALL = (255, 140, 0)
_TARGET = (220, 30, 30)


class RerunMode(StrEnum):
    save = "save"  # an .rrd file in the run directory
    spawn = "spawn"  # a local viewer, started now
    connect = "connect"  # a viewer already running (recorder.url)


@dataclass(frozen=True)
@defaults_from("recorder/rerun")
class RerunSettings:
    """The ``recorder`` group's schema for ``recorder=rerun``, defaults from ``conf/recorder/rerun.yaml``
    (which documents each)."""

    name: str = CONF
    mode: RerunMode = CONF
    file: str = CONF
    url: str = CONF
    every: int = within(CONF, 1, 10_000_000)
    joints: bool = CONF
    flush_timeout: float = CONF  # s


    def __post_init__(self) -> None:
        coerce_fields(self, "recorder")
        if self.name != "rerun":
            raise ValueError(f"recorder.name={self.name!r}: these are Rerun's settings")
        if not self.file:
            raise ValueError("recorder.file must name the .rrd file")
        if not 0 < self.flush_timeout <= 3600:
            raise ValueError(f"recorder.flush_timeout={self.flush_timeout} must be in (0, 3600] s")


@dataclass(frozen=True)
@defaults_from("recorder/none")
class NoRecorderSettings:
    """``recorder=none``: nothing is recorded."""

    name: str = CONF

    def __post_init__(self) -> None:
        if self.name != "none":
            raise ValueError(f"recorder.name={self.name!r}: choose rerun or none")


def open_stream(s: RerunSettings, out_dir: Path, name: str, keep: bool = False):
    """A Rerun recording stream sending where ``s`` says; a viewer that cannot be reached is one line.
    ``keep``: an existing file is not overwritten (the next free ``<stem>_<n>.rrd`` is written)."""
    import rerun as rr

    rec = rr.RecordingStream("nao-lab", recording_id=None)
    rec.send_recording_name(name)
    try:
        if s.mode == RerunMode.save:
            path = Path(s.file) if Path(s.file).is_absolute() else Path(out_dir) / s.file
            path.parent.mkdir(parents=True, exist_ok=True)
            n = 2
            while keep and path.exists():  # a resumed run keeps the recording it made before
                path = path.with_name(f"{Path(s.file).stem}_{n}{path.suffix}")
                n += 1
            rec.save(str(path))
            log.info("recording to %s (open it with: rerun %s)", path, path)
        elif s.mode == RerunMode.spawn:
            if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
                raise NaoLabError("recorder.mode=spawn: no display here (DISPLAY is unset) for a viewer to open on; "
                                  "use recorder.mode=save and open the .rrd elsewhere, or connect to a viewer there")
            beside = Path(sys.executable).with_name("rerun")  # the viewer the pinned rerun-sdk installed
            rr.spawn(executable_path=str(beside) if beside.exists() else None, recording=rec)
        else:
            _reachable(s.url)  # the SDK connects lazily, and its flush would wait for ever for a viewer
            rec.connect_grpc(s.url)
    except NaoLabError:
        raise
    except Exception as err:  # the SDK's own errors: a missing viewer binary, an unwritable file
        raise NaoLabError(f"recorder.mode={s.mode}: {str(err).splitlines()[0] if str(err) else type(err).__name__}"
                          + (" (no display here? use recorder.mode=save and open the .rrd elsewhere)"
                             if s.mode == RerunMode.spawn else "")) from None
    rec.log("ground", rr.LineStrips3D(_ground_grid(), colors=[(90, 90, 90)], radii=0.004), static=True)
    return rec


def _reachable(url: str, timeout: float = 3.0) -> None:
    """One line unless something listens at ``url`` (``rerun+http://host:port/proxy``)."""
    import socket
    from urllib.parse import urlsplit

    try:
        parts = urlsplit(url.removeprefix("rerun+"))
        host, port = parts.hostname, parts.port or 9876
    except ValueError as err:
        raise NaoLabError(f"recorder.url={url}: not a viewer's address ({err})") from None
    if not host:
        raise NaoLabError(f"recorder.url={url}: not a viewer's address (rerun+http://<host>:<port>/proxy)")
    try:
        with socket.create_connection((host, port), timeout=timeout) as sock:
            # a gRPC server answers HTTP/2's connection preface with a SETTINGS frame (type 4)
            sock.sendall(b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes([0, 0, 0, 4, 0, 0, 0, 0, 0]))
            head = b""
            while len(head) < 9:
                more = sock.recv(9 - len(head))
                if not more:
                    break
                head += more
    except socket.timeout:
        head = b""
    except OSError as err:
        raise NaoLabError(f"recorder.url={url}: no Rerun viewer answers there ({err.strerror or type(err).__name__}); "
                          "start one (rerun) or use recorder.mode=save") from None
    if len(head) < 9 or head[3] != 4:
        raise NaoLabError(f"recorder.url={url}: something listens there but does not answer as a Rerun viewer (gRPC) "
                          f"within {timeout:.0f} s; start one (rerun) or use recorder.mode=save")


_STUCK: list = []  # streams whose close did not finish: the process must not wait on them at exit


def close_stream(rec, timeout: float, grace: float = 10.0) -> None:
    """Send what is left and close; a viewer that has gone away (or hangs) is a warning after
    ``timeout`` seconds (``recorder.flush_timeout``) and ``grace`` more (the SDK gives a lost
    connection 5 s to go), never a wait for ever. The SDK's calls block in native code, deaf to
    signals: they run in a thread this one waits for, signals answered."""
    import threading

    failure: list[str] = []

    def close() -> None:
        try:
            rec.flush(timeout_sec=timeout)
        except Exception as err:  # the SDK's RuntimeError: the viewer is unreachable
            failure.append(str(err).splitlines()[0] if str(err) else type(err).__name__)
        try:
            rec.disconnect()  # a saved file gets its footer
        except Exception:
            pass

    worker = threading.Thread(target=close, name="rerun-close", daemon=True)
    worker.start()
    try:
        worker.join(timeout + grace)
    except BaseException:  # a Ctrl-C meanwhile: the run ends, without waiting on the SDK at exit
        _STUCK.append(rec)
        raise
    if worker.is_alive():
        _STUCK.append(rec)
        log.warning("recorder: the viewer took the recording's last data for %.0f s without answering; it is dropped",
                    timeout + grace)
    elif failure:
        log.warning("recorder: the recording's last data could not be sent (%s); it is dropped", failure[0])


def stuck() -> bool:
    """Did a stream's close not finish? (Then the SDK's own shutdown at exit would wait for ever.)"""
    return bool(_STUCK)


def _ground_grid(x0: float = -3.0, x1: float = 24.0, y0: float = -6.0, y1: float = 6.0) -> list:
    """Lines every metre over the ground around the robot's start (a kick rolls along +x)."""
    xs, ys = np.arange(x0, x1 + 1e-9, 1.0), np.arange(y0, y1 + 1e-9, 1.0)
    return [[(x, y0, 0.0), (x, y1, 0.0)] for x in xs] + [[(x0, y, 0.0), (x1, y, 0.0)] for y in ys]


class EpisodeRecorder:
    """A ``Recorder`` (nao_lab.recorders.hooks) writing each episode it sees to ``rec`` under
    ``episodes/<label>``; ``label`` names the next episode (several in a row get ``_1``, ``_2``);
    with ``plots`` (a directory), a NAO's episode also as a top view, ``<label>_support.png``."""

    def __init__(self, rec, robot: RobotModel, label: str, joints: bool = True, plots: Path | None = None) -> None:
        self.rec, self.robot, self.label, self.joints, self.plots = rec, robot, label, joints, plots
        self.labels: list[str] = []  # the episodes written, in order
        self._records: list[CycleRecord] = []

    def on_reset(self, r: CycleRecord) -> None:
        self._records = [r]

    def after_step(self, r: CycleRecord) -> None:
        self._records.append(r)

    def on_episode_end(self, r: CycleRecord) -> None:
        label = self.label if self.label not in self.labels else f"{self.label}_{len(self.labels)}"
        self.labels.append(label)
        _send_episode(self.rec, self.robot, f"episodes/{label}", self._records, r, self.joints)
        if self.plots is not None and isinstance(self.robot, RobotModel) and self._records:
            ball = [x.ball_pos for x in self._records if x.ball_pos is not None]
            plot_support(Path(self.plots) / f"{label}_support.png", support_track(self.robot, self._records),
                         np.array(ball) if ball else None, label)
        self._records = []


def _send_episode(rec, robot: RobotModel, root: str, records: list[CycleRecord], end: CycleRecord,
                  joints: bool) -> None:
    import rerun as rr

    if not records:
        return
    times = rr.TimeColumn("sim_time", duration=[r.time for r in records])
    cycles = rr.TimeColumn("cycle", sequence=[r.cycle for r in records])
    index = [times, cycles]
    pos = np.stack([r.body_pos for r in records])  # (T, n, 3)
    rot = np.stack([r.body_rot for r in records])  # (T, n, 3, 3)
    quat = quaternions(rot.reshape(-1, 3, 3)).reshape(len(records), -1, 4)  # one call for the episode
    nao = isinstance(robot, RobotModel)
    for i, b in enumerate(robot.bodies):
        path = f"{root}/robot/{b.name if nao else b}"
        if nao:  # a NAO's colliders; a league robot's meshes, below
            rec.log(path, _shape(rr, b), static=True)
        rec.send_columns(path, indexes=index, columns=rr.Transform3D.columns(translation=pos[:, i],
                                                                            quaternion=quat[:, i]))
    if not nao:
        log_meshes(rec, robot, f"{root}/robot")
    with_ball = [k for k, r in enumerate(records) if r.ball_pos is not None]
    if with_ball:
        rec.log(f"{root}/ball", rr.Points3D.from_fields(radii=0.042, colors=[_BALL]), static=True)
        rec.send_columns(f"{root}/ball",
                         indexes=[rr.TimeColumn("sim_time", duration=[records[k].time for k in with_ball]),
                                  rr.TimeColumn("cycle", sequence=[records[k].cycle for k in with_ball])],
                         columns=rr.Points3D.columns(positions=[records[k].ball_pos for k in with_ball]))
    if nao:  # balance from above: the centre of mass on the ground, the support polygon, the footsteps
        _send_support(rec, root, support_track(robot, records), index)
    target = next((r.target_xy for r in records if r.target_xy is not None), None)
    if target is not None:
        rec.log(f"{root}/target", rr.Points3D([(target[0], target[1], 0.0)], radii=0.1, colors=[_TARGET],
                                             labels=["target"]), static=True)

    def series(name: str, values) -> None:
        rec.send_columns(f"{root}/series/{name}", indexes=index,
                         columns=rr.Scalars.columns(scalars=np.asarray(values, float)))

    series("head_height", [r.head_height for r in records])
    series("torso_tilt", [r.torso_tilt for r in records])
    series("slot", [r.slot for r in records])
    series("rollout", [float(r.rollout) for r in records])
    if joints:
        q = np.stack([r.q for r in records])
        for j, name in enumerate(robot.joint_names):
            series(f"joints/{name}/angle", q[:, j])
        if records[-1].targets is not None:
            tg = np.stack([r.targets if r.targets is not None else np.full(len(robot.joint_names), np.nan)
                           for r in records])
            for j, name in enumerate(robot.joint_names):
                series(f"joints/{name}/target", tg[:, j])
    terms = sorted({k for r in records for k in r.reward_terms} - set(end.reward_terms))
    for k in terms:
        series(f"reward/{k}", [r.reward_terms.get(k, np.nan) for r in records])
    for r in records:
        for t, pair, depth in r.fouls:
            rec.set_time("sim_time", duration=t)
            rec.set_time("cycle", sequence=r.cycle)
            rec.log(f"{root}/fouls", rr.TextLog(f"foul: {pair[0]}-{pair[1]} penetrating {1000 * depth:.1f} mm",
                                                level="WARN"))
    rec.set_time("sim_time", duration=end.time)
    rec.set_time("cycle", sequence=end.cycle)
    if end.reward_terms:
        text = ", ".join(f"{k}={v:.4g}" for k, v in end.reward_terms.items())
        rec.log(f"{root}/outcome", rr.TextLog(f"episode end: {text}", level="INFO"))
    rec.reset_time()


def _send_support(rec, root: str, track: SupportTrack, index) -> None:
    import rerun as rr

    ground = np.column_stack([track.com_xy, np.zeros(len(track.com_xy))])
    colors = np.where(track.over_support[:, None], np.array([[40, 170, 60]]), np.array([[240, 140, 20]])).astype(np.uint8)
    rec.log(f"{root}/com", rr.Points3D.from_fields(radii=0.012), static=True)
    rec.send_columns(f"{root}/com", indexes=index, columns=rr.Points3D.columns(positions=ground, colors=colors))
    if track.steps:
        rec.log(f"{root}/footsteps", rr.Points3D([(s.xy[0], s.xy[1], 0.0) for s in track.steps], radii=0.015,
                                                 colors=[(40, 90, 220) if s.foot.startswith("l") else (220, 50, 50)
                                                         for s in track.steps],
                                                 labels=[f"{s.foot[0].upper()}{k + 1}" for k, s in enumerate(track.steps)]),
                static=True)
    for t, poly in zip(track.times, track.polygons):
        rec.set_time("sim_time", duration=float(t))
        strip = [(float(x), float(y), 0.001) for x, y in poly] + ([(float(poly[0][0]), float(poly[0][1]), 0.001)]
                                                                   if len(poly) else [])
        rec.log(f"{root}/support", rr.LineStrips3D([strip] if len(strip) > 1 else [], colors=[(120, 120, 120)],
                                                   radii=0.003))


def _shape(rr, b):
    """A body's collider drawn in its own frame (sizes in the model's URDF axes)."""
    colour = _LIMB_COLOURS.get(b.limb, (180, 180, 180)) if b.collider else _MASS_ONLY
    if b.shape == "box":
        return rr.Boxes3D(half_sizes=[np.asarray(b.size) / 2], colors=[colour], fill_mode="solid")
    if b.shape == "capsule":  # Rerun's capsule runs from its origin along +z: centre it
        return rr.Capsules3D(lengths=[b.size[1]], radii=[b.size[0]], translations=[(0.0, 0.0, -b.size[1] / 2)],
                             colors=[colour])
    return rr.Points3D([(0.0, 0.0, 0.0)], radii=[b.size[0] if b.collider else 0.012], colors=[colour])


def send_generation(rec, row: dict) -> None:
    """An optimisation's generation: fitness best / mean / median and the success rate."""
    import rerun as rr

    rec.set_time("generation", sequence=int(row["generation"]))
    for k in ("best", "mean", "median"):
        if np.isfinite(row[k]):
            rec.log(f"run/fitness/{k}", rr.Scalars(float(row[k])))
    rec.log("run/success_rate", rr.Scalars(float(row["success_rate"])))
    rec.reset_time()


def send_blueprint(rec, labels: list[str], optimisation: bool) -> None:
    """One tab per episode (its 3D view above its plots), and the fitness curves of a run."""
    import rerun.blueprint as rrb

    # the robot starts at the origin facing +x: look at it (and a kicked ball) from its right, a little above
    eye = rrb.EyeControls3D(position=(1.2, -2.2, 1.0), look_target=(0.4, 0.0, 0.25), eye_up=(0.0, 0.0, 1.0))
    tabs = [rrb.Vertical(rrb.Spatial3DView(origin=f"episodes/{label}", contents=["$origin/**", "/ground/**"],
                                           name=label, eye_controls=eye),
                         rrb.Horizontal(rrb.TimeSeriesView(origin=f"episodes/{label}/series/head_height",
                                                           name="head height (m)"),
                                        rrb.TimeSeriesView(origin=f"episodes/{label}/series/torso_tilt",
                                                           name="torso tilt (deg)"),
                                        rrb.TimeSeriesView(origin=f"episodes/{label}/series/slot", name="slot played"),
                                        rrb.TextLogView(origin=f"episodes/{label}", name="fouls and outcome")),
                         row_shares=[3, 1], name=label)
            for label in labels]
    if optimisation:
        tabs.insert(0, rrb.Vertical(rrb.TimeSeriesView(origin="run/fitness", name="fitness per generation"),
                                    rrb.TimeSeriesView(origin="run/success_rate", name="success rate"),
                                    name="optimisation"))
    if tabs:
        rec.send_blueprint(rrb.Blueprint(rrb.Tabs(*tabs), rrb.TimePanel(timeline="sim_time"), collapse_panels=True))
