"""Where nao-lab's own files are, and where a file named in the config is."""

from __future__ import annotations

from pathlib import Path

from hydra.utils import to_absolute_path

# conf/ sits at the top of the checkout (the design card); an absolute path makes Hydra read it
# as files whether nao-lab runs from a clone or an editable install.
ROOT = Path(__file__).resolve().parent.parent
CONF_DIR = ROOT / "conf"
# the league's 2026 server in an interpreter of its own (its MuJoCo pin is not ours): Makefile $(LEAGUE)
LEAGUE_ENV = ROOT / ".venv" / "league"


def project_path(path: str) -> Path:
    """A file named in the config: as given, relative to the directory nao-lab was started in
    (Hydra's ``to_absolute_path``: so in a launched job too), or, if there is nothing there,
    relative to the checkout (``experiments/...`` from anywhere)."""
    p = Path(path).expanduser()
    if not p.is_absolute():
        p = Path(to_absolute_path(str(p)))  # outside a Hydra run: the current directory
    if p.exists() or not (ROOT / path).exists():
        return p
    return ROOT / path
