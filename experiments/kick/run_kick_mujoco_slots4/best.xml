<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.05468531188992394">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-8.5155709614801"/>
        <move id="rleg1" angle="-26.090302760753087"/>
        <move id="lleg2" angle="7.818521924783766"/>
        <move id="rleg2" angle="14.801751836754118"/>
        <move id="lleg3" angle="40.56770290233896"/>
        <move id="rleg3" angle="52.416290242556"/>
        <move id="lleg4" angle="-0.36761245221536853"/>
        <move id="rleg4" angle="-76.12722988628312"/>
        <move id="lleg5" angle="20.099488718121886"/>
        <move id="rleg5" angle="49.425085992406345"/>
        <move id="lleg6" angle="-1.927610667716678"/>
        <move id="rleg6" angle="14.713237768341365"/>
        <move id="larm1" angle="-83.2287059434934"/>
        <move id="rarm1" angle="-70.93065837187152"/>
        <move id="larm2" angle="43.71690181614079"/>
        <move id="rarm2" angle="-58.917233931782405"/>
        <move id="larm3" angle="-30.06754913472127"/>
        <move id="rarm3" angle="24.06165518237013"/>
        <move id="larm4" angle="-41.10423447059355"/>
        <move id="rarm4" angle="69.92554250116586"/>
    </slot>
    <slot delta="0.07207001472938632">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-26.5481853306841"/>
        <move id="rleg1" angle="-10.070022043976213"/>
        <move id="lleg2" angle="5.3968040912430695"/>
        <move id="rleg2" angle="-3.097767195901376"/>
        <move id="lleg3" angle="13.303581286208226"/>
        <move id="rleg3" angle="67.39054159910691"/>
        <move id="lleg4" angle="-21.563488342979007"/>
        <move id="rleg4" angle="-45.814830881904086"/>
        <move id="lleg5" angle="3.1502898173719425"/>
        <move id="rleg5" angle="-27.082177755805144"/>
        <move id="lleg6" angle="-33.482182265081164"/>
        <move id="rleg6" angle="44.20291775963204"/>
        <move id="larm1" angle="-63.52269480928917"/>
        <move id="rarm1" angle="-109.46262625067953"/>
        <move id="larm2" angle="69.8474219481945"/>
        <move id="rarm2" angle="-13.645441252830814"/>
        <move id="larm3" angle="-30.568246573679588"/>
        <move id="rarm3" angle="53.747593544832625"/>
        <move id="larm4" angle="0.7989590650355822"/>
        <move id="rarm4" angle="30.082761908428903"/>
    </slot>
    <slot delta="0.045269954159000994">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-27.446445712678816"/>
        <move id="rleg1" angle="-13.837040281306646"/>
        <move id="lleg2" angle="-4.410889857083273"/>
        <move id="rleg2" angle="-8.486219226827725"/>
        <move id="lleg3" angle="32.77738434496535"/>
        <move id="rleg3" angle="75.87825126209816"/>
        <move id="lleg4" angle="-22.056266214156963"/>
        <move id="rleg4" angle="-38.88276277194275"/>
        <move id="lleg5" angle="5.6062040531077635"/>
        <move id="rleg5" angle="10.279320952448899"/>
        <move id="lleg6" angle="-0.8017091826535498"/>
        <move id="rleg6" angle="6.272844086775451"/>
        <move id="larm1" angle="-85.66220565004718"/>
        <move id="rarm1" angle="-84.87161798950598"/>
        <move id="larm2" angle="38.90726227978833"/>
        <move id="rarm2" angle="-74.88130003240353"/>
        <move id="larm3" angle="-102.69453981958738"/>
        <move id="rarm3" angle="80.64210508779819"/>
        <move id="larm4" angle="0.5148488440341836"/>
        <move id="rarm4" angle="60.303753990369856"/>
    </slot>
    <slot delta="0.21046557116020895">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-29.001591817291814"/>
        <move id="rleg1" angle="-4.958268759150592"/>
        <move id="lleg2" angle="-8.143994172252373"/>
        <move id="rleg2" angle="-19.51698669532722"/>
        <move id="lleg3" angle="-5.552433667658519"/>
        <move id="rleg3" angle="33.39447679521942"/>
        <move id="lleg4" angle="-0.9334808797606229"/>
        <move id="rleg4" angle="-51.20620847371757"/>
        <move id="lleg5" angle="31.807319191305723"/>
        <move id="rleg5" angle="-17.803215652127072"/>
        <move id="lleg6" angle="-6.916407818262979"/>
        <move id="rleg6" angle="10.614318765814952"/>
        <move id="larm1" angle="-100.40369582072816"/>
        <move id="rarm1" angle="-49.817328155489264"/>
        <move id="larm2" angle="60.43610885502826"/>
        <move id="rarm2" angle="-50.23675245755424"/>
        <move id="larm3" angle="-97.46765956612577"/>
        <move id="rarm3" angle="75.53854616089511"/>
        <move id="larm4" angle="-9.327721282264847"/>
        <move id="rarm4" angle="44.00057959005426"/>
    </slot>
</behavior>
