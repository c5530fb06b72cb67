"""Writes t1_getup_front_from_back.xml, the initial solution of the T1's front get-up search at stage
four: the hand-made roll onto the back (t1_getup_init.py's ROLL, its last hold lengthened to HOLD: a
searched get-up from the back, fast and tuned to the robot as a fall leaves it, stands after the roll in
2 of 20 lean trials after the hand-made 0.4 s hold and in 20 of 20 after 0.8 s) followed by that get-up,
played with its own gains (its file's).

    .venv/bin/python experiments/league/t1_getup_front_from_back.py experiments/league/t1_getup_clean_back/best.xml
    nao-lab experiment=t1_getup_clean task.fall=front behaviour.init_file=experiments/league/t1_getup_front_from_back.xml \\
        behaviour.slots=13 behaviour.symmetric=false hydra.run.dir=experiments/league/t1_getup_clean_front

The committed search (experiments/league/t1_getup_clean_front, its init.xml this file as written) took
the back search's best: experiments/league/t1_getup_clean_back/best.xml (its generation 169).
"""

import runpy
import sys
from pathlib import Path

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.robot import robot_of

HERE = Path(__file__).parent
OUT = HERE / "t1_getup_front_from_back.xml"
HOLD = 0.8  # s lying still on the back after the roll


def main(back_file: str) -> None:
    t1 = robot_of("T1")
    back = xml_io.load(back_file, t1)
    roll = list(runpy.run_path(str(HERE / "t1_getup_init.py"))["ROLL"])
    roll[-1] = (HOLD, roll[-1][1])
    front = SlotBehaviour(tuple(Slot(d, dict(q)) for d, q in roll) + back.slots, name="t1_getup_front_from_back",
                          profile=back.profile, recorded=dict(back.recorded, **{"task.fall": "front"}))
    xml_io.save(front, OUT, t1)
    print(f"wrote {OUT} (the roll, then {back_file}'s {len(back.slots)} slots)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
