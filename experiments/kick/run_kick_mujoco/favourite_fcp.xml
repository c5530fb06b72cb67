<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.19664812248984756">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-12.154062827797013"/>
        <move id="3" angle="-26.38564805454179"/>
        <move id="4" angle="33.320204666396506"/>
        <move id="5" angle="-23.740783871713425"/>
        <move id="6" angle="44.10742910709304"/>
        <move id="7" angle="66.08975703988823"/>
        <move id="8" angle="-32.15046575730089"/>
        <move id="9" angle="-65.53483982983596"/>
        <move id="10" angle="55.84441896371955"/>
        <move id="11" angle="38.18565395573049"/>
        <move id="12" angle="-18.308739248184544"/>
        <move id="13" angle="-7.952181931248639"/>
        <move id="14" angle="-94.17095108105882"/>
        <move id="15" angle="-45.0927086418448"/>
        <move id="16" angle="27.160138099078992"/>
        <move id="17" angle="32.853029820203474"/>
        <move id="18" angle="34.336001779449276"/>
        <move id="19" angle="52.08509140134313"/>
        <move id="20" angle="59.03072731705479"/>
        <move id="21" angle="42.34962216434554"/>
    </slot>
    <slot delta="0.04123194425362696">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-53.32732187777778"/>
        <move id="3" angle="-12.250568844691074"/>
        <move id="4" angle="-22.218108097454785"/>
        <move id="5" angle="12.449015275683394"/>
        <move id="6" angle="-8.32381889604828"/>
        <move id="7" angle="64.99818206876569"/>
        <move id="8" angle="-53.76002176057709"/>
        <move id="9" angle="-47.94414277261136"/>
        <move id="10" angle="-3.2690634111693626"/>
        <move id="11" angle="16.803009463279295"/>
        <move id="12" angle="-41.07251441741966"/>
        <move id="13" angle="-28.347733410787228"/>
        <move id="14" angle="-38.32868736265732"/>
        <move id="15" angle="-104.51947524581139"/>
        <move id="16" angle="38.95342468601851"/>
        <move id="17" angle="15.721305315369232"/>
        <move id="18" angle="77.68210765566509"/>
        <move id="19" angle="83.52302382186352"/>
        <move id="20" angle="8.43346323920041"/>
        <move id="21" angle="35.394320617184654"/>
    </slot>
    <slot delta="0.04561290459229159">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-5.305505298064183"/>
        <move id="3" angle="-0.795778584438743"/>
        <move id="4" angle="-2.959834660487221"/>
        <move id="5" angle="14.656047658261759"/>
        <move id="6" angle="-3.6039864951397327"/>
        <move id="7" angle="40.7619125093013"/>
        <move id="8" angle="-3.528555508909175"/>
        <move id="9" angle="-29.941017751703534"/>
        <move id="10" angle="24.62075176943663"/>
        <move id="11" angle="-30.013271896455244"/>
        <move id="12" angle="23.69781574342315"/>
        <move id="13" angle="-41.77329538092308"/>
        <move id="14" angle="-36.592804916349046"/>
        <move id="15" angle="-103.17695017646022"/>
        <move id="16" angle="26.446268808235054"/>
        <move id="17" angle="21.7237205693565"/>
        <move id="18" angle="93.3527431295089"/>
        <move id="19" angle="110.47468991673108"/>
        <move id="20" angle="37.47390031457575"/>
        <move id="21" angle="9.45431800422772"/>
    </slot>
</behavior>
