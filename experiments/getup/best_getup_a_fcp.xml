<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (best)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49920847031663507">
        <move id="2" angle="-21.265991704123408"/>
        <move id="3" angle="-21.265991704123408"/>
        <move id="4" angle="8.616114006018261"/>
        <move id="5" angle="8.616114006018261"/>
        <move id="6" angle="47.10265490521175"/>
        <move id="7" angle="47.10265490521175"/>
        <move id="8" angle="0.9588837758775153"/>
        <move id="9" angle="0.9588837758775153"/>
        <move id="10" angle="74.92588367530817"/>
        <move id="11" angle="74.92588367530817"/>
        <move id="12" angle="-26.26279236821666"/>
        <move id="13" angle="-26.26279236821666"/>
        <move id="14" angle="40.10906821180218"/>
        <move id="15" angle="40.10906821180218"/>
        <move id="16" angle="87.3445758992601"/>
        <move id="17" angle="87.3445758992601"/>
        <move id="18" angle="-27.86100664066132"/>
        <move id="19" angle="-27.86100664066132"/>
        <move id="20" angle="37.49321645480265"/>
        <move id="21" angle="37.49321645480265"/>
    </slot>
    <slot delta="0.4904454696332354">
        <move id="2" angle="-66.02038308352617"/>
        <move id="3" angle="-66.02038308352617"/>
        <move id="4" angle="39.7825908487677"/>
        <move id="5" angle="39.7825908487677"/>
        <move id="6" angle="64.0970621889478"/>
        <move id="7" angle="64.0970621889478"/>
        <move id="8" angle="-29.347663724891795"/>
        <move id="9" angle="-29.347663724891795"/>
        <move id="10" angle="-3.3133419056388664"/>
        <move id="11" angle="-3.3133419056388664"/>
        <move id="12" angle="-3.4509820616004294"/>
        <move id="13" angle="-3.4509820616004294"/>
        <move id="14" angle="6.097022734591052"/>
        <move id="15" angle="6.097022734591052"/>
        <move id="16" angle="23.56555550641088"/>
        <move id="17" angle="23.56555550641088"/>
        <move id="18" angle="34.0011074002734"/>
        <move id="19" angle="34.0011074002734"/>
        <move id="20" angle="83.41843884244125"/>
        <move id="21" angle="83.41843884244125"/>
    </slot>
    <slot delta="0.1326028581407416">
        <move id="2" angle="-89.77059616299694"/>
        <move id="3" angle="-89.77059616299694"/>
        <move id="4" angle="43.88171566999599"/>
        <move id="5" angle="43.88171566999599"/>
        <move id="6" angle="85.9236715820577"/>
        <move id="7" angle="85.9236715820577"/>
        <move id="8" angle="-126.63100898367753"/>
        <move id="9" angle="-126.63100898367753"/>
        <move id="10" angle="6.797627773741571"/>
        <move id="11" angle="6.797627773741571"/>
        <move id="12" angle="-5.822310271308167"/>
        <move id="13" angle="-5.822310271308167"/>
        <move id="14" angle="56.435403354920396"/>
        <move id="15" angle="56.435403354920396"/>
        <move id="16" angle="3.9583340469983197"/>
        <move id="17" angle="3.9583340469983197"/>
        <move id="18" angle="4.8580793908449404"/>
        <move id="19" angle="4.8580793908449404"/>
        <move id="20" angle="0.5103534530992349"/>
        <move id="21" angle="0.5103534530992349"/>
    </slot>
    <slot delta="0.060020863442275266">
        <move id="2" angle="-71.34742645290083"/>
        <move id="3" angle="-71.34742645290083"/>
        <move id="4" angle="44.992513501923966"/>
        <move id="5" angle="44.992513501923966"/>
        <move id="6" angle="49.21957076454759"/>
        <move id="7" angle="49.21957076454759"/>
        <move id="8" angle="-90.40438663641716"/>
        <move id="9" angle="-90.40438663641716"/>
        <move id="10" angle="-17.006784668776696"/>
        <move id="11" angle="-17.006784668776696"/>
        <move id="12" angle="-43.99729408534173"/>
        <move id="13" angle="-43.99729408534173"/>
        <move id="14" angle="119.47172288170222"/>
        <move id="15" angle="119.47172288170222"/>
        <move id="16" angle="66.67556634743896"/>
        <move id="17" angle="66.67556634743896"/>
        <move id="18" angle="-88.3732061189333"/>
        <move id="19" angle="-88.3732061189333"/>
        <move id="20" angle="12.336608755128596"/>
        <move id="21" angle="12.336608755128596"/>
    </slot>
    <slot delta="0.10830027151718044">
        <move id="2" angle="-28.207157543892166"/>
        <move id="3" angle="-28.207157543892166"/>
        <move id="4" angle="25.862292646741626"/>
        <move id="5" angle="25.862292646741626"/>
        <move id="6" angle="5.3577022330589505"/>
        <move id="7" angle="5.3577022330589505"/>
        <move id="8" angle="-35.88859884592853"/>
        <move id="9" angle="-35.88859884592853"/>
        <move id="10" angle="-1.6696217174187602"/>
        <move id="11" angle="-1.6696217174187602"/>
        <move id="12" angle="-44.096558920448906"/>
        <move id="13" angle="-44.096558920448906"/>
        <move id="14" angle="13.307045067003035"/>
        <move id="15" angle="13.307045067003035"/>
        <move id="16" angle="50.179772281964254"/>
        <move id="17" angle="50.179772281964254"/>
        <move id="18" angle="-23.658539113138634"/>
        <move id="19" angle="-23.658539113138634"/>
        <move id="20" angle="81.93710328107076"/>
        <move id="21" angle="81.93710328107076"/>
    </slot>
</behavior>
