<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.23769675034621546">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.27820525013378017"/>
        <move id="rleg1" angle="-7.238818270175493"/>
        <move id="lleg2" angle="20.756269608337085"/>
        <move id="rleg2" angle="-10.722373186366575"/>
        <move id="lleg3" angle="23.83321713332129"/>
        <move id="rleg3" angle="50.938081866662635"/>
        <move id="lleg4" angle="-64.10745970471388"/>
        <move id="rleg4" angle="-123.61503414192742"/>
        <move id="lleg5" angle="48.308518318014265"/>
        <move id="rleg5" angle="12.745566374420598"/>
        <move id="lleg6" angle="4.590753832673492"/>
        <move id="rleg6" angle="6.184267730580125"/>
        <move id="larm1" angle="-72.15149834847864"/>
        <move id="rarm1" angle="-68.16275694510875"/>
        <move id="larm2" angle="12.018410747771835"/>
        <move id="rarm2" angle="-0.22850878019809784"/>
        <move id="larm3" angle="-50.62652603367037"/>
        <move id="rarm3" angle="85.19107220825519"/>
        <move id="larm4" angle="0.8456234986190623"/>
        <move id="rarm4" angle="18.215804735488653"/>
    </slot>
    <slot delta="0.10981307086679176">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-6.969427285467681"/>
        <move id="rleg1" angle="-39.57448037213349"/>
        <move id="lleg2" angle="10.478391564354709"/>
        <move id="rleg2" angle="2.4583661858987256"/>
        <move id="lleg3" angle="-24.964801043291516"/>
        <move id="rleg3" angle="65.39487371627453"/>
        <move id="lleg4" angle="-14.748446793651528"/>
        <move id="rleg4" angle="-4.1411814617417875"/>
        <move id="lleg5" angle="20.194000141214005"/>
        <move id="rleg5" angle="4.82489507188847"/>
        <move id="lleg6" angle="-6.20000688077954"/>
        <move id="rleg6" angle="5.384073638838668"/>
        <move id="larm1" angle="-86.24502395547631"/>
        <move id="rarm1" angle="-98.57227357228419"/>
        <move id="larm2" angle="7.334792078760268"/>
        <move id="rarm2" angle="-0.1998409033534969"/>
        <move id="larm3" angle="-98.46653615865051"/>
        <move id="rarm3" angle="74.29000678973631"/>
        <move id="larm4" angle="-8.715583291140831"/>
        <move id="rarm4" angle="8.782604889904768"/>
    </slot>
</behavior>
