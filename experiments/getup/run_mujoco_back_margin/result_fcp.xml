<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (best)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4999933073061641">
        <move id="2" angle="-41.223427783106644"/>
        <move id="3" angle="-41.223427783106644"/>
        <move id="4" angle="24.207790068226714"/>
        <move id="5" angle="24.207790068226714"/>
        <move id="6" angle="66.49440636457985"/>
        <move id="7" angle="66.49440636457985"/>
        <move id="8" angle="-0.10284124701087549"/>
        <move id="9" angle="-0.10284124701087549"/>
        <move id="10" angle="46.477329508668674"/>
        <move id="11" angle="46.477329508668674"/>
        <move id="12" angle="-5.576878186840446"/>
        <move id="13" angle="-5.576878186840446"/>
        <move id="14" angle="91.3229381149166"/>
        <move id="15" angle="91.3229381149166"/>
        <move id="16" angle="42.782935778079406"/>
        <move id="17" angle="42.782935778079406"/>
        <move id="18" angle="-58.2142278985968"/>
        <move id="19" angle="-58.2142278985968"/>
        <move id="20" angle="73.9172413541329"/>
        <move id="21" angle="73.9172413541329"/>
    </slot>
    <slot delta="0.06032706111149789">
        <move id="2" angle="-87.87689246683985"/>
        <move id="3" angle="-87.87689246683985"/>
        <move id="4" angle="33.40251904072126"/>
        <move id="5" angle="33.40251904072126"/>
        <move id="6" angle="57.89337779487781"/>
        <move id="7" angle="57.89337779487781"/>
        <move id="8" angle="-0.9933711054797776"/>
        <move id="9" angle="-0.9933711054797776"/>
        <move id="10" angle="-14.83299835906027"/>
        <move id="11" angle="-14.83299835906027"/>
        <move id="12" angle="-6.249521404316091"/>
        <move id="13" angle="-6.249521404316091"/>
        <move id="14" angle="-28.585725383814424"/>
        <move id="15" angle="-28.585725383814424"/>
        <move id="16" angle="35.77550672995056"/>
        <move id="17" angle="35.77550672995056"/>
        <move id="18" angle="-8.25509599183728"/>
        <move id="19" angle="-8.25509599183728"/>
        <move id="20" angle="54.985645466721046"/>
        <move id="21" angle="54.985645466721046"/>
    </slot>
    <slot delta="0.23722978149637453">
        <move id="2" angle="-84.85004750946875"/>
        <move id="3" angle="-84.85004750946875"/>
        <move id="4" angle="11.171138319653608"/>
        <move id="5" angle="11.171138319653608"/>
        <move id="6" angle="69.87529876098182"/>
        <move id="7" angle="69.87529876098182"/>
        <move id="8" angle="-120.9393142067314"/>
        <move id="9" angle="-120.9393142067314"/>
        <move id="10" angle="-29.818497633089763"/>
        <move id="11" angle="-29.818497633089763"/>
        <move id="12" angle="11.2441234271243"/>
        <move id="13" angle="11.2441234271243"/>
        <move id="14" angle="44.78459394108698"/>
        <move id="15" angle="44.78459394108698"/>
        <move id="16" angle="11.44497079587374"/>
        <move id="17" angle="11.44497079587374"/>
        <move id="18" angle="3.886372839573067"/>
        <move id="19" angle="3.886372839573067"/>
        <move id="20" angle="50.10099690574081"/>
        <move id="21" angle="50.10099690574081"/>
    </slot>
    <slot delta="0.19485174447261816">
        <move id="2" angle="-75.65314983949848"/>
        <move id="3" angle="-75.65314983949848"/>
        <move id="4" angle="39.9243844255102"/>
        <move id="5" angle="39.9243844255102"/>
        <move id="6" angle="26.959535361105186"/>
        <move id="7" angle="26.959535361105186"/>
        <move id="8" angle="-66.40547922503879"/>
        <move id="9" angle="-66.40547922503879"/>
        <move id="10" angle="-11.279057596603021"/>
        <move id="11" angle="-11.279057596603021"/>
        <move id="12" angle="-12.666917060263046"/>
        <move id="13" angle="-12.666917060263046"/>
        <move id="14" angle="113.05389128660343"/>
        <move id="15" angle="113.05389128660343"/>
        <move id="16" angle="27.278158391508544"/>
        <move id="17" angle="27.278158391508544"/>
        <move id="18" angle="-50.83529303833144"/>
        <move id="19" angle="-50.83529303833144"/>
        <move id="20" angle="62.299858607862646"/>
        <move id="21" angle="62.299858607862646"/>
    </slot>
    <slot delta="0.17744693212607227">
        <move id="2" angle="0.983282763874044"/>
        <move id="3" angle="0.983282763874044"/>
        <move id="4" angle="0.742939401824863"/>
        <move id="5" angle="0.742939401824863"/>
        <move id="6" angle="6.660858112926121"/>
        <move id="7" angle="6.660858112926121"/>
        <move id="8" angle="-41.53599753445185"/>
        <move id="9" angle="-41.53599753445185"/>
        <move id="10" angle="17.629353492309612"/>
        <move id="11" angle="17.629353492309612"/>
        <move id="12" angle="-20.639756398338342"/>
        <move id="13" angle="-20.639756398338342"/>
        <move id="14" angle="0.22824915674096857"/>
        <move id="15" angle="0.22824915674096857"/>
        <move id="16" angle="60.20507120786073"/>
        <move id="17" angle="60.20507120786073"/>
        <move id="18" angle="-71.17135271536853"/>
        <move id="19" angle="-71.17135271536853"/>
        <move id="20" angle="48.41821847192556"/>
        <move id="21" angle="48.41821847192556"/>
    </slot>
</behavior>
