"""``nao-lab``: the Hydra command line. A thin main; ``nao_lab.experiment`` does the work."""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path

import hydra
from omegaconf import DictConfig

from nao_lab.config import CONF_DIR, register
from nao_lab.errors import NaoLabError

log = logging.getLogger("nao_lab")
register()


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def _main(cfg: DictConfig) -> float | None:
    from nao_lab.experiment import run_experiment

    try:
        return run_experiment(cfg)
    except (NaoLabError, ValueError) as err:  # a user's mistake: one line, no traceback
        log.error("%s", err)
        sys.exit(2)


def _resume_into_its_run(argv: list[str]) -> list[str]:
    """``resume=<dir>`` runs in that directory: its log goes on in the run's own nao-lab.log, and
    this invocation's config goes beside the run's (.hydra/resumed-<time>/), which it keeps."""
    resume = [a.split("=", 1)[1] for a in argv if a.startswith("resume=")]
    if not resume or not (Path(resume[-1]) / "checkpoint.pkl").is_file() or any(a in ("-m", "--multirun") for a in argv):
        return argv  # nothing to resume there: run_experiment says so
    kept = [a for a in argv if not a.lstrip("+").startswith(("hydra.run.dir=", "hydra.output_subdir="))]
    return kept + [f"hydra.run.dir={resume[-1]}", f"hydra.output_subdir=.hydra/resumed-{time.strftime('%Y%m%d-%H%M%S')}"]


def main() -> None:
    sys.argv = [sys.argv[0], *_resume_into_its_run(sys.argv[1:])]
    _main()


if __name__ == "__main__":
    main()
