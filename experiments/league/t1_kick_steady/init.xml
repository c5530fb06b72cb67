<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="202.68289348612674" sim.kd_legs="5.77751022324993" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.04071728409108449">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="14.019207525226754"/>
        <move id="laj2" angle="-82.33971453450232"/>
        <move id="laj3" angle="-122.79234288083958"/>
        <move id="laj4" angle="-89.87835030758875"/>
        <move id="raj1" angle="43.21528521680777"/>
        <move id="raj2" angle="83.09691556176415"/>
        <move id="raj3" angle="-25.37437652928991"/>
        <move id="raj4" angle="3.1235833956910186"/>
        <move id="tj1" angle="36.05194595130496"/>
        <move id="llj1" angle="-56.34748804951551"/>
        <move id="llj2" angle="4.699592683178086"/>
        <move id="llj3" angle="-28.476601266355324"/>
        <move id="llj4" angle="84.84589643368011"/>
        <move id="llj5" angle="-23.72076455535527"/>
        <move id="llj6" angle="-23.56077458834705"/>
        <move id="rlj1" angle="-12.477083634517712"/>
        <move id="rlj2" angle="-10.353173641718307"/>
        <move id="rlj3" angle="-32.48216899699821"/>
        <move id="rlj4" angle="18.24151738204544"/>
        <move id="rlj5" angle="17.06345766558917"/>
        <move id="rlj6" angle="-12.630805551156314"/>
    </slot>
    <slot delta="0.045798830902289644">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-4.738352823491738"/>
        <move id="laj2" angle="-99.69440915944557"/>
        <move id="laj3" angle="-6.105540166822429"/>
        <move id="laj4" angle="-13.36555908506736"/>
        <move id="raj1" angle="40.82435906205089"/>
        <move id="raj2" angle="60.01796734712433"/>
        <move id="raj3" angle="8.07174747476381"/>
        <move id="raj4" angle="11.166210653984729"/>
        <move id="tj1" angle="-11.581478145486336"/>
        <move id="llj1" angle="-70.65131457155799"/>
        <move id="llj2" angle="37.2235402889781"/>
        <move id="llj3" angle="49.551096850898475"/>
        <move id="llj4" angle="123.70499258721584"/>
        <move id="llj5" angle="19.83835610132632"/>
        <move id="llj6" angle="14.650149578864045"/>
        <move id="rlj1" angle="39.852122345221545"/>
        <move id="rlj2" angle="-55.5190023559125"/>
        <move id="rlj3" angle="9.528847935187578"/>
        <move id="rlj4" angle="29.825662456179167"/>
        <move id="rlj5" angle="5.132845209026769"/>
        <move id="rlj6" angle="24.599838350799693"/>
    </slot>
    <slot delta="0.040176890630406914">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-1.3383552927627562"/>
        <move id="laj2" angle="-54.01511211520878"/>
        <move id="laj3" angle="12.999933037847867"/>
        <move id="laj4" angle="-69.41684600262721"/>
        <move id="raj1" angle="-17.689868800598575"/>
        <move id="raj2" angle="46.71320829482438"/>
        <move id="raj3" angle="-15.307868283176767"/>
        <move id="raj4" angle="19.430904692968817"/>
        <move id="tj1" angle="2.2736853452070136"/>
        <move id="llj1" angle="65.19194411315127"/>
        <move id="llj2" angle="29.193840133156577"/>
        <move id="llj3" angle="-53.895607462591805"/>
        <move id="llj4" angle="1.1168434733266404"/>
        <move id="llj5" angle="7.575367565387147"/>
        <move id="llj6" angle="-11.447191249645789"/>
        <move id="rlj1" angle="-2.09066325399413"/>
        <move id="rlj2" angle="-48.11061488337823"/>
        <move id="rlj3" angle="3.743173094484405"/>
        <move id="rlj4" angle="81.05894808694885"/>
        <move id="rlj5" angle="19.927226889476273"/>
        <move id="rlj6" angle="-2.1489366615026277"/>
    </slot>
    <slot delta="0.05106848874105019">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-25.900228581035563"/>
        <move id="laj2" angle="-97.75571618647284"/>
        <move id="laj3" angle="24.319421793543334"/>
        <move id="laj4" angle="-51.1080610948271"/>
        <move id="raj1" angle="55.67807154790487"/>
        <move id="raj2" angle="-6.640669074479334"/>
        <move id="raj3" angle="-14.972972902846351"/>
        <move id="raj4" angle="10.33675989601561"/>
        <move id="tj1" angle="-25.336224663511295"/>
        <move id="llj1" angle="-60.097681176229116"/>
        <move id="llj2" angle="19.48402885575855"/>
        <move id="llj3" angle="10.348250430459565"/>
        <move id="llj4" angle="17.723788780877545"/>
        <move id="llj5" angle="-25.94698301196286"/>
        <move id="llj6" angle="-9.087086922563355"/>
        <move id="rlj1" angle="-103.11986866070937"/>
        <move id="rlj2" angle="11.458851101467303"/>
        <move id="rlj3" angle="-19.836019401721806"/>
        <move id="rlj4" angle="57.95910460384683"/>
        <move id="rlj5" angle="-28.606777712231704"/>
        <move id="rlj6" angle="-18.747263058701336"/>
    </slot>
</behavior>
