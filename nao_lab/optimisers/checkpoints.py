"""Checkpoints a run can trust: signed before anything is unpickled, written atomically.

A checkpoint is ``MAGIC``, an HMAC-SHA256 of the payload, then the payload (a pickle of the
optimiser's whole state). The key is this user's: 32 random bytes created on first use in
``$XDG_CONFIG_HOME/nao-lab/checkpoint.key`` (``~/.config`` by default), readable by the user
alone. ``load`` checks the signature before it unpickles, so a file another user (or anyone
without the key) wrote, a tampered or truncated one, is refused unread in one line; so is a
file that holds the wrong thing. ``save`` writes a temporary file beside it and renames it into
place: a crash or a full disk leaves the last good checkpoint as it was (and no temporary file).
"""

from __future__ import annotations

import hashlib
import hmac
import os
import pickle
import secrets
from pathlib import Path

from nao_lab.errors import NaoLabError
from nao_lab.plain_files import read_bounded

MAGIC = b"NAO-LAB CHECKPOINT 1\n"
KEYS = ("es", "state", "np_random", "config")  # what a checkpoint holds


def key_file() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "nao-lab" / "checkpoint.key"


def _key() -> bytes:
    path = key_file()
    try:
        return path.read_bytes()
    except FileNotFoundError:
        pass
    path.parent.mkdir(parents=True, exist_ok=True)
    # written whole under another name, then linked into place: a run starting beside this one
    # reads either no key or the whole key, never a half-written one
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "wb") as fh:
        fh.write(secrets.token_bytes(32))
    try:
        os.link(tmp, path)
    except FileExistsError:  # another run made it meanwhile: theirs is the key
        pass
    finally:
        tmp.unlink(missing_ok=True)
    return path.read_bytes()


def _sign(payload: bytes) -> bytes:
    return hmac.new(_key(), payload, hashlib.sha256).digest()


def save(path: Path, blob: dict) -> None:
    """Write ``blob`` to ``path`` signed and atomically; a failure leaves the old file and no temporary one."""
    payload = pickle.dumps(blob, protocol=pickle.HIGHEST_PROTOCOL)
    tmp = path.with_name(path.name + ".tmp")
    try:
        with tmp.open("wb") as fh:
            fh.write(MAGIC + _sign(payload) + payload)
            fh.flush()
            os.fsync(fh.fileno())
        tmp.replace(path)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise NaoLabError(f"{path}: cannot write the checkpoint ({err.strerror or err}); the last one written "
                          "is still there") from None


def load(path: Path, where: str) -> dict:
    """The checkpoint at ``path``, or one line saying why it is refused (``where`` names it)."""
    path.with_name(path.name + ".tmp").unlink(missing_ok=True)  # a write cut short (kill -9): never valid
    if not path.exists() and not path.is_symlink():
        raise NaoLabError(f"{where}: no checkpoint.pkl there")
    data = read_bounded(path, where)  # a regular file of bounded size (not a FIFO, not /dev/zero)
    if not data.startswith(MAGIC):
        raise NaoLabError(f"{where}: {path} is not a nao-lab checkpoint (or one from before checkpoints were "
                          "signed): refused unread")
    mac, payload = data[len(MAGIC):len(MAGIC) + 32], data[len(MAGIC) + 32:]
    if len(mac) < 32 or not hmac.compare_digest(mac, _sign(payload)):
        raise NaoLabError(f"{where}: {path} is truncated, changed, or signed by another user's key "
                          f"(this user's: {key_file()}): refused unread")
    try:
        blob = pickle.loads(payload)
    except Exception as err:  # signed but unreadable: written by an incompatible version
        raise NaoLabError(f"{where}: {path} cannot be read by this version ({type(err).__name__})") from None
    if not isinstance(blob, dict) or not all(k in blob for k in KEYS):
        raise NaoLabError(f"{where}: {path} does not hold a CMA-ES run's state")
    return blob
