"""Writes t1_kick_init.xml, the T1 kick search's initial solution (experiment=t1_kick): a right-foot
kick made by hand in a few trials on the lean world, which CMA-ES refines within 45 deg as the
dissertation refined FC Portugal's kick. From the ready stance: (1) the weight shifted onto the
left foot (both hips and ankles rolled 5 deg; 8 throws the T1 over), (2) the right leg drawn back
(hip 15, knee 70, ankle -20), (3) swung forward with the knee still bent (hip -60, knee 80: the
knee's 60 N m straightens faster than the hip's 45 N m swings, and a leg straightened in the swing
drives its foot into the ground), (4) the knee straightened into the ball (hip -50, knee 10).
Played alone it sends the ball 9.7 m forward and 4.8 m to the right, and falls
(mode=evaluate robot=t1 task=kick behaviour.file=experiments/league/t1_kick_init.xml).

    .venv/bin/python experiments/league/t1_kick_init.py
"""

from pathlib import Path

from nao_lab.robot.league_robots import read_league_robot

OUT = Path(__file__).with_name("t1_kick_init.xml")
ROLL = -5.0  # deg of hip and ankle roll that moves the weight to the left foot
SLOTS = (  # (delta s, joint -> deg over the ready stance's)
    (0.5, {}),
    (0.3, {"rlj1": 15.0, "rlj4": 70.0, "rlj5": -20.0}),
    (0.2, {"rlj1": -60.0, "rlj4": 80.0, "rlj5": -20.0}),
    (0.15, {"rlj1": -50.0, "rlj4": 10.0, "rlj5": 0.0}),
)


def main() -> None:
    spec = read_league_robot("T1")
    ready = dict(zip(spec.joint_names, spec.pose_deg("bent_knees")))
    shift = {"llj2": ROLL, "rlj2": ROLL, "llj6": -ROLL, "rlj6": -ROLL}
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             '<behavior name="t1_kick_init" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" '
             'task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" '
             'task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" '
             'sim.kd_rest="1.0" behaviour.profile="sinusoidal">']
    for delta, changes in SLOTS:
        q = dict(ready, **shift, **changes)
        lines.append(f'    <slot delta="{delta}">')
        lines += [f'        <move id="{n}" angle="{q[n]:.3f}"/>' for n in spec.controlled_joints]
        lines.append("    </slot>")
    lines.append("</behavior>")
    OUT.write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
