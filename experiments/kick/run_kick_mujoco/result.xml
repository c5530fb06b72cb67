<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.19664812248984756">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-12.154062827797013"/>
        <move id="rleg1" angle="-26.38564805454179"/>
        <move id="lleg2" angle="33.320204666396506"/>
        <move id="rleg2" angle="23.740783871713425"/>
        <move id="lleg3" angle="44.10742910709304"/>
        <move id="rleg3" angle="66.08975703988823"/>
        <move id="lleg4" angle="-32.15046575730089"/>
        <move id="rleg4" angle="-65.53483982983596"/>
        <move id="lleg5" angle="55.84441896371955"/>
        <move id="rleg5" angle="38.18565395573049"/>
        <move id="lleg6" angle="-18.308739248184544"/>
        <move id="rleg6" angle="7.952181931248639"/>
        <move id="larm1" angle="-94.17095108105882"/>
        <move id="rarm1" angle="-45.0927086418448"/>
        <move id="larm2" angle="27.160138099078992"/>
        <move id="rarm2" angle="-32.853029820203474"/>
        <move id="larm3" angle="-34.336001779449276"/>
        <move id="rarm3" angle="52.08509140134313"/>
        <move id="larm4" angle="-59.03072731705479"/>
        <move id="rarm4" angle="42.34962216434554"/>
    </slot>
    <slot delta="0.04123194425362696">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-53.32732187777778"/>
        <move id="rleg1" angle="-12.250568844691074"/>
        <move id="lleg2" angle="-22.218108097454785"/>
        <move id="rleg2" angle="-12.449015275683394"/>
        <move id="lleg3" angle="-8.32381889604828"/>
        <move id="rleg3" angle="64.99818206876569"/>
        <move id="lleg4" angle="-53.76002176057709"/>
        <move id="rleg4" angle="-47.94414277261136"/>
        <move id="lleg5" angle="-3.2690634111693626"/>
        <move id="rleg5" angle="16.803009463279295"/>
        <move id="lleg6" angle="-41.07251441741966"/>
        <move id="rleg6" angle="28.347733410787228"/>
        <move id="larm1" angle="-38.32868736265732"/>
        <move id="rarm1" angle="-104.51947524581139"/>
        <move id="larm2" angle="38.95342468601851"/>
        <move id="rarm2" angle="-15.721305315369232"/>
        <move id="larm3" angle="-77.68210765566509"/>
        <move id="rarm3" angle="83.52302382186352"/>
        <move id="larm4" angle="-8.43346323920041"/>
        <move id="rarm4" angle="35.394320617184654"/>
    </slot>
    <slot delta="0.04561290459229159">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-5.305505298064183"/>
        <move id="rleg1" angle="-0.795778584438743"/>
        <move id="lleg2" angle="-2.959834660487221"/>
        <move id="rleg2" angle="-14.656047658261759"/>
        <move id="lleg3" angle="-3.6039864951397327"/>
        <move id="rleg3" angle="40.7619125093013"/>
        <move id="lleg4" angle="-3.528555508909175"/>
        <move id="rleg4" angle="-29.941017751703534"/>
        <move id="lleg5" angle="24.62075176943663"/>
        <move id="rleg5" angle="-30.013271896455244"/>
        <move id="lleg6" angle="23.69781574342315"/>
        <move id="rleg6" angle="41.77329538092308"/>
        <move id="larm1" angle="-36.592804916349046"/>
        <move id="rarm1" angle="-103.17695017646022"/>
        <move id="larm2" angle="26.446268808235054"/>
        <move id="rarm2" angle="-21.7237205693565"/>
        <move id="larm3" angle="-93.3527431295089"/>
        <move id="rarm3" angle="110.47468991673108"/>
        <move id="larm4" angle="-37.47390031457575"/>
        <move id="rarm4" angle="9.45431800422772"/>
    </slot>
</behavior>
