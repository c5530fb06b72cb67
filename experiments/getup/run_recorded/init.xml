<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49920847031663507">
        <move id="lleg1" angle="-21.265991704123408"/>
        <move id="rleg1" angle="-21.265991704123408"/>
        <move id="lleg2" angle="8.616114006018261"/>
        <move id="rleg2" angle="-8.616114006018261"/>
        <move id="lleg3" angle="47.10265490521175"/>
        <move id="rleg3" angle="47.10265490521175"/>
        <move id="lleg4" angle="0.9588837758775153"/>
        <move id="rleg4" angle="0.9588837758775153"/>
        <move id="lleg5" angle="74.92588367530817"/>
        <move id="rleg5" angle="74.92588367530817"/>
        <move id="lleg6" angle="-26.26279236821666"/>
        <move id="rleg6" angle="26.26279236821666"/>
        <move id="larm1" angle="40.10906821180218"/>
        <move id="rarm1" angle="40.10906821180218"/>
        <move id="larm2" angle="87.3445758992601"/>
        <move id="rarm2" angle="-87.3445758992601"/>
        <move id="larm3" angle="27.86100664066132"/>
        <move id="rarm3" angle="-27.86100664066132"/>
        <move id="larm4" angle="-37.49321645480265"/>
        <move id="rarm4" angle="37.49321645480265"/>
    </slot>
    <slot delta="0.4904454696332354">
        <move id="lleg1" angle="-66.02038308352617"/>
        <move id="rleg1" angle="-66.02038308352617"/>
        <move id="lleg2" angle="39.7825908487677"/>
        <move id="rleg2" angle="-39.7825908487677"/>
        <move id="lleg3" angle="64.0970621889478"/>
        <move id="rleg3" angle="64.0970621889478"/>
        <move id="lleg4" angle="-29.347663724891795"/>
        <move id="rleg4" angle="-29.347663724891795"/>
        <move id="lleg5" angle="-3.3133419056388664"/>
        <move id="rleg5" angle="-3.3133419056388664"/>
        <move id="lleg6" angle="-3.4509820616004294"/>
        <move id="rleg6" angle="3.4509820616004294"/>
        <move id="larm1" angle="6.097022734591052"/>
        <move id="rarm1" angle="6.097022734591052"/>
        <move id="larm2" angle="23.56555550641088"/>
        <move id="rarm2" angle="-23.56555550641088"/>
        <move id="larm3" angle="-34.0011074002734"/>
        <move id="rarm3" angle="34.0011074002734"/>
        <move id="larm4" angle="-83.41843884244125"/>
        <move id="rarm4" angle="83.41843884244125"/>
    </slot>
    <slot delta="0.1326028581407416">
        <move id="lleg1" angle="-89.77059616299694"/>
        <move id="rleg1" angle="-89.77059616299694"/>
        <move id="lleg2" angle="43.88171566999599"/>
        <move id="rleg2" angle="-43.88171566999599"/>
        <move id="lleg3" angle="85.9236715820577"/>
        <move id="rleg3" angle="85.9236715820577"/>
        <move id="lleg4" angle="-126.63100898367753"/>
        <move id="rleg4" angle="-126.63100898367753"/>
        <move id="lleg5" angle="6.797627773741571"/>
        <move id="rleg5" angle="6.797627773741571"/>
        <move id="lleg6" angle="-5.822310271308167"/>
        <move id="rleg6" angle="5.822310271308167"/>
        <move id="larm1" angle="56.435403354920396"/>
        <move id="rarm1" angle="56.435403354920396"/>
        <move id="larm2" angle="3.9583340469983197"/>
        <move id="rarm2" angle="-3.9583340469983197"/>
        <move id="larm3" angle="-4.8580793908449404"/>
        <move id="rarm3" angle="4.8580793908449404"/>
        <move id="larm4" angle="-0.5103534530992349"/>
        <move id="rarm4" angle="0.5103534530992349"/>
    </slot>
    <slot delta="0.060020863442275266">
        <move id="lleg1" angle="-71.34742645290083"/>
        <move id="rleg1" angle="-71.34742645290083"/>
        <move id="lleg2" angle="44.992513501923966"/>
        <move id="rleg2" angle="-44.992513501923966"/>
        <move id="lleg3" angle="49.21957076454759"/>
        <move id="rleg3" angle="49.21957076454759"/>
        <move id="lleg4" angle="-90.40438663641716"/>
        <move id="rleg4" angle="-90.40438663641716"/>
        <move id="lleg5" angle="-17.006784668776696"/>
        <move id="rleg5" angle="-17.006784668776696"/>
        <move id="lleg6" angle="-43.99729408534173"/>
        <move id="rleg6" angle="43.99729408534173"/>
        <move id="larm1" angle="119.47172288170222"/>
        <move id="rarm1" angle="119.47172288170222"/>
        <move id="larm2" angle="66.67556634743896"/>
        <move id="rarm2" angle="-66.67556634743896"/>
        <move id="larm3" angle="88.3732061189333"/>
        <move id="rarm3" angle="-88.3732061189333"/>
        <move id="larm4" angle="-12.336608755128596"/>
        <move id="rarm4" angle="12.336608755128596"/>
    </slot>
    <slot delta="0.10830027151718044">
        <move id="lleg1" angle="-28.207157543892166"/>
        <move id="rleg1" angle="-28.207157543892166"/>
        <move id="lleg2" angle="25.862292646741626"/>
        <move id="rleg2" angle="-25.862292646741626"/>
        <move id="lleg3" angle="5.3577022330589505"/>
        <move id="rleg3" angle="5.3577022330589505"/>
        <move id="lleg4" angle="-35.88859884592853"/>
        <move id="rleg4" angle="-35.88859884592853"/>
        <move id="lleg5" angle="-1.6696217174187602"/>
        <move id="rleg5" angle="-1.6696217174187602"/>
        <move id="lleg6" angle="-44.096558920448906"/>
        <move id="rleg6" angle="44.096558920448906"/>
        <move id="larm1" angle="13.307045067003035"/>
        <move id="rarm1" angle="13.307045067003035"/>
        <move id="larm2" angle="50.179772281964254"/>
        <move id="rarm2" angle="-50.179772281964254"/>
        <move id="larm3" angle="23.658539113138634"/>
        <move id="rarm3" angle="-23.658539113138634"/>
        <move id="larm4" angle="-81.93710328107076"/>
        <move id="rarm4" angle="81.93710328107076"/>
    </slot>
</behavior>
