"""``nao-lab``: the Hydra command line. A thin main; ``nao_lab.experiment`` does the work."""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import hydra
from omegaconf import DictConfig

from nao_lab.config import register
from nao_lab.errors import NaoLabError

log = logging.getLogger("nao_lab")
register()
# conf/ sits at the top of the checkout (the design card); an absolute path makes Hydra read it
# as files whether nao-lab runs from a clone or an editable install.
CONF_DIR = str(Path(__file__).resolve().parent.parent / "conf")


@hydra.main(version_base="1.3", config_path=CONF_DIR, config_name="config")
def _main(cfg: DictConfig) -> float | None:
    from nao_lab.experiment import run_experiment

    try:
        return run_experiment(cfg)
    except (NaoLabError, ValueError) as err:  # a user's mistake: one line, no traceback
        log.error("%s", err)
        sys.exit(2)


def main() -> None:
    _main()


if __name__ == "__main__":
    main()
