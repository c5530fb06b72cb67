<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4956655033962504">
        <move id="2" angle="-21.461053428356493"/>
        <move id="3" angle="-21.461053428356493"/>
        <move id="4" angle="13.398189602720057"/>
        <move id="5" angle="13.398189602720057"/>
        <move id="6" angle="59.8360412458799"/>
        <move id="7" angle="59.8360412458799"/>
        <move id="8" angle="0.39514845009595234"/>
        <move id="9" angle="0.39514845009595234"/>
        <move id="10" angle="49.08688881555834"/>
        <move id="11" angle="49.08688881555834"/>
        <move id="12" angle="-7.519177189672153"/>
        <move id="13" angle="-7.519177189672153"/>
        <move id="14" angle="101.16151195385223"/>
        <move id="15" angle="101.16151195385223"/>
        <move id="16" angle="24.475388062809493"/>
        <move id="17" angle="24.475388062809493"/>
        <move id="18" angle="-66.61865585879755"/>
        <move id="19" angle="-66.61865585879755"/>
        <move id="20" angle="87.53078932681176"/>
        <move id="21" angle="87.53078932681176"/>
    </slot>
    <slot delta="0.13864455178984764">
        <move id="2" angle="-77.34707380225424"/>
        <move id="3" angle="-77.34707380225424"/>
        <move id="4" angle="40.466133620139075"/>
        <move id="5" angle="40.466133620139075"/>
        <move id="6" angle="59.87167674210271"/>
        <move id="7" angle="59.87167674210271"/>
        <move id="8" angle="-14.934584638740173"/>
        <move id="9" angle="-14.934584638740173"/>
        <move id="10" angle="-20.863700948740817"/>
        <move id="11" angle="-20.863700948740817"/>
        <move id="12" angle="-16.721283372999203"/>
        <move id="13" angle="-16.721283372999203"/>
        <move id="14" angle="-48.33554294191911"/>
        <move id="15" angle="-48.33554294191911"/>
        <move id="16" angle="44.28383875538425"/>
        <move id="17" angle="44.28383875538425"/>
        <move id="18" angle="9.572431259509118"/>
        <move id="19" angle="9.572431259509118"/>
        <move id="20" angle="55.12168740229144"/>
        <move id="21" angle="55.12168740229144"/>
    </slot>
    <slot delta="0.06682547418122811">
        <move id="2" angle="-84.37601010849728"/>
        <move id="3" angle="-84.37601010849728"/>
        <move id="4" angle="31.091287831770458"/>
        <move id="5" angle="31.091287831770458"/>
        <move id="6" angle="73.50248557288292"/>
        <move id="7" angle="73.50248557288292"/>
        <move id="8" angle="-121.23239603127969"/>
        <move id="9" angle="-121.23239603127969"/>
        <move id="10" angle="-23.05589651876205"/>
        <move id="11" angle="-23.05589651876205"/>
        <move id="12" angle="-8.550877648443855"/>
        <move id="13" angle="-8.550877648443855"/>
        <move id="14" angle="34.86696164654871"/>
        <move id="15" angle="34.86696164654871"/>
        <move id="16" angle="21.709812193002303"/>
        <move id="17" angle="21.709812193002303"/>
        <move id="18" angle="7.8847877093244385"/>
        <move id="19" angle="7.8847877093244385"/>
        <move id="20" angle="70.03766466126925"/>
        <move id="21" angle="70.03766466126925"/>
    </slot>
    <slot delta="0.10963023734162007">
        <move id="2" angle="-67.89456557418828"/>
        <move id="3" angle="-67.89456557418828"/>
        <move id="4" angle="42.89660592599341"/>
        <move id="5" angle="42.89660592599341"/>
        <move id="6" angle="22.299352445383107"/>
        <move id="7" angle="22.299352445383107"/>
        <move id="8" angle="-65.63502964697115"/>
        <move id="9" angle="-65.63502964697115"/>
        <move id="10" angle="-29.45885996530554"/>
        <move id="11" angle="-29.45885996530554"/>
        <move id="12" angle="-14.334962320890629"/>
        <move id="13" angle="-14.334962320890629"/>
        <move id="14" angle="119.18553916049602"/>
        <move id="15" angle="119.18553916049602"/>
        <move id="16" angle="7.346527307074938"/>
        <move id="17" angle="7.346527307074938"/>
        <move id="18" angle="-39.391111333189784"/>
        <move id="19" angle="-39.391111333189784"/>
        <move id="20" angle="80.40794811415981"/>
        <move id="21" angle="80.40794811415981"/>
    </slot>
    <slot delta="0.21082972620188772">
        <move id="2" angle="-12.371961167759778"/>
        <move id="3" angle="-12.371961167759778"/>
        <move id="4" angle="16.753149685631783"/>
        <move id="5" angle="16.753149685631783"/>
        <move id="6" angle="9.334186256559658"/>
        <move id="7" angle="9.334186256559658"/>
        <move id="8" angle="-49.931547324786"/>
        <move id="9" angle="-49.931547324786"/>
        <move id="10" angle="26.639809563708514"/>
        <move id="11" angle="26.639809563708514"/>
        <move id="12" angle="-35.88703321503396"/>
        <move id="13" angle="-35.88703321503396"/>
        <move id="14" angle="11.128018182268438"/>
        <move id="15" angle="11.128018182268438"/>
        <move id="16" angle="44.62036629465371"/>
        <move id="17" angle="44.62036629465371"/>
        <move id="18" angle="-51.70233209015472"/>
        <move id="19" angle="-51.70233209015472"/>
        <move id="20" angle="43.145355423317284"/>
        <move id="21" angle="43.145355423317284"/>
    </slot>
</behavior>
