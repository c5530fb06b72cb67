"""Slot behaviours in and out of XML: the dissertation's format and FC Portugal's.

Dissertation (``format="dissertation"``)::

    <behavior name="ArmsWideOpen" type="SlotBehavior">
      <slot name="Standing" delta="0.5"> <move id="lleg1;" angle="0"/> ... </slot>
    </behavior>

ids are FC Portugal's joint names (``head1``, ``lleg1`` .. ``rarm4``, type 4 ``lleg7``), a
trailing ``;`` allowed; angles in degrees, the server's raw sign.

FC Portugal (``format="fcp"``)::

    <behavior description="..." auto_head="0"> <slot delta="0.2"> <move id="0" angle="..."/> ...

ids are its joint indices 0..21 (22, 23: toes) and angles are in its symmetry-fixed sign
convention: ids 5, 13, 17, 18, 20 (rleg2, rleg6, rarm2, larm3, larm4) are negated against the
server's raw sign (fcp/SOURCE.md); reading and writing convert.

Parsing is safe: a DOCTYPE (and with it any entity, internal or external) is refused before
anything is expanded. Every problem is one ``BehaviourFileError`` line naming the file and the
line: not XML, no slots, an unknown joint id, delta <= 0, a non-numeric or non-finite angle, or,
in the dissertation format, an angle outside the joint's range. FC Portugal's own optimised
files send targets beyond the ranges on purpose (its engine clamps them when sent, e.g. a 265
degree hip pitch in Get_Up_Front), so the FC Portugal format accepts them within a full turn
(``FCP_MAX_ANGLE``) and the player clamps.

Writing keeps every float's shortest exact repr, so a round trip in either format is lossless.
"""

from __future__ import annotations

import math
import re
import stat
import xml.parsers.expat
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from nao_lab.behaviours.gait import GaitBehaviour
from nao_lab.behaviours.slots import Profile, Slot, SlotBehaviour
from nao_lab.errors import NaoLabError
from nao_lab.robot import facts as F
from nao_lab.robot.model import RobotModel, build_robot

FORMATS = ("dissertation", "fcp")


class BehaviourFileError(NaoLabError):
    """A behaviour file that cannot be used; the message names the file and the line."""


@dataclass
class _Element:
    tag: str
    attrs: dict[str, str]
    line: int
    children: list["_Element"]


def _parse_tree(text: str, where: str) -> _Element:
    """A minimal expat tree with line numbers; DOCTYPE and entities are refused, not expanded."""
    parser = xml.parsers.expat.ParserCreate()
    root: list[_Element] = []
    stack: list[_Element] = []

    def refuse_doctype(*_args):
        raise BehaviourFileError(f"{where}:{parser.CurrentLineNumber}: DOCTYPE/entities are not allowed in a behaviour file")

    def start(tag, attrs):
        el = _Element(tag, dict(attrs), parser.CurrentLineNumber, [])
        (stack[-1].children if stack else root).append(el)
        stack.append(el)

    def end(_tag):
        stack.pop()

    parser.StartDoctypeDeclHandler = refuse_doctype
    parser.EntityDeclHandler = refuse_doctype
    parser.ExternalEntityRefHandler = refuse_doctype
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as err:
        raise BehaviourFileError(f"{where}:{err.lineno}: not XML ({xml.parsers.expat.ErrorString(err.code)})") from None
    if not root:
        raise BehaviourFileError(f"{where}:1: not XML (no element)")
    return root[0]


# a plain decimal number: Python's float() also takes "0_2", "inf", "nan" and " 1 "
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")
MAX_BYTES = 1_000_000  # a behaviour file is a few kB; a larger one is not one
MAX_DELTA = 60.0  # s: a slot longer than any episode is a typo


FCP_MAX_ANGLE = 360.0  # deg: the largest target an FC Portugal-format file may send (its own go to 265)


def _float(value: str | None, what: str, where: str, line: int) -> float:
    if value is None or not _NUMBER.fullmatch(value.strip()):
        raise BehaviourFileError(f"{where}:{line}: {what}={value!r} is not a number")
    x = float(value)
    if not math.isfinite(x):
        raise BehaviourFileError(f"{where}:{line}: {what}={value!r} is not finite")
    return x


def _file_id(robot, joint) -> str:
    """A joint's id in the dissertation's format: FC Portugal's name for a NAO's (``lleg1``), the
    server's perceptor name for a league 2026 robot's (``llj1``: it has no FC Portugal names)."""
    return joint.fcp_id if isinstance(robot, RobotModel) else joint.name


def _joint_by_fcp_id(robot) -> dict[str, str]:
    return {_file_id(robot, j): j.name for j in robot.joints}


def writes_fcp(robot, behaviour=None) -> bool:
    """Can ``robot``'s behaviours (``behaviour``: this one) be written in FC Portugal's format? (Its
    ids are the NAO's; a gait has no slots.)"""
    return isinstance(robot, RobotModel) and not isinstance(behaviour, GaitBehaviour)


def _nao_only(robot, where: str) -> None:
    if not isinstance(robot, RobotModel):
        raise BehaviourFileError(f"{where}: FC Portugal's numeric format is the NAO's; a {robot.name} behaviour "
                                 f"names its joints (<move id=\"llj1\" .../>, the server's perceptor names)")


def _joint_by_index(robot) -> dict[int, str]:
    return {j.index: j.name for j in robot.joints} if isinstance(robot, RobotModel) else {}


def detect_format(root: _Element) -> str:
    """FC Portugal's files use numeric move ids (and description/auto_head); the dissertation's names."""
    for slot in root.children:
        for move in slot.children:
            return "fcp" if move.attrs.get("id", "").strip().rstrip(";").isdigit() else "dissertation"
    return "fcp" if "description" in root.attrs else "dissertation"


def loads(text: str, robot: RobotModel | None = None, where: str = "<string>", fmt: str | None = None) -> SlotBehaviour:
    """Parse behaviour XML (format detected unless ``fmt`` is given)."""
    robot = robot or build_robot(0)
    root = _parse_tree(text, where)
    if root.tag == "gait":
        raise BehaviourFileError(f"{where}:{root.line}: a gait, not slots: play it with behaviour=gait")
    if root.tag != "behavior":
        raise BehaviourFileError(f"{where}:{root.line}: the root element is <{root.tag}>, expected <behavior>")
    fmt = fmt or detect_format(root)
    if fmt not in FORMATS:
        raise ValueError(f"behaviour format {fmt!r}: choose one of {', '.join(FORMATS)}")
    if fmt == "fcp":
        _nao_only(robot, where)
    by_name, by_index = _joint_by_fcp_id(robot), _joint_by_index(robot)
    slots = []
    for el in root.children:
        if el.tag != "slot":
            raise BehaviourFileError(f"{where}:{el.line}: <{el.tag}> inside <behavior>, expected <slot>")
        delta = _float(el.attrs.get("delta"), "delta", where, el.line)
        if not 0 < delta <= MAX_DELTA:
            raise BehaviourFileError(f"{where}:{el.line}: slot delta={delta} must be > 0 s and at most {MAX_DELTA:g} s")
        targets: dict[str, float] = {}
        for move in el.children:
            if move.tag != "move":
                raise BehaviourFileError(f"{where}:{move.line}: <{move.tag}> inside <slot>, expected <move>")
            if move.children:
                raise BehaviourFileError(f"{where}:{move.children[0].line}: <{move.children[0].tag}> inside <move>")
            raw_id = move.attrs.get("id", "").strip().rstrip(";").strip()
            angle = _float(move.attrs.get("angle"), "angle", where, move.line)
            if fmt == "fcp":
                if not raw_id.isdigit() or int(raw_id) not in by_index:
                    raise BehaviourFileError(f"{where}:{move.line}: unknown joint id {raw_id!r} (FC Portugal ids 0..{len(robot.joints) - 1})")
                joint = by_index[int(raw_id)]
                if abs(angle) > FCP_MAX_ANGLE:  # past a stop is FC Portugal's habit, past a turn a slip
                    raise BehaviourFileError(f"{where}:{move.line}: angle {angle:g} of id {raw_id} is beyond "
                                             f"+-{FCP_MAX_ANGLE:g} deg (FC Portugal's files send targets past a joint's "
                                             "stop, which the player clamps, never past a full turn)")
                if joint in F.FCP_SIGN_FLIPPED:
                    angle = -angle
            else:
                if raw_id not in by_name:
                    raise BehaviourFileError(f"{where}:{move.line}: unknown joint id {raw_id!r} (expected {', '.join(list(by_name)[:3])}, ...)")
                joint = by_name[raw_id]
                lo, hi = robot.joint[joint].range_deg
                if not lo - 1e-9 <= angle <= hi + 1e-9:
                    raise BehaviourFileError(f"{where}:{move.line}: angle {angle} of {raw_id} is outside its range [{lo:g}, {hi:g}] deg")
            if joint in targets:
                raise BehaviourFileError(f"{where}:{move.line}: joint {raw_id} moves twice in one slot")
            targets[joint] = angle
        slots.append(Slot(delta, targets, el.attrs.get("name")))
    if not slots:
        raise BehaviourFileError(f"{where}:{root.line}: the behaviour has no slots")
    rec = _recorded(root)
    try:  # SlotBehaviour checks the profile
        return SlotBehaviour(tuple(slots), name=root.attrs.get("name", Path(where).stem if where != "<string>" else "behaviour"),
                             description=root.attrs.get("description", ""), auto_head=root.attrs.get("auto_head", "0") == "1",
                             profile=rec.get("behaviour.profile", Profile.sinusoidal.value), recorded=rec)
    except ValueError as err:
        raise BehaviourFileError(f"{where}:{root.line}: {err}") from None


def _read(path: Path) -> str:
    """The file's text: a regular file (not a device, a FIFO or a directory) under ``MAX_BYTES``."""
    try:
        info = path.stat()
    except FileNotFoundError:
        raise BehaviourFileError(f"{path}: no such file") from None
    except OSError as err:
        raise BehaviourFileError(f"{path}: cannot be read ({err.strerror})") from None
    if not stat.S_ISREG(info.st_mode):
        raise BehaviourFileError(f"{path}: not a regular file")
    if info.st_size > MAX_BYTES:
        raise BehaviourFileError(f"{path}: {info.st_size} bytes, larger than a behaviour file can be ({MAX_BYTES})")
    try:
        return path.read_text()
    except (OSError, UnicodeDecodeError) as err:
        raise BehaviourFileError(f"{path}: cannot be read ({err})") from None


def read(path: str | Path) -> str:
    """A behaviour file's text, checked as ``load`` checks it (one line for a missing, odd or huge file)."""
    return _read(Path(path))


def load(path: str | Path, robot: RobotModel | None = None, fmt: str | None = None) -> SlotBehaviour:
    path = Path(path)
    return loads(_read(path), robot, str(path), fmt)


def _recorded(root: _Element) -> dict[str, str]:
    """The root's dotted attributes: the config keys the file records (``nao_lab.replay``)."""
    return {k: v for k, v in root.attrs.items() if "." in k}


def recorded(path: str | Path) -> dict[str, str]:
    """What a nao-lab file records of how it is played ({} for FC Portugal's and older files)."""
    path = Path(path)
    return _recorded(_parse_tree(_read(path), str(path)))


def dumps(behaviour: SlotBehaviour, robot: RobotModel | None = None, fmt: str = "dissertation") -> str:
    robot = robot or build_robot(0)
    if fmt not in FORMATS:
        raise ValueError(f"behaviour format {fmt!r}: choose one of {', '.join(FORMATS)}")
    if fmt == "fcp":
        _nao_only(robot, behaviour.name)
    lines = ['<?xml version="1.0" encoding="utf-8"?>']
    # how the file is played, as attributes both formats' readers pass over (nao_lab.replay)
    played = {**behaviour.recorded, "behaviour.profile": behaviour.profile.value}
    extra = "".join(f" {k}={quoteattr(str(v))}" for k, v in played.items())
    if fmt == "fcp":
        lines.append(f"<behavior description={quoteattr(behaviour.description or behaviour.name)} auto_head=\"{int(behaviour.auto_head)}\"{extra}>")
    else:
        lines.append(f"<behavior name={quoteattr(behaviour.name)} type=\"SlotBehavior\"{extra}>")
    order = {n: i for i, n in enumerate(robot.joint_names)}
    for s in behaviour.slots:
        name = f" name={quoteattr(s.name)}" if s.name is not None and fmt == "dissertation" else ""
        lines.append(f"    <slot{name} delta=\"{s.delta!r}\">")
        for joint in sorted(s.targets, key=order.__getitem__):
            j = robot.joint[joint]
            angle = s.targets[joint]
            if fmt == "fcp":
                if joint in F.FCP_SIGN_FLIPPED:
                    angle = -angle
                ident = str(j.index)
            else:
                ident = _file_id(robot, j)
            lines.append(f"        <move id=\"{ident}\" angle=\"{float(angle)!r}\"/>")
        lines.append("    </slot>")
    lines.append("</behavior>")
    return "\n".join(lines) + "\n"


def save(behaviour: SlotBehaviour | GaitBehaviour, path: str | Path, robot: RobotModel | None = None,
         fmt: str = "dissertation") -> None:
    """Write atomically (a temporary file renamed into place): a reader never sees half a file."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(dumps_gait(behaviour) if isinstance(behaviour, GaitBehaviour) else dumps(behaviour, robot, fmt))
    tmp.replace(path)


# -- gaits (behaviour=gait) -------------------------------------------------------------------
# <gait name="..." description="..." task.name="walk" ...> <param name="period" value="0.5"/> ... </gait>
# each parameter by name (nao_lab.behaviours.gait PARAMS), a missing one at its default; the root's
# dotted attributes record how it was played, as a slot file's do.

def dumps_gait(gait: GaitBehaviour) -> str:
    extra = "".join(f" {k}={quoteattr(str(v))}" for k, v in gait.recorded.items())
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             f"<gait name={quoteattr(gait.name)} description={quoteattr(gait.description)}{extra}>"]
    lines += [f"    <param name=\"{k}\" value=\"{float(v)!r}\"/>" for k, v in gait.params.items()]
    lines.append("</gait>")
    return "\n".join(lines) + "\n"


def loads_gait(text: str, where: str = "<string>") -> GaitBehaviour:
    root = _parse_tree(text, where)
    if root.tag == "behavior":
        raise BehaviourFileError(f"{where}:{root.line}: slots, not a gait: play it with behaviour=slots")
    if root.tag != "gait":
        raise BehaviourFileError(f"{where}:{root.line}: the root element is <{root.tag}>, expected <gait>")
    values: dict[str, float] = {}
    for el in root.children:
        if el.tag != "param" or el.children:
            raise BehaviourFileError(f"{where}:{el.line}: <{el.tag}> inside <gait>, expected <param name=.. value=../>")
        name = el.attrs.get("name", "")
        if name in values:
            raise BehaviourFileError(f"{where}:{el.line}: parameter {name!r} given twice")
        values[name] = _float(el.attrs.get("value"), name or "value", where, el.line)
    try:
        return GaitBehaviour(values, name=root.attrs.get("name", "gait"), description=root.attrs.get("description", ""),
                             recorded=_recorded(root))
    except ValueError as err:
        raise BehaviourFileError(f"{where}:{root.line}: {err}") from None


def load_gait(path: str | Path) -> GaitBehaviour:
    path = Path(path)
    return loads_gait(_read(path), str(path))
