<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.33110683130271473">
        <move id="2" angle="-23.826030117789216"/>
        <move id="3" angle="-23.826030117789216"/>
        <move id="4" angle="8.104267353966257"/>
        <move id="5" angle="8.104267353966257"/>
        <move id="6" angle="53.14977777231324"/>
        <move id="7" angle="53.14977777231324"/>
        <move id="8" angle="-7.991163594423554"/>
        <move id="9" angle="-7.991163594423554"/>
        <move id="10" angle="69.80690613883813"/>
        <move id="11" angle="69.80690613883813"/>
        <move id="12" angle="-39.870966292090344"/>
        <move id="13" angle="-39.870966292090344"/>
        <move id="14" angle="109.10839465642961"/>
        <move id="15" angle="109.10839465642961"/>
        <move id="16" angle="46.80728736313732"/>
        <move id="17" angle="46.80728736313732"/>
        <move id="18" angle="66.13288108518543"/>
        <move id="19" angle="66.13288108518543"/>
        <move id="20" angle="89.59986273403636"/>
        <move id="21" angle="89.59986273403636"/>
    </slot>
    <slot delta="0.35368240285351815">
        <move id="2" angle="-85.10848229321701"/>
        <move id="3" angle="-85.10848229321701"/>
        <move id="4" angle="-1.6561531513053112"/>
        <move id="5" angle="-1.6561531513053112"/>
        <move id="6" angle="51.463121515827396"/>
        <move id="7" angle="51.463121515827396"/>
        <move id="8" angle="0.3786552073491123"/>
        <move id="9" angle="0.3786552073491123"/>
        <move id="10" angle="55.06561583662628"/>
        <move id="11" angle="55.06561583662628"/>
        <move id="12" angle="-7.3548153146527895"/>
        <move id="13" angle="-7.3548153146527895"/>
        <move id="14" angle="61.68193662061664"/>
        <move id="15" angle="61.68193662061664"/>
        <move id="16" angle="40.32706036749236"/>
        <move id="17" angle="40.32706036749236"/>
        <move id="18" angle="-45.40622986652748"/>
        <move id="19" angle="-45.40622986652748"/>
        <move id="20" angle="0.15048335001816326"/>
        <move id="21" angle="0.15048335001816326"/>
    </slot>
    <slot delta="0.23135387675068075">
        <move id="2" angle="-55.18161088623521"/>
        <move id="3" angle="-55.18161088623521"/>
        <move id="4" angle="-6.53718195431874"/>
        <move id="5" angle="-6.53718195431874"/>
        <move id="6" angle="21.947902264965528"/>
        <move id="7" angle="21.947902264965528"/>
        <move id="8" angle="-58.98825493298966"/>
        <move id="9" angle="-58.98825493298966"/>
        <move id="10" angle="-34.948558104622734"/>
        <move id="11" angle="-34.948558104622734"/>
        <move id="12" angle="21.66074235917202"/>
        <move id="13" angle="21.66074235917202"/>
        <move id="14" angle="2.746684201903051"/>
        <move id="15" angle="2.746684201903051"/>
        <move id="16" angle="86.75796245337494"/>
        <move id="17" angle="86.75796245337494"/>
        <move id="18" angle="101.11201152958587"/>
        <move id="19" angle="101.11201152958587"/>
        <move id="20" angle="62.97754416104988"/>
        <move id="21" angle="62.97754416104988"/>
    </slot>
    <slot delta="0.06389511467905946">
        <move id="2" angle="-57.80886776537648"/>
        <move id="3" angle="-57.80886776537648"/>
        <move id="4" angle="1.7446559800608696"/>
        <move id="5" angle="1.7446559800608696"/>
        <move id="6" angle="26.03663468852725"/>
        <move id="7" angle="26.03663468852725"/>
        <move id="8" angle="-55.01238384411316"/>
        <move id="9" angle="-55.01238384411316"/>
        <move id="10" angle="57.57525835489092"/>
        <move id="11" angle="57.57525835489092"/>
        <move id="12" angle="11.866584449222977"/>
        <move id="13" angle="11.866584449222977"/>
        <move id="14" angle="27.631527960200216"/>
        <move id="15" angle="27.631527960200216"/>
        <move id="16" angle="94.56031255005931"/>
        <move id="17" angle="94.56031255005931"/>
        <move id="18" angle="117.24924331936307"/>
        <move id="19" angle="117.24924331936307"/>
        <move id="20" angle="5.884852703527017"/>
        <move id="21" angle="5.884852703527017"/>
    </slot>
    <slot delta="0.074568093326222">
        <move id="2" angle="-20.299586999520002"/>
        <move id="3" angle="-20.299586999520002"/>
        <move id="4" angle="-5.5711610183224956"/>
        <move id="5" angle="-5.5711610183224956"/>
        <move id="6" angle="99.96532193958335"/>
        <move id="7" angle="99.96532193958335"/>
        <move id="8" angle="-69.34444954744711"/>
        <move id="9" angle="-69.34444954744711"/>
        <move id="10" angle="-24.26224267509192"/>
        <move id="11" angle="-24.26224267509192"/>
        <move id="12" angle="16.62200109275328"/>
        <move id="13" angle="16.62200109275328"/>
        <move id="14" angle="31.624559860203576"/>
        <move id="15" angle="31.624559860203576"/>
        <move id="16" angle="59.417858138072354"/>
        <move id="17" angle="59.417858138072354"/>
        <move id="18" angle="-40.08752348567792"/>
        <move id="19" angle="-40.08752348567792"/>
        <move id="20" angle="7.545204905144772"/>
        <move id="21" angle="7.545204905144772"/>
    </slot>
</behavior>
