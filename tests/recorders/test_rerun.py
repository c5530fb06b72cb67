"""Rerun recordings, read back with the SDK: the entities and the number of frames expected."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import warnings
from collections import Counter
from pathlib import Path

import pytest

from tests.test_cli import TINY, _run


def _rows(path):
    """Rows per entity on the timelines (static rows apart), and the static entities."""
    import rerun as rr

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # an unfinished file's missing footer is not our concern here
        chunks = rr.chunk.RrdReader(path).stream().to_chunks()
    rows, static = Counter(), set()
    for ch in chunks:
        if ch.is_static:
            static.add(ch.entity_path)
        else:
            rows[ch.entity_path] += ch.num_rows
    return rows, static


def test_a_replayed_kick_is_recorded_cycle_by_cycle(tmp_path):
    out = _run(tmp_path, "mode=replay", "task=kick", "behaviour.file=experiments/kick/best_kick_pybullet.xml", "sim=pybullet_fast")
    assert out.returncode == 0, out.stderr
    replay = json.loads((tmp_path / "replay.json").read_text())
    (outcome,) = replay["outcomes"]
    rows, static = _rows(tmp_path / "recording.rrd")
    frames = 1 + round(0.5 / 0.02) + outcome["cycles"]  # the reset, the settle, the episode (roll-out included)
    from nao_lab.robot import build_robot

    for b in build_robot(0).bodies:
        assert rows[f"/episodes/replay_0/robot/{b.name}"] == frames, b.name
        assert f"/episodes/replay_0/robot/{b.name}" in static  # its shape, drawn once
    assert rows["/episodes/replay_0/series/head_height"] == frames
    assert rows["/episodes/replay_0/series/rollout"] == frames
    assert rows["/episodes/replay_0/ball"] == frames  # the episode places the ball at its reset: every frame has it
    assert rows["/episodes/replay_0/series/joints/rlj3/target"] == frames
    assert rows["/episodes/replay_0/outcome"] == 1 and "/ground" in static


def test_an_optimisation_records_its_generations_best_and_its_result(tmp_path):
    out = _run(tmp_path, "task=getup", *TINY, "recorder=rerun", "recorder.every=2", "recorder.joints=false")
    assert out.returncode == 0, out.stderr
    rows, _ = _rows(tmp_path / "recording.rrd")
    assert rows["/run/fitness/best"] == 2 and rows["/run/success_rate"] == 2  # two generations
    episodes = {p.split("/")[2] for p in rows if p.startswith("/episodes/")}
    assert episodes == {"gen_0001", "gen_0002", "result"}  # the first, every 2nd, the result
    assert not any("/joints/" in p for p in rows)
    assert rows["/episodes/result/robot/torso"] == rows["/episodes/result/series/head_height"] > 10
    # a resume records beside the first part, never over it
    first = (tmp_path / "recording.rrd").read_bytes()
    more = _run(tmp_path / "again", *[a for a in TINY if "max_generations" not in a], "optimiser.max_generations=3",
                f"resume={tmp_path}")
    assert more.returncode == 0, more.stderr
    assert (tmp_path / "recording.rrd").read_bytes() == first
    rows2, _ = _rows(tmp_path / "recording_2.rrd")
    assert rows2["/run/fitness/best"] == 1  # generation 3 only
    stop = _run(tmp_path / "again2", *[a for a in TINY if "max_generations" not in a], "optimiser.max_generations=4",
                "recorder=none", f"resume={tmp_path}")  # watching is the command line's to change
    assert stop.returncode == 0, stop.stderr
    assert not (tmp_path / "recording_3.rrd").exists()


def test_a_viewer_that_cannot_be_reached_is_one_line(tmp_path):
    out = _run(tmp_path, "mode=replay", "behaviour.file=experiments/getup/best_getup_a.xml", "sim=pybullet_fast",
               "recorder=rerun", "recorder.mode=connect", "recorder.url=not-a-url")
    assert out.returncode == 2 and "recorder.url=not-a-url: not a viewer's address" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr


REPLAY = ["mode=replay", "behaviour.file=experiments/getup/best_getup_a.xml", "sim=pybullet_fast", "recorder=rerun",
          "recorder.mode=connect"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Peer:
    """A TCP listener that accepts and then says nothing (``settings``: it first sends HTTP/2's
    SETTINGS frame, as a gRPC server does, then hangs): a viewer that has stopped answering."""

    def __init__(self, settings: bool) -> None:
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.port, self.settings, self.held = self.sock.getsockname()[1], settings, []
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            if self.settings:
                conn.sendall(bytes([0, 0, 0, 4, 0, 0, 0, 0, 0]))
            self.held.append(conn)

    def close(self) -> None:
        for c in self.held:
            c.close()
        self.sock.close()


def test_connect_to_nothing_or_to_a_silent_peer_is_one_line_at_the_start(tmp_path):
    # before the fix: the SDK connects lazily, the run went on and then blocked for ever in the flush
    out = _run(tmp_path / "none", *REPLAY, f"recorder.url=rerun+http://127.0.0.1:{_free_port()}/proxy")
    assert out.returncode == 2 and "no Rerun viewer answers there" in out.stdout + out.stderr
    peer = _Peer(settings=False)
    try:
        out = _run(tmp_path / "silent", *REPLAY, f"recorder.url=rerun+http://127.0.0.1:{peer.port}/proxy")
    finally:
        peer.close()
    assert out.returncode == 2 and "does not answer as a Rerun viewer" in out.stdout + out.stderr
    assert "Traceback" not in out.stderr


class _HungStream:
    """A recording stream whose viewer never answers: flush times out, disconnect blocks."""

    def __init__(self) -> None:
        self.released = threading.Event()

    def flush(self, timeout_sec: float) -> None:
        raise RuntimeError("Flush timed out - not all log messages were sent")

    def disconnect(self) -> None:
        self.released.wait()  # for ever, as the SDK's with a viewer that holds the connection open


def test_a_viewer_that_hangs_costs_the_flush_timeout_not_the_run(caplog):
    """The close gives up after recorder.flush_timeout and its grace, and says so (a real process
    with a hung viewer: tests/test_untrusted_input.py, which also sends it SIGTERM meanwhile)."""
    from nao_lab.recorders import rerun as recorder

    hung = _HungStream()
    t0 = time.monotonic()
    with caplog.at_level("WARNING", logger="nao_lab"):
        recorder.close_stream(hung, timeout=0.1, grace=0.3)
    try:
        assert time.monotonic() - t0 < 5.0
        assert recorder.stuck()  # the command line then exits past the SDK's own shutdown
        assert "without answering; it is dropped" in caplog.text
    finally:
        hung.released.set()
        recorder._STUCK.clear()


def test_a_real_viewer_passes_the_start_up_check(tmp_path):
    import shutil

    rerun = Path(sys.executable).with_name("rerun")
    if not rerun.exists() and not shutil.which("rerun"):
        pytest.skip("no rerun viewer binary beside the interpreter")
    port = _free_port()
    # its own process group: the rerun script starts the viewer binary as a child, which must go with it
    viewer = subprocess.Popen([str(rerun if rerun.exists() else shutil.which("rerun")), "--serve-grpc", "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.2)
        out = _run(tmp_path, *REPLAY, f"recorder.url=rerun+http://127.0.0.1:{port}/proxy")
    finally:
        os.killpg(viewer.pid, signal.SIGTERM)
        viewer.wait(timeout=30)
    assert out.returncode == 0, (out.stdout + out.stderr)[-2000:]
    assert "sent to the viewer (connect)" in out.stdout + out.stderr
