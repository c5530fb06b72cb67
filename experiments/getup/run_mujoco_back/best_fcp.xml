<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.41316740129307244">
        <move id="2" angle="-29.088460335152078"/>
        <move id="3" angle="-29.088460335152078"/>
        <move id="4" angle="22.14239838842513"/>
        <move id="5" angle="22.14239838842513"/>
        <move id="6" angle="71.10295380896964"/>
        <move id="7" angle="71.10295380896964"/>
        <move id="8" angle="-2.1302925750196806"/>
        <move id="9" angle="-2.1302925750196806"/>
        <move id="10" angle="30.169384391316584"/>
        <move id="11" angle="30.169384391316584"/>
        <move id="12" angle="-3.789717100946355"/>
        <move id="13" angle="-3.789717100946355"/>
        <move id="14" angle="76.72831648960036"/>
        <move id="15" angle="76.72831648960036"/>
        <move id="16" angle="44.250492125140056"/>
        <move id="17" angle="44.250492125140056"/>
        <move id="18" angle="-50.66428112590917"/>
        <move id="19" angle="-50.66428112590917"/>
        <move id="20" angle="60.8767991471872"/>
        <move id="21" angle="60.8767991471872"/>
    </slot>
    <slot delta="0.10831283439572761">
        <move id="2" angle="-82.64749996333299"/>
        <move id="3" angle="-82.64749996333299"/>
        <move id="4" angle="29.51441446768432"/>
        <move id="5" angle="29.51441446768432"/>
        <move id="6" angle="63.22242232723293"/>
        <move id="7" angle="63.22242232723293"/>
        <move id="8" angle="0.672955622480373"/>
        <move id="9" angle="0.672955622480373"/>
        <move id="10" angle="-13.032022110677573"/>
        <move id="11" angle="-13.032022110677573"/>
        <move id="12" angle="-14.975973034459134"/>
        <move id="13" angle="-14.975973034459134"/>
        <move id="14" angle="-21.674684485377774"/>
        <move id="15" angle="-21.674684485377774"/>
        <move id="16" angle="12.788495670100732"/>
        <move id="17" angle="12.788495670100732"/>
        <move id="18" angle="-10.960704168477974"/>
        <move id="19" angle="-10.960704168477974"/>
        <move id="20" angle="60.97992777918175"/>
        <move id="21" angle="60.97992777918175"/>
    </slot>
    <slot delta="0.08096221224997568">
        <move id="2" angle="-89.37732717524929"/>
        <move id="3" angle="-89.37732717524929"/>
        <move id="4" angle="-0.7354483292476439"/>
        <move id="5" angle="-0.7354483292476439"/>
        <move id="6" angle="64.33817841244873"/>
        <move id="7" angle="64.33817841244873"/>
        <move id="8" angle="-124.84479816731502"/>
        <move id="9" angle="-124.84479816731502"/>
        <move id="10" angle="-12.356131556358285"/>
        <move id="11" angle="-12.356131556358285"/>
        <move id="12" angle="20.037481967751773"/>
        <move id="13" angle="20.037481967751773"/>
        <move id="14" angle="36.60498474587183"/>
        <move id="15" angle="36.60498474587183"/>
        <move id="16" angle="15.82496050122073"/>
        <move id="17" angle="15.82496050122073"/>
        <move id="18" angle="-8.307169464355752"/>
        <move id="19" angle="-8.307169464355752"/>
        <move id="20" angle="35.392550464728586"/>
        <move id="21" angle="35.392550464728586"/>
    </slot>
    <slot delta="0.07346355305926551">
        <move id="2" angle="-76.34904061586623"/>
        <move id="3" angle="-76.34904061586623"/>
        <move id="4" angle="28.734956971519004"/>
        <move id="5" angle="28.734956971519004"/>
        <move id="6" angle="15.21999808146142"/>
        <move id="7" angle="15.21999808146142"/>
        <move id="8" angle="-53.36697830850994"/>
        <move id="9" angle="-53.36697830850994"/>
        <move id="10" angle="-5.405771478088418"/>
        <move id="11" angle="-5.405771478088418"/>
        <move id="12" angle="-22.13471822280198"/>
        <move id="13" angle="-22.13471822280198"/>
        <move id="14" angle="109.61888039820943"/>
        <move id="15" angle="109.61888039820943"/>
        <move id="16" angle="37.099410516123825"/>
        <move id="17" angle="37.099410516123825"/>
        <move id="18" angle="-50.481457664516476"/>
        <move id="19" angle="-50.481457664516476"/>
        <move id="20" angle="53.73041568477311"/>
        <move id="21" angle="53.73041568477311"/>
    </slot>
    <slot delta="0.1838083419993785">
        <move id="2" angle="-20.066042638026843"/>
        <move id="3" angle="-20.066042638026843"/>
        <move id="4" angle="-1.781717315660945"/>
        <move id="5" angle="-1.781717315660945"/>
        <move id="6" angle="21.037341801638405"/>
        <move id="7" angle="21.037341801638405"/>
        <move id="8" angle="-21.317159766224243"/>
        <move id="9" angle="-21.317159766224243"/>
        <move id="10" angle="39.44537764224482"/>
        <move id="11" angle="39.44537764224482"/>
        <move id="12" angle="-30.87835687654502"/>
        <move id="13" angle="-30.87835687654502"/>
        <move id="14" angle="20.096315011707848"/>
        <move id="15" angle="20.096315011707848"/>
        <move id="16" angle="60.75545565005034"/>
        <move id="17" angle="60.75545565005034"/>
        <move id="18" angle="-68.25987565346949"/>
        <move id="19" angle="-68.25987565346949"/>
        <move id="20" angle="59.55938029345209"/>
        <move id="21" angle="59.55938029345209"/>
    </slot>
</behavior>
