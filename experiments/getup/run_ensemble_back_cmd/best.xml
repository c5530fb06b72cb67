<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4956655033962504">
        <move id="lleg1" angle="-21.461053428356493"/>
        <move id="rleg1" angle="-21.461053428356493"/>
        <move id="lleg2" angle="13.398189602720057"/>
        <move id="rleg2" angle="-13.398189602720057"/>
        <move id="lleg3" angle="59.8360412458799"/>
        <move id="rleg3" angle="59.8360412458799"/>
        <move id="lleg4" angle="0.39514845009595234"/>
        <move id="rleg4" angle="0.39514845009595234"/>
        <move id="lleg5" angle="49.08688881555834"/>
        <move id="rleg5" angle="49.08688881555834"/>
        <move id="lleg6" angle="-7.519177189672153"/>
        <move id="rleg6" angle="7.519177189672153"/>
        <move id="larm1" angle="101.16151195385223"/>
        <move id="rarm1" angle="101.16151195385223"/>
        <move id="larm2" angle="24.475388062809493"/>
        <move id="rarm2" angle="-24.475388062809493"/>
        <move id="larm3" angle="66.61865585879755"/>
        <move id="rarm3" angle="-66.61865585879755"/>
        <move id="larm4" angle="-87.53078932681176"/>
        <move id="rarm4" angle="87.53078932681176"/>
    </slot>
    <slot delta="0.13864455178984764">
        <move id="lleg1" angle="-77.34707380225424"/>
        <move id="rleg1" angle="-77.34707380225424"/>
        <move id="lleg2" angle="40.466133620139075"/>
        <move id="rleg2" angle="-40.466133620139075"/>
        <move id="lleg3" angle="59.87167674210271"/>
        <move id="rleg3" angle="59.87167674210271"/>
        <move id="lleg4" angle="-14.934584638740173"/>
        <move id="rleg4" angle="-14.934584638740173"/>
        <move id="lleg5" angle="-20.863700948740817"/>
        <move id="rleg5" angle="-20.863700948740817"/>
        <move id="lleg6" angle="-16.721283372999203"/>
        <move id="rleg6" angle="16.721283372999203"/>
        <move id="larm1" angle="-48.33554294191911"/>
        <move id="rarm1" angle="-48.33554294191911"/>
        <move id="larm2" angle="44.28383875538425"/>
        <move id="rarm2" angle="-44.28383875538425"/>
        <move id="larm3" angle="-9.572431259509118"/>
        <move id="rarm3" angle="9.572431259509118"/>
        <move id="larm4" angle="-55.12168740229144"/>
        <move id="rarm4" angle="55.12168740229144"/>
    </slot>
    <slot delta="0.06682547418122811">
        <move id="lleg1" angle="-84.37601010849728"/>
        <move id="rleg1" angle="-84.37601010849728"/>
        <move id="lleg2" angle="31.091287831770458"/>
        <move id="rleg2" angle="-31.091287831770458"/>
        <move id="lleg3" angle="73.50248557288292"/>
        <move id="rleg3" angle="73.50248557288292"/>
        <move id="lleg4" angle="-121.23239603127969"/>
        <move id="rleg4" angle="-121.23239603127969"/>
        <move id="lleg5" angle="-23.05589651876205"/>
        <move id="rleg5" angle="-23.05589651876205"/>
        <move id="lleg6" angle="-8.550877648443855"/>
        <move id="rleg6" angle="8.550877648443855"/>
        <move id="larm1" angle="34.86696164654871"/>
        <move id="rarm1" angle="34.86696164654871"/>
        <move id="larm2" angle="21.709812193002303"/>
        <move id="rarm2" angle="-21.709812193002303"/>
        <move id="larm3" angle="-7.8847877093244385"/>
        <move id="rarm3" angle="7.8847877093244385"/>
        <move id="larm4" angle="-70.03766466126925"/>
        <move id="rarm4" angle="70.03766466126925"/>
    </slot>
    <slot delta="0.10963023734162007">
        <move id="lleg1" angle="-67.89456557418828"/>
        <move id="rleg1" angle="-67.89456557418828"/>
        <move id="lleg2" angle="42.89660592599341"/>
        <move id="rleg2" angle="-42.89660592599341"/>
        <move id="lleg3" angle="22.299352445383107"/>
        <move id="rleg3" angle="22.299352445383107"/>
        <move id="lleg4" angle="-65.63502964697115"/>
        <move id="rleg4" angle="-65.63502964697115"/>
        <move id="lleg5" angle="-29.45885996530554"/>
        <move id="rleg5" angle="-29.45885996530554"/>
        <move id="lleg6" angle="-14.334962320890629"/>
        <move id="rleg6" angle="14.334962320890629"/>
        <move id="larm1" angle="119.18553916049602"/>
        <move id="rarm1" angle="119.18553916049602"/>
        <move id="larm2" angle="7.346527307074938"/>
        <move id="rarm2" angle="-7.346527307074938"/>
        <move id="larm3" angle="39.391111333189784"/>
        <move id="rarm3" angle="-39.391111333189784"/>
        <move id="larm4" angle="-80.40794811415981"/>
        <move id="rarm4" angle="80.40794811415981"/>
    </slot>
    <slot delta="0.21082972620188772">
        <move id="lleg1" angle="-12.371961167759778"/>
        <move id="rleg1" angle="-12.371961167759778"/>
        <move id="lleg2" angle="16.753149685631783"/>
        <move id="rleg2" angle="-16.753149685631783"/>
        <move id="lleg3" angle="9.334186256559658"/>
        <move id="rleg3" angle="9.334186256559658"/>
        <move id="lleg4" angle="-49.931547324786"/>
        <move id="rleg4" angle="-49.931547324786"/>
        <move id="lleg5" angle="26.639809563708514"/>
        <move id="rleg5" angle="26.639809563708514"/>
        <move id="lleg6" angle="-35.88703321503396"/>
        <move id="rleg6" angle="35.88703321503396"/>
        <move id="larm1" angle="11.128018182268438"/>
        <move id="rarm1" angle="11.128018182268438"/>
        <move id="larm2" angle="44.62036629465371"/>
        <move id="rarm2" angle="-44.62036629465371"/>
        <move id="larm3" angle="51.70233209015472"/>
        <move id="rarm3" angle="-51.70233209015472"/>
        <move id="larm4" angle="-43.145355423317284"/>
        <move id="rarm4" angle="43.145355423317284"/>
    </slot>
</behavior>
