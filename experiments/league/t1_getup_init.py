"""Writes t1_getup_back_init.xml, the T1's get-up from the back made by hand on the lean world, the
initial solution of the T1 get-up search (experiment=t1_getup_back), as FC Portugal's get-ups were the
NAO's. Searches from the joint ranges sat up and stayed there (experiments/league/t1_getup_back): the
T1's hips flex only 103 deg and its shoulders reach back only 69.9 deg, so it cannot fold over its feet
from sitting; its legs outweigh its torso, so it cannot roll back over its shoulders either. This one
goes through a crab: (1) sit up, the hands pressed behind (arms down, shoulders back 70 deg), (2) the
feet drawn in flat, (3) the hips lifted off the ground on hands and feet (a hip extension of 80 deg:
the legs' 45 N m lift the pelvis), (4) the hips brought over the feet (knees at their 134 deg, ankles
at their 49.8), (5) the torso thrown up by the hips and the arms forward, landing in a squat whose centre
of mass is over the feet, then (6-8) a rise slow enough not to carry over the toes. The arms are
held at kp 150 (the world's 20 leaves them limp under the torso's weight).

    .venv/bin/python experiments/league/t1_getup_init.py
    nao-lab mode=evaluate robot=t1 behaviour.file=experiments/league/t1_getup_back_init.xml            # the lean world
    nao-lab mode=evaluate robot=t1 sim=league behaviour.file=experiments/league/t1_getup_back_init.xml # rcssservermj
"""

from pathlib import Path

from nao_lab.robot.league_robots import read_league_robot

OUT = Path(__file__).with_name("t1_getup_back_init.xml")


def legs(hip: float, knee: float, ankle: float) -> dict[str, float]:
    """Both legs' pitch joints (deg); the rest of each leg at zero."""
    return {f"{s}lj{k}": v for s in "lr" for k, v in ((1, hip), (2, 0.0), (3, 0.0), (4, knee), (5, ankle), (6, 0.0))}


def arms(pitch: float) -> dict[str, float]:
    """Both shoulders pitched (deg), the arms rolled down along the body, the elbows straight."""
    return {"laj1": pitch, "raj1": pitch, "laj2": -75.0, "raj2": 75.0, "laj3": 0.0, "raj3": 0.0, "laj4": 0.0,
            "raj4": 0.0}


SLOTS = (  # (delta s, targets deg)
    (0.4, {**legs(-100, 0, 0), **arms(60)}),     # (1) sit up
    (0.4, {**legs(-100, 0, 0), **arms(69.9)}),     # the hands pressed behind
    (0.5, {**legs(-100, 100, -30), **arms(69.9)}),  # (2) the feet drawn in, flat
    (0.4, {**legs(-20, 100, -30), **arms(69.9)}),  # (3) the hips lifted: a crab
    (0.4, {**legs(-50, 134, -49.8), **arms(69.9)}),  # (4) the hips over the feet
    (0.3, {**legs(-103, 134, -49.8), **arms(-120)}),  # (5) the torso and arms thrown forward: a squat
    (0.4, {**legs(-60, 100, -40), **arms(-60)}),  # (6) rising
    (0.6, {**legs(-30, 60, -30), **arms(-30)}),  # (7) slower, the centre of mass kept over the feet
)


def main() -> None:
    spec = read_league_robot("T1")
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             '<behavior name="t1_getup_back_init" type="SlotBehavior" robot.model="T1" task.name="getup" '
             'sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" '
             'task.after_move="harmonised" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="150.0" '
             'sim.kd_rest="3.0" behaviour.profile="sinusoidal">']
    for delta, q in SLOTS:
        lines.append(f'    <slot delta="{delta}">')
        lines += [f'        <move id="{n}" angle="{q[n]:.3f}"/>' for n in spec.controlled_joints if n in q]
        lines.append("    </slot>")
    lines.append("</behavior>")
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
