<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4999933073061641">
        <move id="lleg1" angle="-41.223427783106644"/>
        <move id="rleg1" angle="-41.223427783106644"/>
        <move id="lleg2" angle="24.207790068226714"/>
        <move id="rleg2" angle="-24.207790068226714"/>
        <move id="lleg3" angle="66.49440636457985"/>
        <move id="rleg3" angle="66.49440636457985"/>
        <move id="lleg4" angle="-0.10284124701087549"/>
        <move id="rleg4" angle="-0.10284124701087549"/>
        <move id="lleg5" angle="46.477329508668674"/>
        <move id="rleg5" angle="46.477329508668674"/>
        <move id="lleg6" angle="-5.576878186840446"/>
        <move id="rleg6" angle="5.576878186840446"/>
        <move id="larm1" angle="91.3229381149166"/>
        <move id="rarm1" angle="91.3229381149166"/>
        <move id="larm2" angle="42.782935778079406"/>
        <move id="rarm2" angle="-42.782935778079406"/>
        <move id="larm3" angle="58.2142278985968"/>
        <move id="rarm3" angle="-58.2142278985968"/>
        <move id="larm4" angle="-73.9172413541329"/>
        <move id="rarm4" angle="73.9172413541329"/>
    </slot>
    <slot delta="0.06032706111149789">
        <move id="lleg1" angle="-87.87689246683985"/>
        <move id="rleg1" angle="-87.87689246683985"/>
        <move id="lleg2" angle="33.40251904072126"/>
        <move id="rleg2" angle="-33.40251904072126"/>
        <move id="lleg3" angle="57.89337779487781"/>
        <move id="rleg3" angle="57.89337779487781"/>
        <move id="lleg4" angle="-0.9933711054797776"/>
        <move id="rleg4" angle="-0.9933711054797776"/>
        <move id="lleg5" angle="-14.83299835906027"/>
        <move id="rleg5" angle="-14.83299835906027"/>
        <move id="lleg6" angle="-6.249521404316091"/>
        <move id="rleg6" angle="6.249521404316091"/>
        <move id="larm1" angle="-28.585725383814424"/>
        <move id="rarm1" angle="-28.585725383814424"/>
        <move id="larm2" angle="35.77550672995056"/>
        <move id="rarm2" angle="-35.77550672995056"/>
        <move id="larm3" angle="8.25509599183728"/>
        <move id="rarm3" angle="-8.25509599183728"/>
        <move id="larm4" angle="-54.985645466721046"/>
        <move id="rarm4" angle="54.985645466721046"/>
    </slot>
    <slot delta="0.23722978149637453">
        <move id="lleg1" angle="-84.85004750946875"/>
        <move id="rleg1" angle="-84.85004750946875"/>
        <move id="lleg2" angle="11.171138319653608"/>
        <move id="rleg2" angle="-11.171138319653608"/>
        <move id="lleg3" angle="69.87529876098182"/>
        <move id="rleg3" angle="69.87529876098182"/>
        <move id="lleg4" angle="-120.9393142067314"/>
        <move id="rleg4" angle="-120.9393142067314"/>
        <move id="lleg5" angle="-29.818497633089763"/>
        <move id="rleg5" angle="-29.818497633089763"/>
        <move id="lleg6" angle="11.2441234271243"/>
        <move id="rleg6" angle="-11.2441234271243"/>
        <move id="larm1" angle="44.78459394108698"/>
        <move id="rarm1" angle="44.78459394108698"/>
        <move id="larm2" angle="11.44497079587374"/>
        <move id="rarm2" angle="-11.44497079587374"/>
        <move id="larm3" angle="-3.886372839573067"/>
        <move id="rarm3" angle="3.886372839573067"/>
        <move id="larm4" angle="-50.10099690574081"/>
        <move id="rarm4" angle="50.10099690574081"/>
    </slot>
    <slot delta="0.19485174447261816">
        <move id="lleg1" angle="-75.65314983949848"/>
        <move id="rleg1" angle="-75.65314983949848"/>
        <move id="lleg2" angle="39.9243844255102"/>
        <move id="rleg2" angle="-39.9243844255102"/>
        <move id="lleg3" angle="26.959535361105186"/>
        <move id="rleg3" angle="26.959535361105186"/>
        <move id="lleg4" angle="-66.40547922503879"/>
        <move id="rleg4" angle="-66.40547922503879"/>
        <move id="lleg5" angle="-11.279057596603021"/>
        <move id="rleg5" angle="-11.279057596603021"/>
        <move id="lleg6" angle="-12.666917060263046"/>
        <move id="rleg6" angle="12.666917060263046"/>
        <move id="larm1" angle="113.05389128660343"/>
        <move id="rarm1" angle="113.05389128660343"/>
        <move id="larm2" angle="27.278158391508544"/>
        <move id="rarm2" angle="-27.278158391508544"/>
        <move id="larm3" angle="50.83529303833144"/>
        <move id="rarm3" angle="-50.83529303833144"/>
        <move id="larm4" angle="-62.299858607862646"/>
        <move id="rarm4" angle="62.299858607862646"/>
    </slot>
    <slot delta="0.17744693212607227">
        <move id="lleg1" angle="0.983282763874044"/>
        <move id="rleg1" angle="0.983282763874044"/>
        <move id="lleg2" angle="0.742939401824863"/>
        <move id="rleg2" angle="-0.742939401824863"/>
        <move id="lleg3" angle="6.660858112926121"/>
        <move id="rleg3" angle="6.660858112926121"/>
        <move id="lleg4" angle="-41.53599753445185"/>
        <move id="rleg4" angle="-41.53599753445185"/>
        <move id="lleg5" angle="17.629353492309612"/>
        <move id="rleg5" angle="17.629353492309612"/>
        <move id="lleg6" angle="-20.639756398338342"/>
        <move id="rleg6" angle="20.639756398338342"/>
        <move id="larm1" angle="0.22824915674096857"/>
        <move id="rarm1" angle="0.22824915674096857"/>
        <move id="larm2" angle="60.20507120786073"/>
        <move id="rarm2" angle="-60.20507120786073"/>
        <move id="larm3" angle="71.17135271536853"/>
        <move id="rarm3" angle="-71.17135271536853"/>
        <move id="larm4" angle="-48.41821847192556"/>
        <move id="rarm4" angle="48.41821847192556"/>
    </slot>
</behavior>
