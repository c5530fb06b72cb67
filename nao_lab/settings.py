"""What every settings dataclass shares: its fields coerced to their declared types.

The settings dataclasses (physics, server, referee, tasks, rewards, behaviour, optimiser) are
both Hydra's schemas (``nao_lab.config`` stores them in the ConfigStore, the YAML files in
``conf/`` extend them) and the runtime objects (``OmegaConf.to_object`` builds them). A
choice is a ``StrEnum``: OmegaConf checks it at compose time, and a settings object built in
code from a plain string (``RefereeSettings(mode="simspark")``, ``gymnasium.make`` kwargs) is
checked here, in one line naming the key. OmegaConf hands sequences over as lists; a field
declared as a tuple becomes one, of the declared length.

A default has one home, the YAML of the class's default option: a field declared ``= CONF`` (or
``within(CONF, lo, hi)``) takes its default from that file when the class is made
(``defaults_from("task/getup")``), so the value and its comment are written once, in ``conf/``;
the class gives the type and the range.

Numbers are bounded here too: every float (alone, or in a tuple) must be finite, and a field
declared with ``within(default, lo, hi)`` (``at_least``, ``above``, ``fraction``) must lie in its
range, the range in the message (sizes, counts and times have caps, so a slip of the keyboard is
one line, not a run that allocates until memory runs out or never ends). A bound is declared on
its field, once; ``__post_init__`` checks only what involves two fields.

Why not pydantic's validation (installed with Ray): measured here, importing it and building an
adapter for each of the ~300 fields costs 0.29 + 0.17 s in every process that reads settings (the
CLI, each worker, each test's subprocess), against 1.19 s for all of ``nao_lab.config`` today;
OmegaConf already checks the types at compose time, and the bounds here are 30 lines.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from enum import Enum

from omegaconf import OmegaConf

from nao_lab.paths import CONF_DIR


class _FromConf:
    def __repr__(self) -> str:
        return "CONF"


CONF = _FromConf()  # a field's default: its class's conf file's (``defaults_from``)


def conf_keys(option: str, section: str | None = None) -> dict:
    """The keys ``conf/<option>.yaml`` sets itself (its defaults list aside; ``section``: those of
    one of its nodes), as plain values."""
    data = OmegaConf.to_container(OmegaConf.load(CONF_DIR / f"{option}.yaml"), resolve=False)
    data.pop("defaults", None)
    return data[section] if section else data


def _frozen(value):
    return tuple(_frozen(v) for v in value) if isinstance(value, list) else value


def defaults_from(option: str, section: str | None = None, *, also: tuple[str, ...] = ()):
    """A settings class whose ``CONF`` fields take their defaults from ``conf/<option>.yaml`` (its
    node ``section``; apply before ``@dataclass``), and from the options ``also`` names (a group
    composed into the class's node, such as ``noise/evaluation``); a field no file sets is an
    error at import."""
    where = " + ".join([f"conf/{option}.yaml" + (f" {section}:" if section else ""), *(f"conf/{o}.yaml" for o in also)])

    def apply(cls):
        values = conf_keys(option, section)
        for extra in also:
            values.update(conf_keys(extra))
        for name, value in list(vars(cls).items()):
            field = value if isinstance(value, dataclasses.Field) else None
            if (field.default if field is not None else value) is not CONF:
                continue
            if name not in values:
                raise TypeError(f"{cls.__name__}.{name}: {where} sets no {name}")
            default = _frozen(values[name])
            if isinstance(default, str) and "${" in default:
                raise TypeError(f"{cls.__name__}.{name}: {where}'s {name} is an interpolation, not a default")
            if field is not None:
                field.default = default
            else:
                setattr(cls, name, default)
        cls.DEFAULTS_FILE = where
        return cls
    return apply


def _unwrap_optional(tp):
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0]
    return tp


def within(default, lo=None, hi=None, *, open_lo: bool = False):
    """A dataclass field whose value must lie in [lo, hi] ((lo, hi] with ``open_lo``; None: no bound)."""
    return dataclasses.field(default=default, metadata={"range": (lo, hi, open_lo)})


def at_least(default, lo=0.0):
    """A field that must be >= ``lo`` (a length, a weight, a noise's std)."""
    return within(default, lo)


def above(default, lo=0.0):
    """A field that must be > ``lo`` (a rate, a speed, a step)."""
    return within(default, lo, open_lo=True)


def fraction(default):
    """A field in [0, 1] (a share, a restitution, an error reduction)."""
    return within(default, 0.0, 1.0)


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def check_bounds(obj, key: str) -> None:
    """Every float field finite, every ``within`` field in its range; one line naming the key."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        values = value if isinstance(value, (tuple, list)) else (value,)
        for v in values:
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{key}.{f.name}={value} must be a finite number")
        lo, hi, open_lo = f.metadata.get("range", (None, None, False))
        for v in values:
            if not _number(v):
                continue
            low = lo is not None and (v <= lo if open_lo else v < lo)
            if low or (hi is not None and v > hi):
                if hi is None:
                    raise ValueError(f"{key}.{f.name}={value} must be {'>' if open_lo else '>='} {lo}")
                left = "(" if open_lo else "["
                span = f"{left}{'-inf' if lo is None else lo}, {hi}]"
                raise ValueError(f"{key}.{f.name}={value} must be in {span}")


def coerce_fields(obj, key: str) -> None:
    """Coerce ``obj``'s fields in place (it may be frozen): strings to their Enum, lists to tuples.

    ``key`` names the config group in messages (``sim``, ``task``, ...)."""
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if value is None:
            continue
        tp = _unwrap_optional(hints[f.name])
        if isinstance(tp, type) and issubclass(tp, Enum):
            if not isinstance(value, tp):
                try:
                    value = tp(value)
                except ValueError:
                    raise ValueError(f"{key}.{f.name}={value!r}: choose one of {', '.join(m.value for m in tp)}") from None
        elif typing.get_origin(tp) is tuple:
            args = typing.get_args(tp)
            value = tuple(value)
            if args and args[-1] is not Ellipsis and len(value) != len(args):
                raise ValueError(f"{key}.{f.name}={list(value)} must have {len(args)} values")
        object.__setattr__(obj, f.name, value)
    check_bounds(obj, key)


def choices(enum: type[Enum]) -> str:
    return ", ".join(m.value for m in enum)
