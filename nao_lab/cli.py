"""``nao-lab``: the Hydra command line. A thin main; ``nao_lab.experiment`` does the work."""

from __future__ import annotations

import errno
import logging
import os
import sys
import time
from pathlib import Path

import hydra
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from nao_lab.config import register
from nao_lab.paths import CONF_DIR
from nao_lab.errors import NaoLabError
from nao_lab.experiment import run_experiment

log = logging.getLogger("nao_lab")
ROOM_NEEDED = 2**20  # bytes a run directory must have free at the start: Hydra's config and the first records
register()


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def _main(cfg: DictConfig) -> float | None:
    return reported(run_experiment, cfg)


def reported(run, cfg):
    """``run(cfg)``, a user's mistake (``NaoLabError``) as one line and exit code 2; anything else
    is ours and keeps its traceback (Hydra prints it, exit code 1)."""
    try:
        return run(cfg)
    except NaoLabError as err:
        log.error("%s", err)
        sys.exit(2)
    except KeyboardInterrupt:
        log.warning("interrupted")
        sys.exit(130)


def _resume_into_its_run(argv: list[str]) -> list[str]:
    """``resume=<dir>`` runs in that directory: its log goes on in the run's own nao-lab.log, and
    this invocation's config goes beside the run's (.hydra/resumed-<time>/), which it keeps."""
    resume = [a.split("=", 1)[1] for a in argv if a.startswith("resume=")]
    run = Path(resume[-1]) if resume else None
    cma, ppo = run is not None and (run / "checkpoint.pkl").exists(), run is not None and (run / "checkpoint.pt").exists()
    if not (cma or ppo) or any(a in ("-m", "--multirun") for a in argv):
        return argv  # nothing to resume there: run_experiment says so
    kept = [a for a in argv if not a.lstrip("+").startswith(("hydra.run.dir=", "hydra.output_subdir="))]
    if ppo and not any(a.startswith("optimiser=") for a in kept):
        kept.insert(0, "optimiser=ppo")  # a PPO run's budget keys (optimiser.total_frames) compose only with its optimiser
    return kept + [f"hydra.run.dir={resume[-1]}", f"hydra.output_subdir=.hydra/resumed-{time.strftime('%Y%m%d-%H%M%S')}"]


def _one_line(err: BaseException) -> str:
    """A composition error as one line: the key, what is wrong, the valid options."""
    cause = err.__cause__ or err
    lines = [ln.strip() for ln in str(cause).splitlines() if ln.strip()]
    key = getattr(cause, "full_key", None)
    if "Available options" in str(cause):  # an unknown group option: name them all
        head = lines[0].split(": ", 1)[-1]
        at = next(i for i, ln in enumerate(lines) if ln.startswith("Available options"))
        options = [ln for ln in lines[at + 1:] if not ln.startswith(("Config search path", "provider="))]
        return f"{head}; {lines[at].rstrip(':').lower()}: {', '.join(options)}"
    text = next((ln for ln in lines if not ln.startswith(("Error merging override", "Could not override", "To append"))),
                lines[0] if lines else type(cause).__name__)
    return f"{key}: {text}" if key else text


def _refusal(err: BaseException, argv: list[str]) -> str:
    """Hydra's refusal of the command line (an unknown key, option or choice, a wrong type) as one
    line; an unknown key gets the keys its node has, from the config composed without it (the one
    case that composes again)."""
    line = _one_line(err)
    key = getattr(err.__cause__ or err, "full_key", None)
    if not (key and "not in" in line):
        return line
    node = key.rpartition(".")[0]
    rest = [a for a in argv if a.lstrip("+~").split("=", 1)[0] != key
            and (not a.lstrip("+~").startswith("hydra.") or a.lstrip("+~").startswith("hydra.searchpath"))]
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name="config", overrides=rest)
        keys = list((OmegaConf.select(cfg, node) if node else cfg).keys())
    except Exception:  # the rest does not compose either: the first line says enough
        return line
    finally:
        GlobalHydra.instance().clear()
    return f"{line}; keys of {node or 'the config'}: {', '.join(keys)}"


def _check_run_dir(argv: list[str]) -> None:
    """The run directory can be made and written (Hydra makes it, and says so in a traceback)."""
    given = [a.split("=", 1)[1] for a in argv if a.lstrip("+").startswith("hydra.run.dir=")]
    target = Path(given[-1]) if given else Path.cwd() / "outputs"
    try:
        target.mkdir(parents=True, exist_ok=True)
        probe = target / ".nao-lab-write-test"
        try:  # a run's first files (Hydra's config, the log, the first records) need room, not only an inode
            with probe.open("wb") as fh:
                fh.write(bytes(ROOM_NEEDED))
                fh.flush()
                os.fsync(fh.fileno())
        finally:
            probe.unlink(missing_ok=True)
    except OSError as err:
        full = err.errno in (errno.ENOSPC, errno.EDQUOT)
        print(f"error: {target}: the run directory cannot be made or written ({err.strerror}"
              f"{f': a run needs at least {ROOM_NEEDED // 2**20} MB free' if full else ''}); choose another with "
              "hydra.run.dir=<dir>", file=sys.stderr)
        sys.exit(2)


def main() -> None:
    argv = _resume_into_its_run(sys.argv[1:])
    if not any(a.startswith("-") for a in argv):
        _check_run_dir(argv)
    sys.argv = [sys.argv[0], *argv]
    os.environ["HYDRA_FULL_ERROR"] = "1"  # Hydra raises its refusals to us, to be said in one line, not printed
    try:
        _main()
    except (HydraException, OmegaConfBaseException) as err:  # the command line does not compose
        print(f"error: {_refusal(err, argv)}", file=sys.stderr)
        _leave(2)
        sys.exit(2)
    except SystemExit as done:
        _leave(done.code)
        raise
    _leave(0)


def _leave(code) -> None:
    """Exit now if a Rerun stream could not be closed: the SDK's shutdown at exit would wait on it
    for ever (the run's files and log are written by then)."""
    rerun = sys.modules.get("nao_lab.recorders.rerun")
    if rerun is None or not rerun.stuck():
        return
    logging.shutdown()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code if isinstance(code, int) else (0 if code is None else 1))


if __name__ == "__main__":
    main()
