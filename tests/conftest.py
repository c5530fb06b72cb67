"""Shared fixtures: the real config composed and shrunk, and the shared reference data."""

from __future__ import annotations

import fcntl
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from nao_lab.paths import LEAGUE_ENV

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
LEAGUE_SERVER = LEAGUE_ENV / "bin" / "rcssservermj"
# tests that need the league's 2026 server (make setup / make test install it into .venv/league)
needs_league_server = pytest.mark.skipif(not LEAGUE_SERVER.exists(),
                                         reason=f"{LEAGUE_SERVER} is absent: `make setup` installs the league's server")


def once_per_session(tmp_path_factory, name: str, make) -> Path:
    """A directory ``make(dir)`` fills once for the whole session, whichever test process asks
    first (the others wait for it): a module fixture is computed once per xdist process, and the
    slow ones (a whole optimisation) should not be computed twice."""
    base = tmp_path_factory.getbasetemp()
    root = base.parent if base.name.startswith("popen-gw") else base  # xdist: the processes' shared parent
    out, done = root / f"once-{name}", root / f"once-{name}.done"
    with open(root / f"once-{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(out, ignore_errors=True)
            out.mkdir()
            make(out)
            done.touch()
    return out


def shared_file(*parts: str) -> Path:
    """A file under ../shared, or skip the test saying why (a user's clone has no ../shared)."""
    path = SHARED.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"{path} is absent: reference data lives in ../shared beside the checkout")
    return path


@pytest.fixture
def compose():
    """Compose the real Hydra config with overrides (as the CLI would)."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from nao_lab.config import register
    from nao_lab.paths import CONF_DIR

    register()

    def _compose(*overrides: str):
        GlobalHydra.instance().clear()
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            return hydra_compose(config_name="config", overrides=list(overrides))

    yield _compose
    GlobalHydra.instance().clear()


# One interpreter per test process imports the CLI (and PyTorch, TorchRL: a PPO run's imports)
# once and forks a child per command line: each child is the CLI's own process from its main()
# on, in its own session (a timeout kills its workers too), its streams in files, stdin empty.
# A separate start pays the imports each time (1.7 s for the CLI, 5 s more with PyTorch) and the
# suite runs about 90 command lines. Tests of signals, sessions and process trees, and grids (-m:
# joblib's workers stop at a normal interpreter exit, which a fork skips) start real `nao-lab`
# processes of their own instead.
FORK_SERVER = r"""
import json, os, signal, sys, time
import nao_lab.cli as cli
import tensordict, torch, torchrl  # noqa: F401
reply = os.fdopen(os.dup(1), "w")
for line in sys.stdin:
    argv, cwd, out, timeout = json.loads(line)
    os.makedirs(out, exist_ok=True)
    pid = os.fork()
    if pid == 0:
        os.setsid()
        os.chdir(cwd)
        os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
        for fd, name in ((1, "stdout"), (2, "stderr")):
            os.dup2(os.open(os.path.join(out, name), os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
        sys.argv = ["nao-lab", *argv]
        code = 0
        try:
            cli.main()
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        except BaseException:
            import traceback
            traceback.print_exc()
            code = 1
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    deadline = time.monotonic() + timeout
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            code = os.waitstatus_to_exitcode(status)
            break
        if time.monotonic() > deadline:
            os.killpg(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            code = "timeout"
            break
        time.sleep(0.02)
    print(json.dumps(code), file=reply, flush=True)
"""
_fork_server: subprocess.Popen | None = None
_forks = 0


def cli_run(argv: list[str], cwd: Path = ROOT, timeout: float = 600) -> subprocess.CompletedProcess:
    """``nao-lab *argv`` run in ``cwd`` as a fork of this test process's CLI interpreter
    (``FORK_SERVER``): its exit code and its two streams, as ``subprocess.run`` gives them."""
    global _fork_server, _forks
    if _fork_server is None or _fork_server.poll() is not None:  # its own session: tests signal their group
        _fork_server = subprocess.Popen([sys.executable, "-c", FORK_SERVER], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, text=True, cwd=ROOT, start_new_session=True)
    _forks += 1
    out = Path(tempfile.mkdtemp(prefix=f"nao-lab-cli{_forks}-"))
    _fork_server.stdin.write(json.dumps([[str(a) for a in argv], str(cwd), str(out), timeout]) + "\n")
    _fork_server.stdin.flush()
    code = json.loads(_fork_server.stdout.readline())
    if code == "timeout":
        raise subprocess.TimeoutExpired(["nao-lab", *argv], timeout)
    result = subprocess.CompletedProcess(["nao-lab", *argv], code, (out / "stdout").read_text(),
                                         (out / "stderr").read_text())
    shutil.rmtree(out, ignore_errors=True)
    return result


@pytest.fixture(scope="session", autouse=True)
def _close_fork_server():
    yield
    if _fork_server is not None:
        _fork_server.stdin.close()
        _fork_server.wait(30)
