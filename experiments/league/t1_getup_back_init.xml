<?xml version="1.0" encoding="utf-8"?>
<behavior name="t1_getup_back_init" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="150.0" sim.kd_rest="3.0" behaviour.profile="sinusoidal">
    <slot delta="0.4">
        <move id="laj1" angle="60.0"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="60.0"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-100.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="0.0"/>
        <move id="llj5" angle="0.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-100.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="0.0"/>
        <move id="rlj5" angle="0.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.4">
        <move id="laj1" angle="69.9"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="69.9"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-100.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="0.0"/>
        <move id="llj5" angle="0.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-100.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="0.0"/>
        <move id="rlj5" angle="0.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.5">
        <move id="laj1" angle="69.9"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="69.9"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-100.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="100.0"/>
        <move id="llj5" angle="-30.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-100.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="100.0"/>
        <move id="rlj5" angle="-30.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.4">
        <move id="laj1" angle="69.9"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="69.9"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-20.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="100.0"/>
        <move id="llj5" angle="-30.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-20.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="100.0"/>
        <move id="rlj5" angle="-30.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.4">
        <move id="laj1" angle="69.9"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="69.9"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-50.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="134.0"/>
        <move id="llj5" angle="-49.8"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-50.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="134.0"/>
        <move id="rlj5" angle="-49.8"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.3">
        <move id="laj1" angle="-120.0"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="-120.0"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-103.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="134.0"/>
        <move id="llj5" angle="-49.8"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-103.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="134.0"/>
        <move id="rlj5" angle="-49.8"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.4">
        <move id="laj1" angle="-60.0"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="-60.0"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-60.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="100.0"/>
        <move id="llj5" angle="-40.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-60.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="100.0"/>
        <move id="rlj5" angle="-40.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
    <slot delta="0.6">
        <move id="laj1" angle="-30.0"/>
        <move id="laj2" angle="-75.0"/>
        <move id="laj3" angle="0.0"/>
        <move id="laj4" angle="0.0"/>
        <move id="raj1" angle="-30.0"/>
        <move id="raj2" angle="75.0"/>
        <move id="raj3" angle="0.0"/>
        <move id="raj4" angle="0.0"/>
        <move id="llj1" angle="-30.0"/>
        <move id="llj2" angle="0.0"/>
        <move id="llj3" angle="0.0"/>
        <move id="llj4" angle="60.0"/>
        <move id="llj5" angle="-30.0"/>
        <move id="llj6" angle="0.0"/>
        <move id="rlj1" angle="-30.0"/>
        <move id="rlj2" angle="0.0"/>
        <move id="rlj3" angle="0.0"/>
        <move id="rlj4" angle="60.0"/>
        <move id="rlj5" angle="-30.0"/>
        <move id="rlj6" angle="0.0"/>
    </slot>
</behavior>
