"""XML in and out: both formats, lossless round trips, one-line errors, safe parsing."""

from __future__ import annotations

import re

import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.behaviours.xml_io import BehaviourFileError
from nao_lab.robot import build_robot
from tests.conftest import shared_file

R0 = build_robot(0)


def test_fcp_files_load_with_their_sign_convention():
    b = xml_io.load(shared_file("fcp", "behaviors", "slot", "r0", "Get_Up_Front.xml"), R0)
    assert len(b.slots) == 9 and b.slots[0].delta == pytest.approx(0.2)
    first = b.slots[0].targets
    assert first["llj2"] == pytest.approx(14.641327)  # id 4: as written
    assert first["rlj2"] == pytest.approx(-14.641327)  # id 5: FCP flips it
    assert first["laj3"] == pytest.approx(6.9379196) and first["raj3"] == pytest.approx(-6.9379196)
    assert b.slots[1].targets["llj3"] == pytest.approx(265.17767)  # beyond the stop, kept (FCP clamps when sent)


def test_kick_lists_only_some_joints():
    b = xml_io.load(shared_file("fcp", "behaviors", "slot", "r0", "Kick_Motion.xml"), R0)
    assert set(b.slots[1].targets) == {"rlj1", "llj3", "rlj3", "llj4", "rlj4", "llj5"}


@pytest.mark.parametrize("fmt", ["dissertation", "fcp"])
def test_round_trip_is_lossless(fmt):
    b = SlotBehaviour((Slot(0.123456789, {"llj3": 12.3456789012345, "rlj2": -7.1, "laj4": -33.0}, "first"),
                       Slot(0.05, {"raj1": 1e-7})), name="x", description="a test", auto_head=True)
    text = xml_io.dumps(b, R0, fmt)
    again = xml_io.loads(text, R0, fmt=fmt)
    assert [s.targets for s in again.slots] == [s.targets for s in b.slots]
    assert [s.delta for s in again.slots] == [s.delta for s in b.slots]
    assert xml_io.dumps(again, R0, fmt) == text


@pytest.mark.parametrize("name", ["Get_Up_Back", "Get_Up_Front", "Kick_Motion"])
def test_fcp_files_survive_a_round_trip_through_both_formats(name):
    b = xml_io.load(shared_file("fcp", "behaviors", "slot", "r0", f"{name}.xml"), R0)
    fcp = xml_io.loads(xml_io.dumps(b, R0, "fcp"), R0)
    assert [s.targets for s in fcp.slots] == [s.targets for s in b.slots]


def test_dissertation_ids_may_carry_a_semicolon():
    text = '<behavior name="ArmsWideOpen" type="SlotBehavior"><slot name="Standing" delta="0.5"><move id="lleg1;" angle="0"/><move id="larm2;" angle="90"/></slot></behavior>'
    b = xml_io.loads(text, R0)
    assert b.name == "ArmsWideOpen" and b.slots[0].targets == {"llj1": 0.0, "laj2": 90.0}


@pytest.mark.parametrize("text, words", [
    ("<behavior><slot delta='0.1'>", "not XML"),
    ("just text", "not XML"),
    ("<behavior name='x' type='SlotBehavior'></behavior>", "no slots"),
    ("<behavior><slot delta='0.1'><move id='lleg9' angle='0'/></slot></behavior>", "unknown joint id 'lleg9'"),
    ("<behavior><slot delta='0.1'><move id='77' angle='0'/></slot></behavior>", "unknown joint id '77'"),
    ("<behavior><slot delta='0'><move id='lleg1' angle='0'/></slot></behavior>", "delta=0.0 must be > 0"),
    ("<behavior><slot delta='-1'><move id='lleg1' angle='0'/></slot></behavior>", "must be > 0"),
    ("<behavior><slot delta='0.1'><move id='lleg4' angle='20'/></slot></behavior>", "outside its range [-130, 1]"),
    ("<behavior><slot delta='0.1'><move id='lleg4' angle='nan'/></slot></behavior>", "angle='nan' is not a number"),
    ("<behavior><slot delta='0.1'><move id='lleg4' angle='-1e999'/></slot></behavior>", "is not finite"),
    ("<behavior><slot delta='x'/></behavior>", "delta='x' is not a number"),
    ("<plan/>", "expected <behavior>"),
])
def test_malformed_files_get_one_line_naming_file_and_line(tmp_path, text, words):
    path = tmp_path / "bad.xml"
    path.write_text("\n" + text)
    with pytest.raises(BehaviourFileError) as err:
        xml_io.load(path, R0)
    message = str(err.value)
    assert words in message and str(path) in message and "\n" not in message
    assert message.split(":")[1].isdigit()  # the line


def test_entities_are_refused_not_expanded(tmp_path):
    bomb = ('<?xml version="1.0"?><!DOCTYPE b [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;">]>'
            '<behavior><slot delta="0.1"><move id="lleg1" angle="0"/></slot></behavior>')
    with pytest.raises(BehaviourFileError, match="DOCTYPE"):
        xml_io.loads(bomb, R0)
    external = '<?xml version="1.0"?><!DOCTYPE b SYSTEM "file:///etc/passwd"><behavior/>'
    with pytest.raises(BehaviourFileError, match="DOCTYPE"):
        xml_io.loads(external, R0)


def test_missing_file(tmp_path):
    with pytest.raises(BehaviourFileError, match="no such file"):
        xml_io.load(tmp_path / "nope.xml", R0)


@pytest.mark.parametrize("body, words", [
    ('<slot delta="0_2"><move id="lleg1" angle="0"/></slot>', "delta='0_2' is not a number"),
    ('<slot delta="1e308"><move id="lleg1" angle="0"/></slot>', "must be > 0 s and at most 60 s"),
    ('<slot delta="0.2"><move id="lleg1" angle=" nan"/></slot>', "angle=' nan' is not a number"),
    ('<slot delta="0.2"><move id="lleg1" angle="-1"/><move id="lleg1" angle="-2"/></slot>', "lleg1 moves twice in one slot"),
    ('<slot delta="0.2"><move id="lleg1" angle="1"><move id="lleg2" angle="2"/></move></slot>', "<move> inside <move>"),
    ('<slot delta="0.2"><pause/></slot>', "<pause> inside <slot>, expected <move>"),
    ('<frame delta="0.2"/>', "<frame> inside <behavior>, expected <slot>"),
], ids=["underscore-number", "huge-delta", "nan-angle", "duplicate-joint", "nested-move", "unknown-in-slot",
        "unknown-in-behavior"])
def test_a_malformed_file_is_one_line_naming_the_line(body, words):
    from nao_lab.behaviours.xml_io import BehaviourFileError

    with pytest.raises(BehaviourFileError, match=re.escape(words)) as err:
        xml_io.loads(f'<behavior name="b" type="SlotBehavior">\n{body}\n</behavior>', where="b.xml")
    assert str(err.value).startswith("b.xml:2: ") and "\n" not in str(err.value)


def test_only_regular_files_of_a_behaviours_size_are_read(tmp_path):
    import os

    from nao_lab.behaviours.xml_io import MAX_BYTES, BehaviourFileError

    fifo = tmp_path / "pipe.xml"
    os.mkfifo(fifo)
    with pytest.raises(BehaviourFileError, match="not a regular file"):  # opening it would wait for a writer
        xml_io.load(fifo)
    big = tmp_path / "big.xml"
    big.write_text("<behavior>" + " " * MAX_BYTES + "</behavior>")
    with pytest.raises(BehaviourFileError, match="larger than a behaviour file can be"):
        xml_io.load(big)


def test_a_recorded_profile_that_is_not_one_is_one_line():
    from nao_lab.behaviours.xml_io import BehaviourFileError

    with pytest.raises(BehaviourFileError, match=r"b.xml:1: behaviour.profile='cubic': choose one of sinusoidal, linear"):
        xml_io.loads('<behavior behaviour.profile="cubic"><slot delta="0.1"/></behavior>', where="b.xml")
