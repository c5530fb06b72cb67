<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.004374379973618506" task.switch_phase="0.20983352497241153" task.switch_slow="1.132818014156089" task.switch_pace="0.1759961593614554" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.043992386636548524">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-37.81617509498628"/>
        <move id="rleg1" angle="-8.631939274817931"/>
        <move id="lleg2" angle="14.527542622650675"/>
        <move id="rleg2" angle="18.574307854932393"/>
        <move id="lleg3" angle="27.311183414968376"/>
        <move id="rleg3" angle="38.74649643388007"/>
        <move id="lleg4" angle="-31.91398108978769"/>
        <move id="rleg4" angle="-123.3600869482254"/>
        <move id="lleg5" angle="58.59693851834534"/>
        <move id="rleg5" angle="44.84963509100898"/>
        <move id="lleg6" angle="8.463188167600904"/>
        <move id="rleg6" angle="2.1715368225963374"/>
        <move id="larm1" angle="-78.70716209551934"/>
        <move id="rarm1" angle="-64.55761080005188"/>
        <move id="larm2" angle="34.71873606382428"/>
        <move id="rarm2" angle="-14.642951460255098"/>
        <move id="larm3" angle="-22.65976207604507"/>
        <move id="rarm3" angle="48.57031445692359"/>
        <move id="larm4" angle="-68.32675831252867"/>
        <move id="rarm4" angle="77.55694891072129"/>
    </slot>
    <slot delta="0.04155869894343758">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-5.740230269500387"/>
        <move id="rleg1" angle="-0.014620520328683995"/>
        <move id="lleg2" angle="18.505592083732438"/>
        <move id="rleg2" angle="-11.973894395581482"/>
        <move id="lleg3" angle="6.350466734705333"/>
        <move id="rleg3" angle="93.18672034409735"/>
        <move id="lleg4" angle="0.6522909753464887"/>
        <move id="rleg4" angle="-7.600406004932552"/>
        <move id="lleg5" angle="55.441221568621415"/>
        <move id="rleg5" angle="28.36806030409018"/>
        <move id="lleg6" angle="-5.891568122297343"/>
        <move id="rleg6" angle="31.902769458514562"/>
        <move id="larm1" angle="-93.45870411624011"/>
        <move id="rarm1" angle="-113.66683985274058"/>
        <move id="larm2" angle="34.80806753439602"/>
        <move id="rarm2" angle="-68.51790238089109"/>
        <move id="larm3" angle="-16.515591441054696"/>
        <move id="rarm3" angle="-4.336647332993385"/>
        <move id="larm4" angle="-47.101040170942554"/>
        <move id="rarm4" angle="63.149096379086515"/>
    </slot>
    <slot delta="0.053454875340051965">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-18.93721327080387"/>
        <move id="rleg1" angle="-21.752454632040415"/>
        <move id="lleg2" angle="-9.129495491875273"/>
        <move id="rleg2" angle="-41.797712798919854"/>
        <move id="lleg3" angle="-2.575456798600154"/>
        <move id="rleg3" angle="33.71484128134543"/>
        <move id="lleg4" angle="-25.98069193882487"/>
        <move id="rleg4" angle="-22.622351538085006"/>
        <move id="lleg5" angle="66.03563958769664"/>
        <move id="rleg5" angle="23.503381114498907"/>
        <move id="lleg6" angle="-0.4811874622652077"/>
        <move id="rleg6" angle="14.095465453803172"/>
        <move id="larm1" angle="-37.025234549392536"/>
        <move id="rarm1" angle="-86.21839252014212"/>
        <move id="larm2" angle="46.61350821327214"/>
        <move id="rarm2" angle="-46.25423022049246"/>
        <move id="larm3" angle="-101.31570870197652"/>
        <move id="rarm3" angle="56.79827479217806"/>
        <move id="larm4" angle="-68.20967329152077"/>
        <move id="rarm4" angle="50.44621564612082"/>
    </slot>
</behavior>
