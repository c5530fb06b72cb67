"""Records written as JSON: strict JSON (no NaN), atomically, a failure one line naming the path."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

from nao_lab.errors import NaoLabError


def _clean(value, path: str, absent: list[str]):
    if isinstance(value, float) and not math.isfinite(value):
        absent.append(path)
        return None
    if isinstance(value, dict):
        return {k: _clean(v, f"{path}.{k}" if path else str(k), absent) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v, f"{path}[{i}]", absent) for i, v in enumerate(value)]
    return value


def write_json(path: Path, record: dict) -> None:
    """``record`` as strict JSON: a value that is not a finite number is written as null, and
    ``not_finite`` lists those keys (a failed simulation, or no trial to average)."""
    absent: list[str] = []
    clean = _clean(dict(record), "", absent)
    if absent:  # why they are null, for whoever reads the file
        clean["not_finite"] = {"keys": absent, "why": "no finite value: a failed simulation, or no trial to average"}
    tmp = Path(path).with_name(Path(path).name + ".tmp")
    try:
        tmp.write_text(json.dumps(clean, indent=2, allow_nan=False))
        os.replace(tmp, path)
    except OSError as err:
        tmp.unlink(missing_ok=True)
        raise NaoLabError(f"{path}: cannot be written ({err.strerror or err})") from None
