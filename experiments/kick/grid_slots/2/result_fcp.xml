<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.1606070597993913">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.9995860800984318"/>
        <move id="3" angle="-11.010564625009664"/>
        <move id="4" angle="22.446565743946366"/>
        <move id="5" angle="-23.21812725633577"/>
        <move id="6" angle="48.36311347815076"/>
        <move id="7" angle="47.9976152111233"/>
        <move id="8" angle="-85.18642529339789"/>
        <move id="9" angle="-115.02907181937023"/>
        <move id="10" angle="59.093363460056615"/>
        <move id="11" angle="40.60261391307216"/>
        <move id="12" angle="4.0118533633085605"/>
        <move id="13" angle="-4.434065390871204"/>
        <move id="14" angle="-80.55847162184072"/>
        <move id="15" angle="-78.40102469980334"/>
        <move id="16" angle="16.657546888694263"/>
        <move id="17" angle="-0.9589865338714532"/>
        <move id="18" angle="81.42333645967064"/>
        <move id="19" angle="72.68932922659822"/>
        <move id="20" angle="5.30222919200952"/>
        <move id="21" angle="2.9305166273357663"/>
    </slot>
    <slot delta="0.04003164591549374">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.533918561905729"/>
        <move id="3" angle="-45.78601363732401"/>
        <move id="4" angle="16.987111104982397"/>
        <move id="5" angle="-4.240922909615158"/>
        <move id="6" angle="-15.93182011438783"/>
        <move id="7" angle="82.4912855596892"/>
        <move id="8" angle="-9.661103315759895"/>
        <move id="9" angle="0.41737084221340837"/>
        <move id="10" angle="43.73591543884329"/>
        <move id="11" angle="-13.826966378633415"/>
        <move id="12" angle="3.3846257258845824"/>
        <move id="13" angle="-0.22758954336251946"/>
        <move id="14" angle="-114.80138239582654"/>
        <move id="15" angle="-66.63600471089318"/>
        <move id="16" angle="4.228543270129603"/>
        <move id="17" angle="0.27123582954948944"/>
        <move id="18" angle="97.55093942167582"/>
        <move id="19" angle="83.38366360644366"/>
        <move id="20" angle="-0.9806616588626795"/>
        <move id="21" angle="1.0878665001735572"/>
    </slot>
    <slot delta="0.28761098002610075">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-2.883247869416863"/>
        <move id="3" angle="-58.736498707116944"/>
        <move id="4" angle="14.724775895360622"/>
        <move id="5" angle="-7.725281754826192"/>
        <move id="6" angle="-21.31360275034563"/>
        <move id="7" angle="94.79043429807827"/>
        <move id="8" angle="0.4457122586332858"/>
        <move id="9" angle="-9.298725114759804"/>
        <move id="10" angle="26.001385580078484"/>
        <move id="11" angle="-9.108452239776788"/>
        <move id="12" angle="0.09705642327529063"/>
        <move id="13" angle="-23.916785784855385"/>
        <move id="14" angle="-90.9754093328282"/>
        <move id="15" angle="-81.17079499329007"/>
        <move id="16" angle="5.998377436488584"/>
        <move id="17" angle="-0.9743809810758464"/>
        <move id="18" angle="85.7732662549657"/>
        <move id="19" angle="60.97287866087558"/>
        <move id="20" angle="6.779926520316046"/>
        <move id="21" angle="1.243800358402376"/>
    </slot>
</behavior>
