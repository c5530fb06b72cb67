<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.33110683130271473">
        <move id="lleg1" angle="-23.826030117789216"/>
        <move id="rleg1" angle="-23.826030117789216"/>
        <move id="lleg2" angle="8.104267353966257"/>
        <move id="rleg2" angle="-8.104267353966257"/>
        <move id="lleg3" angle="53.14977777231324"/>
        <move id="rleg3" angle="53.14977777231324"/>
        <move id="lleg4" angle="-7.991163594423554"/>
        <move id="rleg4" angle="-7.991163594423554"/>
        <move id="lleg5" angle="69.80690613883813"/>
        <move id="rleg5" angle="69.80690613883813"/>
        <move id="lleg6" angle="-39.870966292090344"/>
        <move id="rleg6" angle="39.870966292090344"/>
        <move id="larm1" angle="109.10839465642961"/>
        <move id="rarm1" angle="109.10839465642961"/>
        <move id="larm2" angle="46.80728736313732"/>
        <move id="rarm2" angle="-46.80728736313732"/>
        <move id="larm3" angle="-66.13288108518543"/>
        <move id="rarm3" angle="66.13288108518543"/>
        <move id="larm4" angle="-89.59986273403636"/>
        <move id="rarm4" angle="89.59986273403636"/>
    </slot>
    <slot delta="0.35368240285351815">
        <move id="lleg1" angle="-85.10848229321701"/>
        <move id="rleg1" angle="-85.10848229321701"/>
        <move id="lleg2" angle="-1.6561531513053112"/>
        <move id="rleg2" angle="1.6561531513053112"/>
        <move id="lleg3" angle="51.463121515827396"/>
        <move id="rleg3" angle="51.463121515827396"/>
        <move id="lleg4" angle="0.3786552073491123"/>
        <move id="rleg4" angle="0.3786552073491123"/>
        <move id="lleg5" angle="55.06561583662628"/>
        <move id="rleg5" angle="55.06561583662628"/>
        <move id="lleg6" angle="-7.3548153146527895"/>
        <move id="rleg6" angle="7.3548153146527895"/>
        <move id="larm1" angle="61.68193662061664"/>
        <move id="rarm1" angle="61.68193662061664"/>
        <move id="larm2" angle="40.32706036749236"/>
        <move id="rarm2" angle="-40.32706036749236"/>
        <move id="larm3" angle="45.40622986652748"/>
        <move id="rarm3" angle="-45.40622986652748"/>
        <move id="larm4" angle="-0.15048335001816326"/>
        <move id="rarm4" angle="0.15048335001816326"/>
    </slot>
    <slot delta="0.23135387675068075">
        <move id="lleg1" angle="-55.18161088623521"/>
        <move id="rleg1" angle="-55.18161088623521"/>
        <move id="lleg2" angle="-6.53718195431874"/>
        <move id="rleg2" angle="6.53718195431874"/>
        <move id="lleg3" angle="21.947902264965528"/>
        <move id="rleg3" angle="21.947902264965528"/>
        <move id="lleg4" angle="-58.98825493298966"/>
        <move id="rleg4" angle="-58.98825493298966"/>
        <move id="lleg5" angle="-34.948558104622734"/>
        <move id="rleg5" angle="-34.948558104622734"/>
        <move id="lleg6" angle="21.66074235917202"/>
        <move id="rleg6" angle="-21.66074235917202"/>
        <move id="larm1" angle="2.746684201903051"/>
        <move id="rarm1" angle="2.746684201903051"/>
        <move id="larm2" angle="86.75796245337494"/>
        <move id="rarm2" angle="-86.75796245337494"/>
        <move id="larm3" angle="-101.11201152958587"/>
        <move id="rarm3" angle="101.11201152958587"/>
        <move id="larm4" angle="-62.97754416104988"/>
        <move id="rarm4" angle="62.97754416104988"/>
    </slot>
    <slot delta="0.06389511467905946">
        <move id="lleg1" angle="-57.80886776537648"/>
        <move id="rleg1" angle="-57.80886776537648"/>
        <move id="lleg2" angle="1.7446559800608696"/>
        <move id="rleg2" angle="-1.7446559800608696"/>
        <move id="lleg3" angle="26.03663468852725"/>
        <move id="rleg3" angle="26.03663468852725"/>
        <move id="lleg4" angle="-55.01238384411316"/>
        <move id="rleg4" angle="-55.01238384411316"/>
        <move id="lleg5" angle="57.57525835489092"/>
        <move id="rleg5" angle="57.57525835489092"/>
        <move id="lleg6" angle="11.866584449222977"/>
        <move id="rleg6" angle="-11.866584449222977"/>
        <move id="larm1" angle="27.631527960200216"/>
        <move id="rarm1" angle="27.631527960200216"/>
        <move id="larm2" angle="94.56031255005931"/>
        <move id="rarm2" angle="-94.56031255005931"/>
        <move id="larm3" angle="-117.24924331936307"/>
        <move id="rarm3" angle="117.24924331936307"/>
        <move id="larm4" angle="-5.884852703527017"/>
        <move id="rarm4" angle="5.884852703527017"/>
    </slot>
    <slot delta="0.074568093326222">
        <move id="lleg1" angle="-20.299586999520002"/>
        <move id="rleg1" angle="-20.299586999520002"/>
        <move id="lleg2" angle="-5.5711610183224956"/>
        <move id="rleg2" angle="5.5711610183224956"/>
        <move id="lleg3" angle="99.96532193958335"/>
        <move id="rleg3" angle="99.96532193958335"/>
        <move id="lleg4" angle="-69.34444954744711"/>
        <move id="rleg4" angle="-69.34444954744711"/>
        <move id="lleg5" angle="-24.26224267509192"/>
        <move id="rleg5" angle="-24.26224267509192"/>
        <move id="lleg6" angle="16.62200109275328"/>
        <move id="rleg6" angle="-16.62200109275328"/>
        <move id="larm1" angle="31.624559860203576"/>
        <move id="rarm1" angle="31.624559860203576"/>
        <move id="larm2" angle="59.417858138072354"/>
        <move id="rarm2" angle="-59.417858138072354"/>
        <move id="larm3" angle="40.08752348567792"/>
        <move id="rarm3" angle="-40.08752348567792"/>
        <move id="larm4" angle="-7.545204905144772"/>
        <move id="rarm4" angle="7.545204905144772"/>
    </slot>
</behavior>
