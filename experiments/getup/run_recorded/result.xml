<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49932718141479104">
        <move id="lleg1" angle="-21.0231039112369"/>
        <move id="rleg1" angle="-21.0231039112369"/>
        <move id="lleg2" angle="5.787011602820474"/>
        <move id="rleg2" angle="-5.787011602820474"/>
        <move id="lleg3" angle="48.03647678484025"/>
        <move id="rleg3" angle="48.03647678484025"/>
        <move id="lleg4" angle="0.9891613228701601"/>
        <move id="rleg4" angle="0.9891613228701601"/>
        <move id="lleg5" angle="74.4991059235381"/>
        <move id="rleg5" angle="74.4991059235381"/>
        <move id="lleg6" angle="-25.257479183098795"/>
        <move id="rleg6" angle="25.257479183098795"/>
        <move id="larm1" angle="39.772254255828386"/>
        <move id="rarm1" angle="39.772254255828386"/>
        <move id="larm2" angle="84.84114093951173"/>
        <move id="rarm2" angle="-84.84114093951173"/>
        <move id="larm3" angle="26.306212775503127"/>
        <move id="rarm3" angle="-26.306212775503127"/>
        <move id="larm4" angle="-40.4714374615767"/>
        <move id="rarm4" angle="40.4714374615767"/>
    </slot>
    <slot delta="0.4108664993592464">
        <move id="lleg1" angle="-69.14917952396398"/>
        <move id="rleg1" angle="-69.14917952396398"/>
        <move id="lleg2" angle="41.1118542337882"/>
        <move id="rleg2" angle="-41.1118542337882"/>
        <move id="lleg3" angle="64.38062379848421"/>
        <move id="rleg3" angle="64.38062379848421"/>
        <move id="lleg4" angle="-30.31589321095282"/>
        <move id="rleg4" angle="-30.31589321095282"/>
        <move id="lleg5" angle="-1.8732703418402235"/>
        <move id="rleg5" angle="-1.8732703418402235"/>
        <move id="lleg6" angle="-2.3267156975637686"/>
        <move id="rleg6" angle="2.3267156975637686"/>
        <move id="larm1" angle="7.1618159052438966"/>
        <move id="rarm1" angle="7.1618159052438966"/>
        <move id="larm2" angle="21.86179846736929"/>
        <move id="rarm2" angle="-21.86179846736929"/>
        <move id="larm3" angle="-34.39290865932146"/>
        <move id="rarm3" angle="34.39290865932146"/>
        <move id="larm4" angle="-83.63190452420898"/>
        <move id="rarm4" angle="83.63190452420898"/>
    </slot>
    <slot delta="0.13703027030784354">
        <move id="lleg1" angle="-87.99184270384713"/>
        <move id="rleg1" angle="-87.99184270384713"/>
        <move id="lleg2" angle="42.22272993948198"/>
        <move id="rleg2" angle="-42.22272993948198"/>
        <move id="lleg3" angle="87.6308533057252"/>
        <move id="rleg3" angle="87.6308533057252"/>
        <move id="lleg4" angle="-125.9744429276675"/>
        <move id="rleg4" angle="-125.9744429276675"/>
        <move id="lleg5" angle="5.690244841602139"/>
        <move id="rleg5" angle="5.690244841602139"/>
        <move id="lleg6" angle="-3.7379569813846203"/>
        <move id="rleg6" angle="3.7379569813846203"/>
        <move id="larm1" angle="57.035019742174754"/>
        <move id="rarm1" angle="57.035019742174754"/>
        <move id="larm2" angle="4.572922601228504"/>
        <move id="rarm2" angle="-4.572922601228504"/>
        <move id="larm3" angle="-0.6894769367157263"/>
        <move id="rarm3" angle="0.6894769367157263"/>
        <move id="larm4" angle="-1.3830590251733188"/>
        <move id="rarm4" angle="1.3830590251733188"/>
    </slot>
    <slot delta="0.06030956163536849">
        <move id="lleg1" angle="-72.88220216159633"/>
        <move id="rleg1" angle="-72.88220216159633"/>
        <move id="lleg2" angle="44.851783569232815"/>
        <move id="rleg2" angle="-44.851783569232815"/>
        <move id="lleg3" angle="48.43047051343406"/>
        <move id="rleg3" angle="48.43047051343406"/>
        <move id="lleg4" angle="-87.83500223398788"/>
        <move id="rleg4" angle="-87.83500223398788"/>
        <move id="lleg5" angle="-14.089043453284322"/>
        <move id="rleg5" angle="-14.089043453284322"/>
        <move id="lleg6" angle="-44.999170366618834"/>
        <move id="rleg6" angle="44.999170366618834"/>
        <move id="larm1" angle="118.52280058993493"/>
        <move id="rarm1" angle="118.52280058993493"/>
        <move id="larm2" angle="65.31582388387952"/>
        <move id="rarm2" angle="-65.31582388387952"/>
        <move id="larm3" angle="88.19672112686752"/>
        <move id="rarm3" angle="-88.19672112686752"/>
        <move id="larm4" angle="-11.36197367207771"/>
        <move id="rarm4" angle="11.36197367207771"/>
    </slot>
    <slot delta="0.1300013614027528">
        <move id="lleg1" angle="-27.392285171747414"/>
        <move id="rleg1" angle="-27.392285171747414"/>
        <move id="lleg2" angle="27.89229331880003"/>
        <move id="rleg2" angle="-27.89229331880003"/>
        <move id="lleg3" angle="3.336392449297887"/>
        <move id="rleg3" angle="3.336392449297887"/>
        <move id="lleg4" angle="-36.5795254162495"/>
        <move id="rleg4" angle="-36.5795254162495"/>
        <move id="lleg5" angle="-4.761286856269619"/>
        <move id="rleg5" angle="-4.761286856269619"/>
        <move id="lleg6" angle="-44.52987552118811"/>
        <move id="rleg6" angle="44.52987552118811"/>
        <move id="larm1" angle="14.53918224907202"/>
        <move id="rarm1" angle="14.53918224907202"/>
        <move id="larm2" angle="49.669527738029544"/>
        <move id="rarm2" angle="-49.669527738029544"/>
        <move id="larm3" angle="25.328355374245803"/>
        <move id="rarm3" angle="-25.328355374245803"/>
        <move id="larm4" angle="-82.30739049981888"/>
        <move id="rarm4" angle="82.30739049981888"/>
    </slot>
</behavior>
