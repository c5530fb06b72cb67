<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.23769675034621546">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.27820525013378017"/>
        <move id="3" angle="-7.238818270175493"/>
        <move id="4" angle="20.756269608337085"/>
        <move id="5" angle="10.722373186366575"/>
        <move id="6" angle="23.83321713332129"/>
        <move id="7" angle="50.938081866662635"/>
        <move id="8" angle="-64.10745970471388"/>
        <move id="9" angle="-123.61503414192742"/>
        <move id="10" angle="48.308518318014265"/>
        <move id="11" angle="12.745566374420598"/>
        <move id="12" angle="4.590753832673492"/>
        <move id="13" angle="-6.184267730580125"/>
        <move id="14" angle="-72.15149834847864"/>
        <move id="15" angle="-68.16275694510875"/>
        <move id="16" angle="12.018410747771835"/>
        <move id="17" angle="0.22850878019809784"/>
        <move id="18" angle="50.62652603367037"/>
        <move id="19" angle="85.19107220825519"/>
        <move id="20" angle="-0.8456234986190623"/>
        <move id="21" angle="18.215804735488653"/>
    </slot>
    <slot delta="0.10981307086679176">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-6.969427285467681"/>
        <move id="3" angle="-39.57448037213349"/>
        <move id="4" angle="10.478391564354709"/>
        <move id="5" angle="-2.4583661858987256"/>
        <move id="6" angle="-24.964801043291516"/>
        <move id="7" angle="65.39487371627453"/>
        <move id="8" angle="-14.748446793651528"/>
        <move id="9" angle="-4.1411814617417875"/>
        <move id="10" angle="20.194000141214005"/>
        <move id="11" angle="4.82489507188847"/>
        <move id="12" angle="-6.20000688077954"/>
        <move id="13" angle="-5.384073638838668"/>
        <move id="14" angle="-86.24502395547631"/>
        <move id="15" angle="-98.57227357228419"/>
        <move id="16" angle="7.334792078760268"/>
        <move id="17" angle="0.1998409033534969"/>
        <move id="18" angle="98.46653615865051"/>
        <move id="19" angle="74.29000678973631"/>
        <move id="20" angle="8.715583291140831"/>
        <move id="21" angle="8.782604889904768"/>
    </slot>
</behavior>
