<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.04211618207518773" task.switch_phase="0.0008518020806458685" task.switch_slow="0.9688531704048439" task.switch_pace="0.09599720253906671" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.10299746725914452">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-5.4586318897761"/>
        <move id="rleg1" angle="-12.126399254497755"/>
        <move id="lleg2" angle="40.545526572422816"/>
        <move id="rleg2" angle="-18.30479587624509"/>
        <move id="lleg3" angle="13.488558973619739"/>
        <move id="rleg3" angle="34.807267950270585"/>
        <move id="lleg4" angle="-46.39093209046643"/>
        <move id="rleg4" angle="-103.46806359643786"/>
        <move id="lleg5" angle="68.52802861787868"/>
        <move id="rleg5" angle="52.18666915407999"/>
        <move id="lleg6" angle="12.162811674622539"/>
        <move id="rleg6" angle="10.28416639776502"/>
        <move id="larm1" angle="-119.87440019119606"/>
        <move id="rarm1" angle="-18.00480017832028"/>
        <move id="larm2" angle="66.18009294735668"/>
        <move id="rarm2" angle="-18.613076501993874"/>
        <move id="larm3" angle="40.29624244693714"/>
        <move id="rarm3" angle="-8.301353732561232"/>
        <move id="larm4" angle="-7.249159589125632"/>
        <move id="rarm4" angle="5.477021228106949"/>
    </slot>
    <slot delta="0.04054231274479686">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.06874258346923767"/>
        <move id="rleg1" angle="-58.99467386269034"/>
        <move id="lleg2" angle="36.26307916150837"/>
        <move id="rleg2" angle="-5.705032298230137"/>
        <move id="lleg3" angle="39.26407926752237"/>
        <move id="rleg3" angle="92.61358965417037"/>
        <move id="lleg4" angle="-93.92672915532256"/>
        <move id="rleg4" angle="-76.92336420140248"/>
        <move id="lleg5" angle="52.39135500581172"/>
        <move id="rleg5" angle="8.017877922717503"/>
        <move id="lleg6" angle="8.377311860368998"/>
        <move id="rleg6" angle="21.8137477008135"/>
        <move id="larm1" angle="-108.5447142756243"/>
        <move id="rarm1" angle="-116.62749850996845"/>
        <move id="larm2" angle="51.937622226212106"/>
        <move id="rarm2" angle="-88.74129508313341"/>
        <move id="larm3" angle="-50.32184785092845"/>
        <move id="rarm3" angle="48.72162261845569"/>
        <move id="larm4" angle="-84.40426819997772"/>
        <move id="rarm4" angle="0.3944438867244926"/>
    </slot>
    <slot delta="0.04587005044478115">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-7.586785958374733"/>
        <move id="rleg1" angle="-30.332483524921486"/>
        <move id="lleg2" angle="33.852738777320965"/>
        <move id="rleg2" angle="-20.951658986364553"/>
        <move id="lleg3" angle="29.785067527283104"/>
        <move id="rleg3" angle="84.45964863693754"/>
        <move id="lleg4" angle="-63.357953458196796"/>
        <move id="rleg4" angle="-40.21013556784146"/>
        <move id="lleg5" angle="48.41158578650698"/>
        <move id="rleg5" angle="-29.808055237928308"/>
        <move id="lleg6" angle="-11.829661259279774"/>
        <move id="rleg6" angle="35.62610640902787"/>
        <move id="larm1" angle="-71.68625600239064"/>
        <move id="rarm1" angle="-119.99534471949511"/>
        <move id="larm2" angle="18.78696447965614"/>
        <move id="rarm2" angle="-56.14117896537388"/>
        <move id="larm3" angle="-55.686564815462376"/>
        <move id="rarm3" angle="111.79615149029448"/>
        <move id="larm4" angle="-28.941739154810207"/>
        <move id="rarm4" angle="9.535665129926786"/>
    </slot>
    <slot delta="0.05799815975061633">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.3326076326032492"/>
        <move id="rleg1" angle="0.9731017843350074"/>
        <move id="lleg2" angle="17.112551696853465"/>
        <move id="rleg2" angle="-25.926121678270498"/>
        <move id="lleg3" angle="34.47050652282756"/>
        <move id="rleg3" angle="7.367822228329345"/>
        <move id="lleg4" angle="0.5348455697307486"/>
        <move id="rleg4" angle="-36.16123554447323"/>
        <move id="lleg5" angle="53.004510754471525"/>
        <move id="rleg5" angle="25.41033845425889"/>
        <move id="lleg6" angle="-18.621518259697517"/>
        <move id="rleg6" angle="28.58226046491172"/>
        <move id="larm1" angle="-64.55195707712198"/>
        <move id="rarm1" angle="-75.10850647827908"/>
        <move id="larm2" angle="55.38533100224129"/>
        <move id="rarm2" angle="-59.288275214341326"/>
        <move id="larm3" angle="-52.778991323899604"/>
        <move id="rarm3" angle="80.62538555016539"/>
        <move id="larm4" angle="-32.206563675156424"/>
        <move id="rarm4" angle="44.57682775308107"/>
    </slot>
</behavior>
