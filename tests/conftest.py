"""Shared fixtures: the real config composed and shrunk, and the shared reference data."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from nao_lab.paths import LEAGUE_ENV

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
LEAGUE_SERVER = LEAGUE_ENV / "bin" / "rcssservermj"
# tests that need the league's 2026 server (make setup / make test install it into .venv/league)
needs_league_server = pytest.mark.skipif(not LEAGUE_SERVER.exists(),
                                         reason=f"{LEAGUE_SERVER} is absent: `make setup` installs the league's server")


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


# One interpreter imports the CLI once and forks a process per command line: each child is the
# CLI's own process from its main() on (its exit code, its two streams), without the 1.7 s import
# that a separate start pays (the 44 mistakes of test_cli: 100 s of the suite).
FORKED_CLI = r"""
import json, os, sys
import nao_lab.cli as cli
codes = []
for argv, out in json.loads(sys.stdin.read()):
    os.makedirs(out, exist_ok=True)
    pid = os.fork()
    if pid == 0:
        for fd, name in ((1, "stdout"), (2, "stderr")):
            os.dup2(os.open(os.path.join(out, name), os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
        sys.argv = ["nao-lab", *argv]
        code = 0
        try:
            cli.main()
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    codes.append(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]))
print(json.dumps(codes))
"""


def forked_cli(argvs: list[list[str]], root: Path, cwd: Path = ROOT, timeout: float = 600) -> list:
    """Each command line's ``CompletedProcess`` (exit code, stdout, stderr), run as forks of one
    interpreter that imported the CLI (``FORKED_CLI``), one after another."""
    jobs = [(argv, str(root / f"forked{k}")) for k, argv in enumerate(argvs)]
    run = subprocess.run([sys.executable, "-c", FORKED_CLI], input=json.dumps(jobs), capture_output=True, text=True,
                         cwd=cwd, timeout=timeout, check=True)
    codes = json.loads(run.stdout.strip().splitlines()[-1])
    return [subprocess.CompletedProcess(argv, code, (Path(out) / "stdout").read_text(), (Path(out) / "stderr").read_text())
            for (argv, out), code in zip(jobs, codes)]
