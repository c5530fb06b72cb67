"""Checkpoints: signed before anything is unpickled, written atomically, every bad one one line."""

from __future__ import annotations

import os
import pickle
import stat
from pathlib import Path

import pytest

from nao_lab.errors import NaoLabError
from nao_lab.optimisers import checkpoints


@pytest.fixture(autouse=True)
def own_key(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))


BLOB = {"es": 1, "state": 2, "np_random": 3, "config": "a: 1"}


def test_a_checkpoint_round_trips_and_the_key_is_the_users_alone(tmp_path):
    path = tmp_path / "checkpoint.pkl"
    checkpoints.save(path, BLOB)
    assert checkpoints.load(path, "resume=x") == BLOB
    key = checkpoints.key_file()
    assert stat.S_IMODE(key.stat().st_mode) == 0o600 and len(key.read_bytes()) == 32
    assert not path.with_name("checkpoint.pkl.tmp").exists()


class _Boom:
    def __reduce__(self):
        return (os.system, ("touch pwned",))


@pytest.mark.parametrize("make, why", [
    (lambda p: p.write_bytes(b""), "is not a nao-lab checkpoint"),
    (lambda p: p.write_bytes(os.urandom(300)), "is not a nao-lab checkpoint"),
    (lambda p: p.write_bytes(pickle.dumps([1, 2, 3])), "is not a nao-lab checkpoint"),
    (lambda p: p.write_bytes(pickle.dumps(_Boom())), "is not a nao-lab checkpoint"),  # a crafted pickle: never run
    (lambda p: (checkpoints.save(p, BLOB), p.write_bytes(p.read_bytes()[:-5])), "truncated, changed"),
    (lambda p: (checkpoints.save(p, BLOB), p.write_bytes(p.read_bytes()[:-1] + b"X")), "truncated, changed"),
    (lambda p: (checkpoints.save(p, [1, 2])), "does not hold a CMA-ES run's state"),
    (lambda p: p.mkdir(), "is a directory"),
], ids=["empty", "random-bytes", "a-pickled-list", "a-crafted-pickle", "truncated", "tampered", "wrong-content",
        "a-directory"])
def test_a_bad_checkpoint_is_refused_unread_in_one_line(tmp_path, monkeypatch, make, why):
    path = tmp_path / "checkpoint.pkl"
    monkeypatch.chdir(tmp_path)  # where a crafted pickle's command would write
    make(path)
    with pytest.raises(NaoLabError, match=why) as err:
        checkpoints.load(path, "resume=x")
    assert "\n" not in str(err.value) and not (tmp_path / "pwned").exists()


def test_another_users_checkpoint_is_refused(tmp_path, monkeypatch):
    path = tmp_path / "checkpoint.pkl"
    checkpoints.save(path, BLOB)
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "someone_else"))
    with pytest.raises(NaoLabError, match="signed by another user's key"):
        checkpoints.load(path, "resume=x")


def test_a_failed_write_keeps_the_last_good_checkpoint_and_no_temporary_file(tmp_path, monkeypatch):
    path = tmp_path / "checkpoint.pkl"
    checkpoints.save(path, BLOB)

    def full(self, *args, **kwargs):
        raise OSError(28, "No space left on device")

    with pytest.MonkeyPatch.context() as disk:  # only the write fails: this user's key stays the fixture's
        disk.setattr(Path, "replace", full)
        with pytest.raises(NaoLabError, match="No space left on device"):
            checkpoints.save(path, {**BLOB, "es": 99})
    assert checkpoints.load(path, "resume=x") == BLOB
    assert not path.with_name("checkpoint.pkl.tmp").exists()


def test_no_checkpoint_is_tracked_in_git():
    import subprocess

    from tests.conftest import ROOT

    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: nothing is tracked")
    tracked = subprocess.run(["git", "ls-files", "*checkpoint.pkl"], capture_output=True, text=True, cwd=ROOT)
    assert tracked.returncode == 0, tracked.stderr  # git answered: an empty list is a finding, not a failure to ask
    assert tracked.stdout.strip() == ""
    ignored = subprocess.run(["git", "check-ignore", "-q", "experiments/x/checkpoint.pkl"], cwd=ROOT)
    assert ignored.returncode == 0  # and a new one would not be added by accident


def test_a_record_with_nan_is_strict_json_saying_which_and_why(tmp_path):
    import json
    import math

    from nao_lab.records import write_json

    path = tmp_path / "r.json"
    write_json(path, {"a": 1.0, "b": math.nan, "c": {"d": math.inf}, "e": [1.0, -math.inf]})
    text = path.read_text()
    record = json.loads(text)  # strict: json.loads would take NaN, so look at the text too
    assert "NaN" not in text and "Infinity" not in text
    assert record["b"] is None and record["c"]["d"] is None and record["e"] == [1.0, None]
    assert record["not_finite"]["keys"] == ["b", "c.d", "e[1]"] and "failed simulation" in record["not_finite"]["why"]


def test_a_stale_temporary_file_is_cleaned_up(tmp_path):
    path = tmp_path / "checkpoint.pkl"
    checkpoints.save(path, BLOB)
    stale = path.with_name("checkpoint.pkl.tmp")
    stale.write_bytes(b"half a checkpoint")  # a write cut short by kill -9
    assert checkpoints.load(path, "resume=x") == BLOB and not stale.exists()


def _a_runs_key(_) -> bytes:
    return checkpoints._key()


def test_runs_starting_together_on_a_fresh_machine_share_one_whole_key(tmp_path, monkeypatch):
    """Eight processes asking for the key at once, none there yet: one key, whole, for all (a run
    that read a key half written would sign checkpoints no other run can read)."""
    import multiprocessing

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "fresh"))
    with multiprocessing.get_context("fork").Pool(8) as pool:
        keys = pool.map(_a_runs_key, range(8))
    assert len(set(keys)) == 1 and len(keys[0]) == 32
    assert [p.name for p in checkpoints.key_file().parent.iterdir()] == ["checkpoint.key"]  # no temporary left
