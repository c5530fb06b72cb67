"""Writes t1_getup_back_init.xml and t1_getup_front_init.xml, the T1's get-ups made by hand on the lean
world, the initial solutions of its get-up searches, as FC Portugal's get-ups were the NAO's. Searches from the joint ranges sat up and stayed there (experiments/league/t1_getup_back): the
T1's hips flex only 103 deg and its shoulders reach back only 69.9 deg, so it cannot fold over its feet
from sitting; its legs outweigh its torso, so it cannot roll back over its shoulders either. This one
goes through a crab: (1) sit up, the hands pressed behind (arms down, shoulders back 70 deg), (2) the
feet drawn in flat, (3) the hips lifted off the ground on hands and feet (a hip extension of 80 deg:
the legs' 45 N m lift the pelvis), (4) the hips brought over the feet (knees at their 134 deg, ankles
at their 49.8), (5) the torso thrown up by the hips and the arms forward, landing in a squat whose centre
of mass is over the feet, then (6-8) a rise slow enough not to carry over the toes. The arms are
held at kp 150 (the world's 20 leaves them limp under the torso's weight).

From the front it rolls onto its back first, then plays the same slots: (a) the hips extended 80 deg,
which lifts the torso (a cobra: the legs outweigh it), (b) the waist twisted 89.9 deg (its limit), the torso onto its
side, the left arm swung over (the right one forward: along the body its hand meets the thigh), (c) the
legs swung under it and the right one across, (d) straightened, the feet apart (crossed, they meet) and
the left arm still overhead (brought down along the body, its hand hits the thigh), then the arms out
to the sides as they lie after a fall on the back, held until it lies still. No self-contact deeper
than the resting overlap in these moves (the lean world measures it; the server judges none). Searches from the joint ranges knelt (experiments/league/t1_getup_front): the arms (18 N m)
cannot push the chest up, and a squat with its feet flat leans the torso 19 deg forward at most, so
no pose between lying on the front and a squat stands on the feet.

    .venv/bin/python experiments/league/t1_getup_init.py
    nao-lab mode=evaluate robot=t1 behaviour.file=experiments/league/t1_getup_back_init.xml            # the lean world
    nao-lab mode=evaluate robot=t1 sim=league behaviour.file=experiments/league/t1_getup_back_init.xml # rcssservermj
    nao-lab mode=evaluate robot=t1 sim=league behaviour.file=experiments/league/t1_getup_front_init.xml
"""

from pathlib import Path

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.robot import robot_of

HERE = Path(__file__).parent


def legs(hip: float, knee: float, ankle: float) -> dict[str, float]:
    """Both legs' pitch joints (deg); the rest of each leg at zero."""
    return {f"{s}lj{k}": v for s in "lr" for k, v in ((1, hip), (2, 0.0), (3, 0.0), (4, knee), (5, ankle), (6, 0.0))}


def arms(pitch: float) -> dict[str, float]:
    """Both shoulders pitched (deg), the arms rolled down along the body, the elbows straight."""
    return {"laj1": pitch, "raj1": pitch, "laj2": -75.0, "raj2": 75.0, "laj3": 0.0, "raj3": 0.0, "laj4": 0.0,
            "raj4": 0.0}


BACK = (  # (delta s, targets deg)
    (0.4, {**legs(-100, 0, 0), **arms(60)}),     # (1) sit up
    (0.4, {**legs(-100, 0, 0), **arms(69.9)}),     # the hands pressed behind
    (0.5, {**legs(-100, 100, -30), **arms(69.9)}),  # (2) the feet drawn in, flat
    (0.4, {**legs(-20, 100, -30), **arms(69.9)}),  # (3) the hips lifted: a crab
    (0.4, {**legs(-50, 134, -49.8), **arms(69.9)}),  # (4) the hips over the feet
    (0.3, {**legs(-103, 134, -49.8), **arms(-120)}),  # (5) the torso and arms thrown forward: a squat
    (0.4, {**legs(-60, 100, -40), **arms(-60)}),  # (6) rising
    (0.6, {**legs(-30, 60, -30), **arms(-30)}),  # (7) slower, the centre of mass kept over the feet
)
LIE = {**legs(0, 0, 0), **arms(0), "laj2": 0.0, "raj2": 0.0, "llj2": 10.0, "rlj2": -10.0, "tj1": 0.0}  # on the back,
# arms out as after a fall, the feet apart (after the roll, brought together, they meet)
ROLL = (
    (0.4, {**legs(80, 0, 0), **arms(0), "tj1": 0.0}),  # (a) the cobra
    (0.3, {**legs(80, 0, 0), **arms(0), "laj1": -180.0, "raj1": -30.0, "tj1": 89.9}),  # (b) onto its side
    (0.3, {**legs(-60, 0, 0), **arms(0), "laj1": -180.0, "rlj2": -40.0, "tj1": 89.9}),  # (c) the legs under, across
    (0.4, {**LIE, "laj1": -180.0}),  # (d) straightened, the arm still over
    (0.4, LIE),  # and still
)
SIDES = {"back": BACK, "front": ROLL + BACK}


def main() -> None:
    t1 = robot_of("T1")
    for side, slots in SIDES.items():
        out = HERE / f"t1_getup_{side}_init.xml"
        recorded = {"robot.model": "T1", "task.name": "getup", "sim.engine": "league", "task.fall": side,
                    "task.start": "fall", "task.after_pose": "bent_knees", "task.after_move": "harmonised",
                    "sim.kp_legs": "200.0", "sim.kd_legs": "5.0", "sim.kp_rest": "150.0", "sim.kd_rest": "3.0"}
        xml_io.save(SlotBehaviour(tuple(Slot(d, dict(q)) for d, q in slots), name=out.stem, recorded=recorded), out, t1)
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
