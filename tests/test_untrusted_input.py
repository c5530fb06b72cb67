"""Issue 25, with real processes: nothing runs from a file, nothing hangs, another run's checkpoint
is refused, and each refusal is one line with exit code 2.

The crafted files carry a payload that would leave a marker file if it ran; each test checks the
marker is absent (before the fix, torch's full unpickler ran it and then printed a tidy line)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from tests.conftest import ROOT, cli_run
from tests.test_processes import RUN, _start, _until

TIMEOUT = 120  # s: a refusal takes seconds; a hang fails here instead of stalling the suite


class _Payload:
    """Unpickled by a full unpickler, this runs a shell command that leaves ``marker``."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


def _crafted(path: Path, marker: Path, policy: bool = True) -> Path:
    import torch

    data = {"policy": _Payload(marker)} if policy else {"iteration": _Payload(marker), "frames": 0}
    torch.save(data, path)
    return path


def _nao_lab(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return cli_run(list(args), cwd=cwd, timeout=TIMEOUT)  # a fork of the imported CLI: no signal is sent to these


def _one_line(out: subprocess.CompletedProcess, words: str) -> None:
    text = out.stdout + out.stderr
    errors = [ln for ln in text.splitlines() if "[ERROR]" in ln or ln.startswith("error:")]
    assert out.returncode == 2, text[-2000:]
    assert len(errors) == 1 and words in errors[0], text[-2000:]
    assert "Traceback" not in text


def _fifo(path: Path) -> Path:
    os.mkfifo(path)  # before the fix: resume= blocked for ever opening it
    return path


@pytest.fixture(scope="module")
def refused(tmp_path_factory):
    """Each crafted input's command line, each in its own CLI process (``cli_run``).
    name -> (result, marker)."""
    root = tmp_path_factory.mktemp("refused")
    cases = {}
    marker = root / "ran_policy"
    cases["policy"] = (["mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={_crafted(root / 'policy.pt', marker)}"],
                       marker)
    marker = root / "ran_init"
    cases["init_policy"] = (["optimiser=ppo", "sim=mujoco", f"optimiser.init_policy={_crafted(root / 'init.pt', marker)}",
                             "optimiser.total_frames=256", "optimiser.frames_per_batch=256", "optimiser.summary_trials=0"],
                            marker)
    marker = root / "ran_checkpoint"
    for name in ("ppo_run", "fifo_run", "zero_run"):
        (root / name).mkdir()
    _crafted(root / "ppo_run" / "checkpoint.pt", marker, policy=False)
    cases["ppo_checkpoint"] = ([f"resume={root / 'ppo_run'}"], marker)
    _fifo(root / "fifo_run" / "checkpoint.pkl")
    cases["fifo"] = ([f"resume={root / 'fifo_run'}"], None)
    (root / "zero_run" / "checkpoint.pkl").symlink_to("/dev/zero")  # before the fix: read until memory ran out
    cases["dev_zero"] = ([f"resume={root / 'zero_run'}"], None)
    job = root / "grid" / "0" / ".hydra"
    job.mkdir(parents=True)
    (job / "overrides.yaml").write_text("behaviour.slots: 2\n")  # Hydra writes a list of key=value strings
    cases["summarise"] = (["mode=summarise", f"summarise.dir={root / 'grid'}"], None)
    bad = root / "bad_fcp.xml"
    bad.write_text('<behavior description="x" auto_head="0"><slot delta="0.2"><move id="2" angle="1e9"/></slot></behavior>')
    cases["fcp_angle"] = (["mode=evaluate", f"behaviour.file={bad}", "evaluate.trials=1"], None)

    argvs = [([] if any(a.startswith("resume=") for a in args) else [f"hydra.run.dir={root / 'runs' / name}"]) + args
             for name, (args, _) in cases.items()]
    return {name: (out, marker) for (name, (_, marker)), out in zip(cases.items(), [cli_run(argv) for argv in argvs])}


@pytest.mark.parametrize("case, words", [
    ("policy", "holds more than tensors and plain data"),  # mode=evaluate behaviour=neural
    ("init_policy", "optimiser.init_policy="),  # optimiser=ppo's warm start
    ("ppo_checkpoint", "holds more than tensors and plain data"),  # resume= of a PPO run
])
def test_a_crafted_pt_file_runs_nothing(refused, case, words):
    out, marker = refused[case]
    _one_line(out, words)
    assert not marker.exists()  # the payload never ran


def test_the_committed_policies_are_plain_data():
    """Every committed .pt loads with the weights-only unpickler, as nao-lab reads it."""
    from nao_lab.behaviours.neural import NeuralBehaviour
    from nao_lab.plain_files import load_tensors

    files = sorted((ROOT / "experiments").rglob("*.pt"))
    assert files
    for f in files:
        data = load_tensors(f, str(f))
        NeuralBehaviour.from_record(data["policy"], str(f))


def test_an_old_format_policy_is_refused_and_converts_to_the_same_weights(tmp_path):
    """A pre-format-3 file (numpy arrays, enums: pickled objects) is refused unread, and the
    converter (for files one trusts) rewrites it with the same weights, bit for bit."""
    import numpy as np
    import torch

    from nao_lab.behaviours.convert import main as convert
    from nao_lab.behaviours.neural import NeuralBehaviour
    from nao_lab.errors import NaoLabError

    new = NeuralBehaviour.load(ROOT / "experiments" / "ppo" / "attempt_residual" / "best_policy.pt")
    shape = {k: getattr(new.shape, k) for k in new.shape.__dataclass_fields__}  # enums kept: the old layout
    old = tmp_path / "old.pt"
    torch.save({"policy": {"format": 2, "shape": shape, "config": new.config, "observe_action": new.observe_action,
                           "weights": {k: np.array(v) for k, v in new.weights.items()}}}, old)
    with pytest.raises(NaoLabError, match="python -m nao_lab.behaviours.convert"):
        NeuralBehaviour.load(old)
    assert convert([str(old)]) == 0
    back = NeuralBehaviour.load(old)
    assert back.shape == new.shape and back.config == new.config
    assert all(np.array_equal(back.weights[k], v) and back.weights[k].dtype == v.dtype for k, v in new.weights.items())
    assert (tmp_path / "old.pt.bak").exists()


@pytest.mark.parametrize("case", ["fifo", "dev_zero"])
def test_a_checkpoint_that_is_a_pipe_or_a_device_is_refused_at_once(refused, case):
    _one_line(refused[case][0], "is not a regular file")


def test_another_runs_checkpoint_is_refused(tmp_path):
    """A kick run's checkpoint.pkl copied into a get-up run's directory: before the fix it was
    resumed as a kick, its rows added to the get-up's generations.csv."""
    getup, kick = tmp_path / "getup", tmp_path / "kick"
    common = ["optimiser.max_generations=1", "optimiser.summary_trials=0", "optimiser.popsize=4", "optimiser.workers=1",
              "sim=pybullet_fast", "optimiser.max_wall_time=0"]
    assert _nao_lab(f"hydra.run.dir={getup}", *common, "task.timeout=1.5", "task.still_time=0.3").returncode == 0
    assert _nao_lab(f"hydra.run.dir={kick}", "task=kick", "reward=kick", "behaviour.init_file=null", "behaviour.slots=2",
                    *common, "task.timeout=2").returncode == 0
    rows = (getup / "generations.csv").read_text()
    shutil.copyfile(kick / "checkpoint.pkl", getup / "checkpoint.pkl")
    out = _nao_lab(f"resume={getup}", "optimiser.max_generations=3")
    _one_line(out, "checkpoint.pkl is not this directory's run: it has task.name=kick, the run begun here getup")
    assert (getup / "generations.csv").read_text() == rows


def test_no_generation_says_why_nothing_was_judged(tmp_path):
    out = _nao_lab(f"hydra.run.dir={tmp_path}", *RUN, "optimiser.max_generations=0", "optimiser.summary_trials=2")
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-2000:]
    assert "no fresh trial judged it (no generation ran: max_generations=0)" in text
    assert "summary_trials=0" not in text


def test_a_disk_full_at_the_start_is_one_line(tmp_path):
    """Hydra writes its config before nao-lab runs: on a full disk that was Hydra's traceback."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(disk)], capture_output=True).returncode:
        pytest.skip("cannot mount a small tmpfs here (needs root): no full disk to try")
    try:
        subprocess.run(["dd", "if=/dev/zero", f"of={disk / 'fill'}", "bs=1k", "count=1024"], capture_output=True)
        out = _nao_lab(f"hydra.run.dir={disk / 'run'}", *RUN, "optimiser.max_generations=1")
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)
    _one_line(out, "No space left on device: a run needs at least 1 MB free")


def test_a_summarise_directory_whose_overrides_are_a_mapping_is_one_line(refused):
    _one_line(refused["summarise"][0], "overrides.yaml: not a list of overrides (a dict)")


def test_an_fcp_file_with_an_angle_past_a_turn_is_one_line(refused):
    _one_line(refused["fcp_angle"][0], "angle 1e+09 of id 2 is beyond +-360 deg")


def test_the_committed_json_records_are_strict():
    """No NaN or Infinity in what nao-lab wrote (bench.py and fidelity.py wrote them allowed)."""
    from nao_lab.plain_files import read_json

    files = [ROOT / "bench" / "fidelity.json", ROOT / "bench" / "results.json",
             *sorted((ROOT / "experiments").rglob("*.json"))]
    for f in files:
        read_json(f, "test")  # raises on a NaN
    assert json.loads((ROOT / "bench" / "fidelity.json").read_text())["not_finite"]["keys"]


def test_a_sigterm_reaches_a_run_whose_viewer_hangs(tmp_path):
    """The Rerun SDK's close blocks in native code, where a Python signal handler never runs: before
    the fix a run recording to a hung viewer ignored SIGTERM at its end. The close now runs in a
    thread the main one waits for, so the signal is heard."""
    from tests.recorders.test_rerun import _Peer

    peer = _Peer(settings=True)
    proc = _start(tmp_path, "optimiser.max_generations=1", "optimiser.summary_trials=2", "recorder=rerun",
                  "recorder.mode=connect", "recorder.flush_timeout=600",
                  f"recorder.url=rerun+http://127.0.0.1:{peer.port}/proxy")
    try:
        _until(lambda: (tmp_path / "summary.json").exists(), timeout=120)  # the run is over; its recorder closes
        time.sleep(3)
        assert proc.poll() is None  # still waiting on the viewer: recorder.flush_timeout=600
        proc.send_signal(signal.SIGTERM)
        try:
            out, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            pytest.fail("SIGTERM did not end a run stuck on its viewer")
    finally:
        if proc.poll() is None:
            proc.kill()
        peer.close()
    assert proc.returncode == 130 and "Traceback" not in out + err
