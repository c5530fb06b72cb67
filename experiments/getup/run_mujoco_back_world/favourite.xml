<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.462077619671618">
        <move id="lleg1" angle="-29.89060905554972"/>
        <move id="rleg1" angle="-29.89060905554972"/>
        <move id="lleg2" angle="31.82755341336602"/>
        <move id="rleg2" angle="-31.82755341336602"/>
        <move id="lleg3" angle="46.693653997251175"/>
        <move id="rleg3" angle="46.693653997251175"/>
        <move id="lleg4" angle="0.4973290257923857"/>
        <move id="rleg4" angle="0.4973290257923857"/>
        <move id="lleg5" angle="36.97877183983947"/>
        <move id="rleg5" angle="36.97877183983947"/>
        <move id="lleg6" angle="-5.274899354746832"/>
        <move id="rleg6" angle="5.274899354746832"/>
        <move id="larm1" angle="108.11980006156341"/>
        <move id="rarm1" angle="108.11980006156341"/>
        <move id="larm2" angle="40.566119196368334"/>
        <move id="rarm2" angle="-40.566119196368334"/>
        <move id="larm3" angle="41.23519702342569"/>
        <move id="rarm3" angle="-41.23519702342569"/>
        <move id="larm4" angle="-78.1401587140538"/>
        <move id="rarm4" angle="78.1401587140538"/>
    </slot>
    <slot delta="0.30385008235022704">
        <move id="lleg1" angle="-75.34032705236504"/>
        <move id="rleg1" angle="-75.34032705236504"/>
        <move id="lleg2" angle="44.430448035945155"/>
        <move id="rleg2" angle="-44.430448035945155"/>
        <move id="lleg3" angle="63.51111554399481"/>
        <move id="rleg3" angle="63.51111554399481"/>
        <move id="lleg4" angle="-0.005077252652078812"/>
        <move id="rleg4" angle="-0.005077252652078812"/>
        <move id="lleg5" angle="-1.578746941733037"/>
        <move id="rleg5" angle="-1.578746941733037"/>
        <move id="lleg6" angle="-9.15922971293433"/>
        <move id="rleg6" angle="9.15922971293433"/>
        <move id="larm1" angle="-14.132059934360889"/>
        <move id="rarm1" angle="-14.132059934360889"/>
        <move id="larm2" angle="36.04337254550933"/>
        <move id="rarm2" angle="-36.04337254550933"/>
        <move id="larm3" angle="8.402318735855918"/>
        <move id="rarm3" angle="-8.402318735855918"/>
        <move id="larm4" angle="-50.66054923842328"/>
        <move id="rarm4" angle="50.66054923842328"/>
    </slot>
    <slot delta="0.19075225451182623">
        <move id="lleg1" angle="-89.80174150728271"/>
        <move id="rleg1" angle="-89.80174150728271"/>
        <move id="lleg2" angle="15.727144878063115"/>
        <move id="rleg2" angle="-15.727144878063115"/>
        <move id="lleg3" angle="68.91076458419207"/>
        <move id="rleg3" angle="68.91076458419207"/>
        <move id="lleg4" angle="-122.33144099728504"/>
        <move id="rleg4" angle="-122.33144099728504"/>
        <move id="lleg5" angle="-30.889109184926454"/>
        <move id="rleg5" angle="-30.889109184926454"/>
        <move id="lleg6" angle="15.258719002831974"/>
        <move id="rleg6" angle="-15.258719002831974"/>
        <move id="larm1" angle="42.010666727849916"/>
        <move id="rarm1" angle="42.010666727849916"/>
        <move id="larm2" angle="30.866220041335346"/>
        <move id="rarm2" angle="-30.866220041335346"/>
        <move id="larm3" angle="4.584099228609272"/>
        <move id="rarm3" angle="-4.584099228609272"/>
        <move id="larm4" angle="-41.30923604501677"/>
        <move id="rarm4" angle="41.30923604501677"/>
    </slot>
    <slot delta="0.07635603556310387">
        <move id="lleg1" angle="-75.92041762231433"/>
        <move id="rleg1" angle="-75.92041762231433"/>
        <move id="lleg2" angle="44.96225195493043"/>
        <move id="rleg2" angle="-44.96225195493043"/>
        <move id="lleg3" angle="26.740621854813565"/>
        <move id="rleg3" angle="26.740621854813565"/>
        <move id="lleg4" angle="-70.95339803181062"/>
        <move id="rleg4" angle="-70.95339803181062"/>
        <move id="lleg5" angle="-15.00898400129525"/>
        <move id="rleg5" angle="-15.00898400129525"/>
        <move id="lleg6" angle="-26.38220072519122"/>
        <move id="rleg6" angle="26.38220072519122"/>
        <move id="larm1" angle="115.42450273543136"/>
        <move id="rarm1" angle="115.42450273543136"/>
        <move id="larm2" angle="31.56810580717402"/>
        <move id="rarm2" angle="-31.56810580717402"/>
        <move id="larm3" angle="58.95377669162112"/>
        <move id="rarm3" angle="-58.95377669162112"/>
        <move id="larm4" angle="-45.20623725531294"/>
        <move id="rarm4" angle="45.20623725531294"/>
    </slot>
    <slot delta="0.21471126819833564">
        <move id="lleg1" angle="-3.601138210877327"/>
        <move id="rleg1" angle="-3.601138210877327"/>
        <move id="lleg2" angle="17.843375265106324"/>
        <move id="rleg2" angle="-17.843375265106324"/>
        <move id="lleg3" angle="9.339055722384337"/>
        <move id="rleg3" angle="9.339055722384337"/>
        <move id="lleg4" angle="-38.64907035136938"/>
        <move id="rleg4" angle="-38.64907035136938"/>
        <move id="lleg5" angle="18.085252351117646"/>
        <move id="rleg5" angle="18.085252351117646"/>
        <move id="lleg6" angle="-22.345759295296414"/>
        <move id="rleg6" angle="22.345759295296414"/>
        <move id="larm1" angle="-7.107760703431627"/>
        <move id="rarm1" angle="-7.107760703431627"/>
        <move id="larm2" angle="58.83301978717821"/>
        <move id="rarm2" angle="-58.83301978717821"/>
        <move id="larm3" angle="84.66216346385616"/>
        <move id="rarm3" angle="-84.66216346385616"/>
        <move id="larm4" angle="-53.67732196161001"/>
        <move id="rarm4" angle="53.67732196161001"/>
    </slot>
</behavior>
