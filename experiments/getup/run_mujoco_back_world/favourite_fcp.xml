<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.462077619671618">
        <move id="2" angle="-29.89060905554972"/>
        <move id="3" angle="-29.89060905554972"/>
        <move id="4" angle="31.82755341336602"/>
        <move id="5" angle="31.82755341336602"/>
        <move id="6" angle="46.693653997251175"/>
        <move id="7" angle="46.693653997251175"/>
        <move id="8" angle="0.4973290257923857"/>
        <move id="9" angle="0.4973290257923857"/>
        <move id="10" angle="36.97877183983947"/>
        <move id="11" angle="36.97877183983947"/>
        <move id="12" angle="-5.274899354746832"/>
        <move id="13" angle="-5.274899354746832"/>
        <move id="14" angle="108.11980006156341"/>
        <move id="15" angle="108.11980006156341"/>
        <move id="16" angle="40.566119196368334"/>
        <move id="17" angle="40.566119196368334"/>
        <move id="18" angle="-41.23519702342569"/>
        <move id="19" angle="-41.23519702342569"/>
        <move id="20" angle="78.1401587140538"/>
        <move id="21" angle="78.1401587140538"/>
    </slot>
    <slot delta="0.30385008235022704">
        <move id="2" angle="-75.34032705236504"/>
        <move id="3" angle="-75.34032705236504"/>
        <move id="4" angle="44.430448035945155"/>
        <move id="5" angle="44.430448035945155"/>
        <move id="6" angle="63.51111554399481"/>
        <move id="7" angle="63.51111554399481"/>
        <move id="8" angle="-0.005077252652078812"/>
        <move id="9" angle="-0.005077252652078812"/>
        <move id="10" angle="-1.578746941733037"/>
        <move id="11" angle="-1.578746941733037"/>
        <move id="12" angle="-9.15922971293433"/>
        <move id="13" angle="-9.15922971293433"/>
        <move id="14" angle="-14.132059934360889"/>
        <move id="15" angle="-14.132059934360889"/>
        <move id="16" angle="36.04337254550933"/>
        <move id="17" angle="36.04337254550933"/>
        <move id="18" angle="-8.402318735855918"/>
        <move id="19" angle="-8.402318735855918"/>
        <move id="20" angle="50.66054923842328"/>
        <move id="21" angle="50.66054923842328"/>
    </slot>
    <slot delta="0.19075225451182623">
        <move id="2" angle="-89.80174150728271"/>
        <move id="3" angle="-89.80174150728271"/>
        <move id="4" angle="15.727144878063115"/>
        <move id="5" angle="15.727144878063115"/>
        <move id="6" angle="68.91076458419207"/>
        <move id="7" angle="68.91076458419207"/>
        <move id="8" angle="-122.33144099728504"/>
        <move id="9" angle="-122.33144099728504"/>
        <move id="10" angle="-30.889109184926454"/>
        <move id="11" angle="-30.889109184926454"/>
        <move id="12" angle="15.258719002831974"/>
        <move id="13" angle="15.258719002831974"/>
        <move id="14" angle="42.010666727849916"/>
        <move id="15" angle="42.010666727849916"/>
        <move id="16" angle="30.866220041335346"/>
        <move id="17" angle="30.866220041335346"/>
        <move id="18" angle="-4.584099228609272"/>
        <move id="19" angle="-4.584099228609272"/>
        <move id="20" angle="41.30923604501677"/>
        <move id="21" angle="41.30923604501677"/>
    </slot>
    <slot delta="0.07635603556310387">
        <move id="2" angle="-75.92041762231433"/>
        <move id="3" angle="-75.92041762231433"/>
        <move id="4" angle="44.96225195493043"/>
        <move id="5" angle="44.96225195493043"/>
        <move id="6" angle="26.740621854813565"/>
        <move id="7" angle="26.740621854813565"/>
        <move id="8" angle="-70.95339803181062"/>
        <move id="9" angle="-70.95339803181062"/>
        <move id="10" angle="-15.00898400129525"/>
        <move id="11" angle="-15.00898400129525"/>
        <move id="12" angle="-26.38220072519122"/>
        <move id="13" angle="-26.38220072519122"/>
        <move id="14" angle="115.42450273543136"/>
        <move id="15" angle="115.42450273543136"/>
        <move id="16" angle="31.56810580717402"/>
        <move id="17" angle="31.56810580717402"/>
        <move id="18" angle="-58.95377669162112"/>
        <move id="19" angle="-58.95377669162112"/>
        <move id="20" angle="45.20623725531294"/>
        <move id="21" angle="45.20623725531294"/>
    </slot>
    <slot delta="0.21471126819833564">
        <move id="2" angle="-3.601138210877327"/>
        <move id="3" angle="-3.601138210877327"/>
        <move id="4" angle="17.843375265106324"/>
        <move id="5" angle="17.843375265106324"/>
        <move id="6" angle="9.339055722384337"/>
        <move id="7" angle="9.339055722384337"/>
        <move id="8" angle="-38.64907035136938"/>
        <move id="9" angle="-38.64907035136938"/>
        <move id="10" angle="18.085252351117646"/>
        <move id="11" angle="18.085252351117646"/>
        <move id="12" angle="-22.345759295296414"/>
        <move id="13" angle="-22.345759295296414"/>
        <move id="14" angle="-7.107760703431627"/>
        <move id="15" angle="-7.107760703431627"/>
        <move id="16" angle="58.83301978717821"/>
        <move id="17" angle="58.83301978717821"/>
        <move id="18" angle="-84.66216346385616"/>
        <move id="19" angle="-84.66216346385616"/>
        <move id="20" angle="53.67732196161001"/>
        <move id="21" angle="53.67732196161001"/>
    </slot>
</behavior>
