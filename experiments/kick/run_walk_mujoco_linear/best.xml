<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.005841230984382829" task.switch_phase="0.24400998105609187" task.switch_slow="1.1167443330225417" task.switch_pace="0.1693375260377979" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.040040723149660694">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-39.206784537768435"/>
        <move id="rleg1" angle="-8.37809514635179"/>
        <move id="lleg2" angle="13.56022043416683"/>
        <move id="rleg2" angle="20.031521162371348"/>
        <move id="lleg3" angle="25.15706849128526"/>
        <move id="rleg3" angle="34.624577625831634"/>
        <move id="lleg4" angle="-41.272782049881314"/>
        <move id="rleg4" angle="-129.28577903468687"/>
        <move id="lleg5" angle="58.965700959253745"/>
        <move id="rleg5" angle="45.83413213320854"/>
        <move id="lleg6" angle="6.048634862023185"/>
        <move id="rleg6" angle="-5.187445929047254"/>
        <move id="larm1" angle="-91.01847480470066"/>
        <move id="rarm1" angle="-43.85514722835849"/>
        <move id="larm2" angle="43.94815078153219"/>
        <move id="rarm2" angle="-12.956915466992221"/>
        <move id="larm3" angle="-15.04835851969682"/>
        <move id="rarm3" angle="47.048811347633226"/>
        <move id="larm4" angle="-64.57603562155892"/>
        <move id="rarm4" angle="89.8108431763746"/>
    </slot>
    <slot delta="0.04065770518799632">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-7.0252753476442535"/>
        <move id="rleg1" angle="0.9697574148504415"/>
        <move id="lleg2" angle="16.243333722980765"/>
        <move id="rleg2" angle="1.6143964499338068"/>
        <move id="lleg3" angle="9.166608259391516"/>
        <move id="rleg3" angle="89.92195832483006"/>
        <move id="lleg4" angle="0.7354910265249686"/>
        <move id="rleg4" angle="-0.03415946837255035"/>
        <move id="lleg5" angle="45.47993102156642"/>
        <move id="rleg5" angle="30.42411544018229"/>
        <move id="lleg6" angle="5.658025991460065"/>
        <move id="rleg6" angle="26.43084695167721"/>
        <move id="larm1" angle="-89.70137070648495"/>
        <move id="rarm1" angle="-99.84799908961982"/>
        <move id="larm2" angle="42.00672284522597"/>
        <move id="rarm2" angle="-54.83798860656824"/>
        <move id="larm3" angle="-20.010268383402227"/>
        <move id="rarm3" angle="-5.382741373890723"/>
        <move id="larm4" angle="-49.515363365736356"/>
        <move id="rarm4" angle="64.23001708658352"/>
    </slot>
    <slot delta="0.05432600477229227">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-18.53437543708702"/>
        <move id="rleg1" angle="-20.64319388727295"/>
        <move id="lleg2" angle="8.591448954922775"/>
        <move id="rleg2" angle="-33.82937093053975"/>
        <move id="lleg3" angle="-12.020362366085957"/>
        <move id="rleg3" angle="44.67013694993525"/>
        <move id="lleg4" angle="-25.937130437329238"/>
        <move id="rleg4" angle="-36.68875740071058"/>
        <move id="lleg5" angle="70.39828093203552"/>
        <move id="rleg5" angle="20.94065909728448"/>
        <move id="lleg6" angle="-4.108854409791704"/>
        <move id="rleg6" angle="11.412737056627908"/>
        <move id="larm1" angle="-32.291080246742155"/>
        <move id="rarm1" angle="-90.02644255000676"/>
        <move id="larm2" angle="46.38593888676985"/>
        <move id="rarm2" angle="-46.816902412881966"/>
        <move id="larm3" angle="-96.55825069288275"/>
        <move id="rarm3" angle="65.7274425627458"/>
        <move id="larm4" angle="-78.31859762663134"/>
        <move id="rarm4" angle="40.76155812996627"/>
    </slot>
</behavior>
