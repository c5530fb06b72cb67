<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.0006265492118355537" task.switch_phase="0.08412417729229385" task.switch_slow="0.5711638830523997" task.switch_pace="0.17023256141360862" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.06634373434097757">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-33.410278597166254"/>
        <move id="rleg1" angle="-5.29827647903263"/>
        <move id="lleg2" angle="14.08479540184091"/>
        <move id="rleg2" angle="0.42520678530849665"/>
        <move id="lleg3" angle="41.39080607210491"/>
        <move id="rleg3" angle="62.14933472058046"/>
        <move id="lleg4" angle="-60.582661169287675"/>
        <move id="rleg4" angle="-104.97013573228578"/>
        <move id="lleg5" angle="45.87333722606965"/>
        <move id="rleg5" angle="26.930251096066467"/>
        <move id="lleg6" angle="2.9408874662183706"/>
        <move id="rleg6" angle="30.299856865063553"/>
        <move id="larm1" angle="-89.30065956390482"/>
        <move id="rarm1" angle="-44.32864565506562"/>
        <move id="larm2" angle="76.60788790879937"/>
        <move id="rarm2" angle="-19.128992975098974"/>
        <move id="larm3" angle="8.430017899656562"/>
        <move id="rarm3" angle="-2.1275002012524595"/>
        <move id="larm4" angle="-21.189967043192645"/>
        <move id="rarm4" angle="25.435006229005573"/>
    </slot>
    <slot delta="0.04120871453493608">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.1593490383583145"/>
        <move id="rleg1" angle="-25.332143721363288"/>
        <move id="lleg2" angle="-6.9021914532078235"/>
        <move id="rleg2" angle="-12.749471737025324"/>
        <move id="lleg3" angle="39.349743277341176"/>
        <move id="rleg3" angle="83.59892236613733"/>
        <move id="lleg4" angle="-57.22040798026049"/>
        <move id="rleg4" angle="-35.66881992240403"/>
        <move id="lleg5" angle="19.230896423196853"/>
        <move id="rleg5" angle="-36.372595194855435"/>
        <move id="lleg6" angle="-7.425715915193543"/>
        <move id="rleg6" angle="-9.228618004474919"/>
        <move id="larm1" angle="-84.55380869468486"/>
        <move id="rarm1" angle="-118.77757077225631"/>
        <move id="larm2" angle="94.18349543290732"/>
        <move id="rarm2" angle="-55.2937686202393"/>
        <move id="larm3" angle="-15.67669827119473"/>
        <move id="rarm3" angle="34.1560515961083"/>
        <move id="larm4" angle="-81.81267577505778"/>
        <move id="rarm4" angle="25.530003623023003"/>
    </slot>
    <slot delta="0.34649284863536706">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-3.5974338592745028"/>
        <move id="rleg1" angle="0.7788344619237364"/>
        <move id="lleg2" angle="19.22239518885644"/>
        <move id="rleg2" angle="-30.166103452554808"/>
        <move id="lleg3" angle="40.379467410519375"/>
        <move id="rleg3" angle="40.3363088409124"/>
        <move id="lleg4" angle="-22.24251275317384"/>
        <move id="rleg4" angle="-18.447681519264307"/>
        <move id="lleg5" angle="52.24887799542543"/>
        <move id="rleg5" angle="2.6190291157540884"/>
        <move id="lleg6" angle="-5.009197920634868"/>
        <move id="rleg6" angle="39.29016781085461"/>
        <move id="larm1" angle="-79.31397495720869"/>
        <move id="rarm1" angle="-100.97117351196934"/>
        <move id="larm2" angle="37.23936404791226"/>
        <move id="rarm2" angle="-69.67365257556331"/>
        <move id="larm3" angle="-96.97326524826502"/>
        <move id="rarm3" angle="75.94790541499853"/>
        <move id="larm4" angle="-2.373151215712511"/>
        <move id="rarm4" angle="18.77673667220242"/>
    </slot>
</behavior>
