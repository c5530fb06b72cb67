<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.41316740129307244">
        <move id="lleg1" angle="-29.088460335152078"/>
        <move id="rleg1" angle="-29.088460335152078"/>
        <move id="lleg2" angle="22.14239838842513"/>
        <move id="rleg2" angle="-22.14239838842513"/>
        <move id="lleg3" angle="71.10295380896964"/>
        <move id="rleg3" angle="71.10295380896964"/>
        <move id="lleg4" angle="-2.1302925750196806"/>
        <move id="rleg4" angle="-2.1302925750196806"/>
        <move id="lleg5" angle="30.169384391316584"/>
        <move id="rleg5" angle="30.169384391316584"/>
        <move id="lleg6" angle="-3.789717100946355"/>
        <move id="rleg6" angle="3.789717100946355"/>
        <move id="larm1" angle="76.72831648960036"/>
        <move id="rarm1" angle="76.72831648960036"/>
        <move id="larm2" angle="44.250492125140056"/>
        <move id="rarm2" angle="-44.250492125140056"/>
        <move id="larm3" angle="50.66428112590917"/>
        <move id="rarm3" angle="-50.66428112590917"/>
        <move id="larm4" angle="-60.8767991471872"/>
        <move id="rarm4" angle="60.8767991471872"/>
    </slot>
    <slot delta="0.10831283439572761">
        <move id="lleg1" angle="-82.64749996333299"/>
        <move id="rleg1" angle="-82.64749996333299"/>
        <move id="lleg2" angle="29.51441446768432"/>
        <move id="rleg2" angle="-29.51441446768432"/>
        <move id="lleg3" angle="63.22242232723293"/>
        <move id="rleg3" angle="63.22242232723293"/>
        <move id="lleg4" angle="0.672955622480373"/>
        <move id="rleg4" angle="0.672955622480373"/>
        <move id="lleg5" angle="-13.032022110677573"/>
        <move id="rleg5" angle="-13.032022110677573"/>
        <move id="lleg6" angle="-14.975973034459134"/>
        <move id="rleg6" angle="14.975973034459134"/>
        <move id="larm1" angle="-21.674684485377774"/>
        <move id="rarm1" angle="-21.674684485377774"/>
        <move id="larm2" angle="12.788495670100732"/>
        <move id="rarm2" angle="-12.788495670100732"/>
        <move id="larm3" angle="10.960704168477974"/>
        <move id="rarm3" angle="-10.960704168477974"/>
        <move id="larm4" angle="-60.97992777918175"/>
        <move id="rarm4" angle="60.97992777918175"/>
    </slot>
    <slot delta="0.08096221224997568">
        <move id="lleg1" angle="-89.37732717524929"/>
        <move id="rleg1" angle="-89.37732717524929"/>
        <move id="lleg2" angle="-0.7354483292476439"/>
        <move id="rleg2" angle="0.7354483292476439"/>
        <move id="lleg3" angle="64.33817841244873"/>
        <move id="rleg3" angle="64.33817841244873"/>
        <move id="lleg4" angle="-124.84479816731502"/>
        <move id="rleg4" angle="-124.84479816731502"/>
        <move id="lleg5" angle="-12.356131556358285"/>
        <move id="rleg5" angle="-12.356131556358285"/>
        <move id="lleg6" angle="20.037481967751773"/>
        <move id="rleg6" angle="-20.037481967751773"/>
        <move id="larm1" angle="36.60498474587183"/>
        <move id="rarm1" angle="36.60498474587183"/>
        <move id="larm2" angle="15.82496050122073"/>
        <move id="rarm2" angle="-15.82496050122073"/>
        <move id="larm3" angle="8.307169464355752"/>
        <move id="rarm3" angle="-8.307169464355752"/>
        <move id="larm4" angle="-35.392550464728586"/>
        <move id="rarm4" angle="35.392550464728586"/>
    </slot>
    <slot delta="0.07346355305926551">
        <move id="lleg1" angle="-76.34904061586623"/>
        <move id="rleg1" angle="-76.34904061586623"/>
        <move id="lleg2" angle="28.734956971519004"/>
        <move id="rleg2" angle="-28.734956971519004"/>
        <move id="lleg3" angle="15.21999808146142"/>
        <move id="rleg3" angle="15.21999808146142"/>
        <move id="lleg4" angle="-53.36697830850994"/>
        <move id="rleg4" angle="-53.36697830850994"/>
        <move id="lleg5" angle="-5.405771478088418"/>
        <move id="rleg5" angle="-5.405771478088418"/>
        <move id="lleg6" angle="-22.13471822280198"/>
        <move id="rleg6" angle="22.13471822280198"/>
        <move id="larm1" angle="109.61888039820943"/>
        <move id="rarm1" angle="109.61888039820943"/>
        <move id="larm2" angle="37.099410516123825"/>
        <move id="rarm2" angle="-37.099410516123825"/>
        <move id="larm3" angle="50.481457664516476"/>
        <move id="rarm3" angle="-50.481457664516476"/>
        <move id="larm4" angle="-53.73041568477311"/>
        <move id="rarm4" angle="53.73041568477311"/>
    </slot>
    <slot delta="0.1838083419993785">
        <move id="lleg1" angle="-20.066042638026843"/>
        <move id="rleg1" angle="-20.066042638026843"/>
        <move id="lleg2" angle="-1.781717315660945"/>
        <move id="rleg2" angle="1.781717315660945"/>
        <move id="lleg3" angle="21.037341801638405"/>
        <move id="rleg3" angle="21.037341801638405"/>
        <move id="lleg4" angle="-21.317159766224243"/>
        <move id="rleg4" angle="-21.317159766224243"/>
        <move id="lleg5" angle="39.44537764224482"/>
        <move id="rleg5" angle="39.44537764224482"/>
        <move id="lleg6" angle="-30.87835687654502"/>
        <move id="rleg6" angle="30.87835687654502"/>
        <move id="larm1" angle="20.096315011707848"/>
        <move id="rarm1" angle="20.096315011707848"/>
        <move id="larm2" angle="60.75545565005034"/>
        <move id="rarm2" angle="-60.75545565005034"/>
        <move id="larm3" angle="68.25987565346949"/>
        <move id="rarm3" angle="-68.25987565346949"/>
        <move id="larm4" angle="-59.55938029345209"/>
        <move id="rarm4" angle="59.55938029345209"/>
    </slot>
</behavior>
