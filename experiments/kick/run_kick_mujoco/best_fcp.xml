<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.22295810295049742">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.3577076200388305"/>
        <move id="3" angle="-25.649153042860206"/>
        <move id="4" angle="25.74201248786501"/>
        <move id="5" angle="-21.323618657469112"/>
        <move id="6" angle="40.180969705797295"/>
        <move id="7" angle="70.46783036384417"/>
        <move id="8" angle="-14.695073706472968"/>
        <move id="9" angle="-54.654664188230626"/>
        <move id="10" angle="47.57266967614814"/>
        <move id="11" angle="34.70281666418372"/>
        <move id="12" angle="-14.211900478267697"/>
        <move id="13" angle="-5.991495950884916"/>
        <move id="14" angle="-80.24412478052957"/>
        <move id="15" angle="-48.86037146975302"/>
        <move id="16" angle="13.022338739096513"/>
        <move id="17" angle="21.7631850172085"/>
        <move id="18" angle="61.067181001711475"/>
        <move id="19" angle="50.69322300397606"/>
        <move id="20" angle="45.707010672273405"/>
        <move id="21" angle="29.745590009609444"/>
    </slot>
    <slot delta="0.0457069312135037">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-49.06707790655132"/>
        <move id="3" angle="-9.53357855506571"/>
        <move id="4" angle="-20.170663406648284"/>
        <move id="5" angle="32.37758020825682"/>
        <move id="6" angle="-15.079716850796112"/>
        <move id="7" angle="69.49743815609705"/>
        <move id="8" angle="-54.90134267857734"/>
        <move id="9" angle="-43.91685269047057"/>
        <move id="10" angle="36.94426880266454"/>
        <move id="11" angle="7.703079000823067"/>
        <move id="12" angle="-26.873420287838517"/>
        <move id="13" angle="-27.72582244417375"/>
        <move id="14" angle="-91.58218853327362"/>
        <move id="15" angle="-115.2367044741151"/>
        <move id="16" angle="23.6425462123284"/>
        <move id="17" angle="16.25705076293781"/>
        <move id="18" angle="67.1625837408332"/>
        <move id="19" angle="94.76726666481838"/>
        <move id="20" angle="10.177170968208955"/>
        <move id="21" angle="30.25823183680589"/>
    </slot>
    <slot delta="0.04155239056851186">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-13.32872652853905"/>
        <move id="3" angle="-7.307004399499661"/>
        <move id="4" angle="-24.958951070652336"/>
        <move id="5" angle="32.769918219208066"/>
        <move id="6" angle="2.196251351837173"/>
        <move id="7" angle="49.36210818989558"/>
        <move id="8" angle="-12.5430893479558"/>
        <move id="9" angle="-24.034719229537522"/>
        <move id="10" angle="25.327542219571953"/>
        <move id="11" angle="-14.33795433668778"/>
        <move id="12" angle="24.772640493904575"/>
        <move id="13" angle="-26.338231142040023"/>
        <move id="14" angle="-63.827035165377254"/>
        <move id="15" angle="-107.33082322846424"/>
        <move id="16" angle="47.647309660147236"/>
        <move id="17" angle="64.31733837995017"/>
        <move id="18" angle="88.2715796986719"/>
        <move id="19" angle="87.02680458189045"/>
        <move id="20" angle="32.02256991257872"/>
        <move id="21" angle="19.201878641086218"/>
    </slot>
</behavior>
