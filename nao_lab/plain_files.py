"""Files nao-lab reads back: regular files of bounded size, holding plain data only.

Every artefact a user may be handed (a policy, a PPO checkpoint, a CMA-ES checkpoint, a JSON
record) is read through here. ``read_bounded`` opens without blocking and refuses anything but
a regular file (a FIFO would block for ever, ``/dev/zero`` would be read until memory runs out)
and anything larger than its cap, in one line. ``load_tensors`` reads a ``torch.save`` file with
torch's weights-only unpickler, which builds tensors, numbers, strings and containers and
refuses any other object unread: a crafted pickle cannot run code. ``plain`` turns what nao-lab
saves into that vocabulary first (arrays to tensors, enums to their values).
"""

from __future__ import annotations

import io
import json
import os
import stat
from enum import Enum
from pathlib import Path

import numpy as np

from nao_lab.errors import NaoLabError

MAX_BYTES = 256 * 2**20  # the largest file read back; the committed ones are at most 2.5 MB


def read_bounded(path: Path, where: str, limit: int = MAX_BYTES) -> bytes:
    """``path``'s bytes, or one line (naming ``where``) if it is missing, not a regular file, or over ``limit``."""
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)  # a FIFO opens at once instead of waiting for a writer
    except FileNotFoundError:
        raise NaoLabError(f"{where}: {path}: no such file") from None
    except OSError as err:
        raise NaoLabError(f"{where}: {path} cannot be read ({err.strerror})") from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise NaoLabError(f"{where}: {path} is a directory, not a file")
        if not stat.S_ISREG(st.st_mode):
            raise NaoLabError(f"{where}: {path} is not a regular file (a pipe, socket or device): refused unread")
        if st.st_size > limit:
            raise NaoLabError(f"{where}: {path} is {st.st_size / 2**20:.0f} MB, more than the {limit / 2**20:.0f} MB "
                              "nao-lab reads: refused unread")
        with os.fdopen(fd, "rb", closefd=True) as fh:
            fd = -1
            data = fh.read(limit + 1)
    except OSError as err:
        raise NaoLabError(f"{where}: {path} cannot be read ({err.strerror})") from None
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > limit:  # grew while read
        raise NaoLabError(f"{where}: {path} is larger than the {limit / 2**20:.0f} MB nao-lab reads: refused")
    return data


def plain(value):
    """``value`` in the vocabulary the weights-only unpickler accepts: arrays and numpy numbers as
    tensors and Python numbers, enums as their values, containers recursed."""
    import torch

    if isinstance(value, Enum):
        return value.value
    if isinstance(value, np.ndarray):
        return torch.from_numpy(np.array(value, order="C", copy=True))  # ascontiguousarray would make 0-d 1-d
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}  # a state_dict's OrderedDict loads as a dict
    if isinstance(value, (list, tuple)):
        return type(value)(plain(v) for v in value)
    return value


def save_tensors(path: Path, data: dict) -> None:
    """``data`` (made ``plain``) saved by ``torch.save``, atomically: written beside, then renamed."""
    import torch

    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        torch.save(plain(data), tmp)
        os.replace(tmp, path)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise NaoLabError(f"{path}: cannot be written ({err.strerror or err})") from None


class NotPlain(NaoLabError):
    """The file holds objects other than plain data: refused unread."""


class NotTensorFile(NaoLabError):
    """The file is no torch archive (or a truncated one); ``reason`` says which, without the path."""

    def __init__(self, where: str, path: Path, reason: str) -> None:
        super().__init__(f"{where}: {path} {reason}")
        self.reason = reason


def load_tensors(path: Path, where: str) -> dict:
    """A ``torch.save`` file of plain data, read with the weights-only unpickler; one line for
    anything else (``NotPlain``: it holds other objects; ``NotTensorFile``: it is no torch archive)."""
    import pickle

    import torch

    data = read_bounded(path, where)
    if not data.startswith(b"PK\x03\x04"):  # torch.save writes a zip archive
        raise NotTensorFile(where, path, "is not a torch file")
    try:
        out = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as err:  # an object outside plain data: never built
        first = str(err).strip().splitlines()
        what = next((ln.strip() for ln in first if "GLOBAL" in ln or "Unsupported" in ln), first[0] if first else "")
        raise NotPlain(f"{where}: {path} holds more than tensors and plain data ({what[:160]}): refused unread") from None
    except Exception as err:  # a truncated or damaged archive
        first = str(err).strip().splitlines()
        raise NotTensorFile(where, path, f"is not a readable torch file ({type(err).__name__}"
                            f"{': ' + first[0][:160] if first else ''})") from None
    if not isinstance(out, dict):
        raise NotTensorFile(where, path, f"does not hold a record (a {type(out).__name__})")
    return out


def read_json(path: Path, where: str, limit: int = 16 * 2**20):
    """A strict JSON file (no NaN or Infinity), bounded; one line if it is not."""
    text = read_bounded(path, where, limit)

    def refuse(token: str):
        raise ValueError(f"{token} is not JSON")

    try:
        return json.loads(text, parse_constant=refuse)
    except ValueError as err:
        raise NaoLabError(f"{where}: {path} is not strict JSON ({str(err).splitlines()[0]})") from None
