"""Policy files and PPO checkpoints written before format 3, rewritten as plain data.

Before format 3 a ``.pt`` file held numpy arrays and enums as pickled objects, which only the
full unpickler reads, and the full unpickler runs whatever code a crafted file names. nao-lab no
longer reads such files. This converts the ones you trust (your own runs', the committed
ones): each is read with the full unpickler, once, here and only here, then written back as
plain data (the same weights, bit for bit; a ``.bak`` of the original kept beside it unless
``--no-backup``)::

    python -m nao_lab.behaviours.convert experiments/ppo/*/policy.pt experiments/ppo/*/checkpoint.pt
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from nao_lab.behaviours.neural import POLICY_FORMAT
from nao_lab.errors import NaoLabError
from nao_lab.plain_files import NotPlain, NotTensorFile, load_tensors, plain, save_tensors


def convert(path: Path, backup: bool = True) -> bool:
    """Rewrite ``path`` as plain data; False if it already is."""
    import torch

    try:
        load_tensors(path, str(path))
        return False
    except NotPlain:
        pass
    except NotTensorFile as err:
        raise NaoLabError(str(err)) from None
    data = torch.load(path, map_location="cpu", weights_only=False)  # trusted by the one who names it
    if not isinstance(data, dict):
        raise NaoLabError(f"{path}: not a policy file or PPO checkpoint")
    for key in ("policy",):
        if isinstance(data.get(key), dict):
            data[key] = dict(data[key], format=POLICY_FORMAT)
    if backup:
        shutil.copy2(path, path.with_name(path.name + ".bak"))
    save_tensors(path, plain(data))
    load_tensors(path, str(path))  # what is written is what nao-lab reads
    return True


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m nao_lab.behaviours.convert", description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="+", type=Path, help="policy.pt / best_policy.pt / checkpoint.pt files you trust")
    ap.add_argument("--no-backup", action="store_true", help="keep no .bak copy of the original")
    args = ap.parse_args(argv)
    try:
        for path in args.files:
            print(f"{path}: {'converted' if convert(path, not args.no_backup) else 'already plain data'}")
    except NaoLabError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
