<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.04211618207518773" task.switch_phase="0.0008518020806458685" task.switch_slow="0.9688531704048439" task.switch_pace="0.09599720253906671" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.10299746725914452">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-5.4586318897761"/>
        <move id="3" angle="-12.126399254497755"/>
        <move id="4" angle="40.545526572422816"/>
        <move id="5" angle="18.30479587624509"/>
        <move id="6" angle="13.488558973619739"/>
        <move id="7" angle="34.807267950270585"/>
        <move id="8" angle="-46.39093209046643"/>
        <move id="9" angle="-103.46806359643786"/>
        <move id="10" angle="68.52802861787868"/>
        <move id="11" angle="52.18666915407999"/>
        <move id="12" angle="12.162811674622539"/>
        <move id="13" angle="-10.28416639776502"/>
        <move id="14" angle="-119.87440019119606"/>
        <move id="15" angle="-18.00480017832028"/>
        <move id="16" angle="66.18009294735668"/>
        <move id="17" angle="18.613076501993874"/>
        <move id="18" angle="-40.29624244693714"/>
        <move id="19" angle="-8.301353732561232"/>
        <move id="20" angle="7.249159589125632"/>
        <move id="21" angle="5.477021228106949"/>
    </slot>
    <slot delta="0.04054231274479686">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.06874258346923767"/>
        <move id="3" angle="-58.99467386269034"/>
        <move id="4" angle="36.26307916150837"/>
        <move id="5" angle="5.705032298230137"/>
        <move id="6" angle="39.26407926752237"/>
        <move id="7" angle="92.61358965417037"/>
        <move id="8" angle="-93.92672915532256"/>
        <move id="9" angle="-76.92336420140248"/>
        <move id="10" angle="52.39135500581172"/>
        <move id="11" angle="8.017877922717503"/>
        <move id="12" angle="8.377311860368998"/>
        <move id="13" angle="-21.8137477008135"/>
        <move id="14" angle="-108.5447142756243"/>
        <move id="15" angle="-116.62749850996845"/>
        <move id="16" angle="51.937622226212106"/>
        <move id="17" angle="88.74129508313341"/>
        <move id="18" angle="50.32184785092845"/>
        <move id="19" angle="48.72162261845569"/>
        <move id="20" angle="84.40426819997772"/>
        <move id="21" angle="0.3944438867244926"/>
    </slot>
    <slot delta="0.04587005044478115">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-7.586785958374733"/>
        <move id="3" angle="-30.332483524921486"/>
        <move id="4" angle="33.852738777320965"/>
        <move id="5" angle="20.951658986364553"/>
        <move id="6" angle="29.785067527283104"/>
        <move id="7" angle="84.45964863693754"/>
        <move id="8" angle="-63.357953458196796"/>
        <move id="9" angle="-40.21013556784146"/>
        <move id="10" angle="48.41158578650698"/>
        <move id="11" angle="-29.808055237928308"/>
        <move id="12" angle="-11.829661259279774"/>
        <move id="13" angle="-35.62610640902787"/>
        <move id="14" angle="-71.68625600239064"/>
        <move id="15" angle="-119.99534471949511"/>
        <move id="16" angle="18.78696447965614"/>
        <move id="17" angle="56.14117896537388"/>
        <move id="18" angle="55.686564815462376"/>
        <move id="19" angle="111.79615149029448"/>
        <move id="20" angle="28.941739154810207"/>
        <move id="21" angle="9.535665129926786"/>
    </slot>
    <slot delta="0.05799815975061633">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-0.3326076326032492"/>
        <move id="3" angle="0.9731017843350074"/>
        <move id="4" angle="17.112551696853465"/>
        <move id="5" angle="25.926121678270498"/>
        <move id="6" angle="34.47050652282756"/>
        <move id="7" angle="7.367822228329345"/>
        <move id="8" angle="0.5348455697307486"/>
        <move id="9" angle="-36.16123554447323"/>
        <move id="10" angle="53.004510754471525"/>
        <move id="11" angle="25.41033845425889"/>
        <move id="12" angle="-18.621518259697517"/>
        <move id="13" angle="-28.58226046491172"/>
        <move id="14" angle="-64.55195707712198"/>
        <move id="15" angle="-75.10850647827908"/>
        <move id="16" angle="55.38533100224129"/>
        <move id="17" angle="59.288275214341326"/>
        <move id="18" angle="52.778991323899604"/>
        <move id="19" angle="80.62538555016539"/>
        <move id="20" angle="32.206563675156424"/>
        <move id="21" angle="44.57682775308107"/>
    </slot>
</behavior>
