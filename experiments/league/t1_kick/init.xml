<?xml version="1.0" encoding="utf-8"?>
<behavior name="t1_kick_init" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.5">
        <move id="laj1" angle="0.000"/>
        <move id="laj2" angle="-75.000"/>
        <move id="laj3" angle="0.000"/>
        <move id="laj4" angle="0.000"/>
        <move id="raj1" angle="0.000"/>
        <move id="raj2" angle="75.000"/>
        <move id="raj3" angle="0.000"/>
        <move id="raj4" angle="-0.000"/>
        <move id="tj1" angle="0.000"/>
        <move id="llj1" angle="-15.000"/>
        <move id="llj2" angle="-5.000"/>
        <move id="llj3" angle="0.000"/>
        <move id="llj4" angle="30.000"/>
        <move id="llj5" angle="-15.000"/>
        <move id="llj6" angle="5.000"/>
        <move id="rlj1" angle="-15.000"/>
        <move id="rlj2" angle="-5.000"/>
        <move id="rlj3" angle="-0.000"/>
        <move id="rlj4" angle="30.000"/>
        <move id="rlj5" angle="-15.000"/>
        <move id="rlj6" angle="5.000"/>
    </slot>
    <slot delta="0.3">
        <move id="laj1" angle="0.000"/>
        <move id="laj2" angle="-75.000"/>
        <move id="laj3" angle="0.000"/>
        <move id="laj4" angle="0.000"/>
        <move id="raj1" angle="0.000"/>
        <move id="raj2" angle="75.000"/>
        <move id="raj3" angle="0.000"/>
        <move id="raj4" angle="-0.000"/>
        <move id="tj1" angle="0.000"/>
        <move id="llj1" angle="-15.000"/>
        <move id="llj2" angle="-5.000"/>
        <move id="llj3" angle="0.000"/>
        <move id="llj4" angle="30.000"/>
        <move id="llj5" angle="-15.000"/>
        <move id="llj6" angle="5.000"/>
        <move id="rlj1" angle="15.000"/>
        <move id="rlj2" angle="-5.000"/>
        <move id="rlj3" angle="-0.000"/>
        <move id="rlj4" angle="70.000"/>
        <move id="rlj5" angle="-20.000"/>
        <move id="rlj6" angle="5.000"/>
    </slot>
    <slot delta="0.2">
        <move id="laj1" angle="0.000"/>
        <move id="laj2" angle="-75.000"/>
        <move id="laj3" angle="0.000"/>
        <move id="laj4" angle="0.000"/>
        <move id="raj1" angle="0.000"/>
        <move id="raj2" angle="75.000"/>
        <move id="raj3" angle="0.000"/>
        <move id="raj4" angle="-0.000"/>
        <move id="tj1" angle="0.000"/>
        <move id="llj1" angle="-15.000"/>
        <move id="llj2" angle="-5.000"/>
        <move id="llj3" angle="0.000"/>
        <move id="llj4" angle="30.000"/>
        <move id="llj5" angle="-15.000"/>
        <move id="llj6" angle="5.000"/>
        <move id="rlj1" angle="-60.000"/>
        <move id="rlj2" angle="-5.000"/>
        <move id="rlj3" angle="-0.000"/>
        <move id="rlj4" angle="80.000"/>
        <move id="rlj5" angle="-20.000"/>
        <move id="rlj6" angle="5.000"/>
    </slot>
    <slot delta="0.15">
        <move id="laj1" angle="0.000"/>
        <move id="laj2" angle="-75.000"/>
        <move id="laj3" angle="0.000"/>
        <move id="laj4" angle="0.000"/>
        <move id="raj1" angle="0.000"/>
        <move id="raj2" angle="75.000"/>
        <move id="raj3" angle="0.000"/>
        <move id="raj4" angle="-0.000"/>
        <move id="tj1" angle="0.000"/>
        <move id="llj1" angle="-15.000"/>
        <move id="llj2" angle="-5.000"/>
        <move id="llj3" angle="0.000"/>
        <move id="llj4" angle="30.000"/>
        <move id="llj5" angle="-15.000"/>
        <move id="llj6" angle="5.000"/>
        <move id="rlj1" angle="-50.000"/>
        <move id="rlj2" angle="-5.000"/>
        <move id="rlj3" angle="-0.000"/>
        <move id="rlj4" angle="10.000"/>
        <move id="rlj5" angle="0.000"/>
        <move id="rlj6" angle="5.000"/>
    </slot>
</behavior>
