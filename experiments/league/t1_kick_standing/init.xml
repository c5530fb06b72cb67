<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.05660907262866832">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="32.06034359678301"/>
        <move id="laj2" angle="-45.01262158444589"/>
        <move id="laj3" angle="-51.22461919989935"/>
        <move id="laj4" angle="-55.93976989341675"/>
        <move id="raj1" angle="8.041096034556162"/>
        <move id="raj2" angle="89.99662725238407"/>
        <move id="raj3" angle="-5.983651087900682"/>
        <move id="raj4" angle="16.42355738837521"/>
        <move id="tj1" angle="31.947066479706734"/>
        <move id="llj1" angle="-48.193477382579054"/>
        <move id="llj2" angle="1.3779240136813993"/>
        <move id="llj3" angle="-14.221573626408265"/>
        <move id="llj4" angle="29.464711795608235"/>
        <move id="llj5" angle="8.029146014542192"/>
        <move id="llj6" angle="18.374828513389097"/>
        <move id="rlj1" angle="-28.143806006665997"/>
        <move id="rlj2" angle="-35.18415502460324"/>
        <move id="rlj3" angle="10.377916347569363"/>
        <move id="rlj4" angle="5.329120268267904"/>
        <move id="rlj5" angle="-29.102106934310896"/>
        <move id="rlj6" angle="8.922227801642293"/>
    </slot>
    <slot delta="0.040331879937015966">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-4.885385320545048"/>
        <move id="laj2" angle="-90.40979694765248"/>
        <move id="laj3" angle="-27.96516135995291"/>
        <move id="laj4" angle="-5.843557860678288"/>
        <move id="raj1" angle="64.07399807205584"/>
        <move id="raj2" angle="57.88418676488258"/>
        <move id="raj3" angle="-36.29434665658697"/>
        <move id="raj4" angle="50.06848232388098"/>
        <move id="tj1" angle="-6.716318882931326"/>
        <move id="llj1" angle="-39.54834115433752"/>
        <move id="llj2" angle="84.35453713521136"/>
        <move id="llj3" angle="44.30674484215558"/>
        <move id="llj4" angle="111.39444274973755"/>
        <move id="llj5" angle="16.499307780705585"/>
        <move id="llj6" angle="24.954733876571524"/>
        <move id="rlj1" angle="81.6723000321036"/>
        <move id="rlj2" angle="-55.78153921291117"/>
        <move id="rlj3" angle="52.73375463068176"/>
        <move id="rlj4" angle="0.10697870315081834"/>
        <move id="rlj5" angle="-32.60598112075258"/>
        <move id="rlj6" angle="16.2571481922634"/>
    </slot>
    <slot delta="0.04081011886310028">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="32.01526640494736"/>
        <move id="laj2" angle="-64.65183710012798"/>
        <move id="laj3" angle="-11.326557074821856"/>
        <move id="laj4" angle="-16.160632281733214"/>
        <move id="raj1" angle="26.39813920089655"/>
        <move id="raj2" angle="46.7182998182678"/>
        <move id="raj3" angle="-23.48321842722291"/>
        <move id="raj4" angle="52.74252555010831"/>
        <move id="tj1" angle="21.836770141740395"/>
        <move id="llj1" angle="37.087939485778456"/>
        <move id="llj2" angle="-11.048753697093453"/>
        <move id="llj3" angle="-50.97933731815094"/>
        <move id="llj4" angle="33.47073718890105"/>
        <move id="llj5" angle="7.689280329034332"/>
        <move id="llj6" angle="-5.6739001878330555"/>
        <move id="rlj1" angle="-28.930068035141176"/>
        <move id="rlj2" angle="2.6908140697977956"/>
        <move id="rlj3" angle="38.19337831177972"/>
        <move id="rlj4" angle="70.41138606599472"/>
        <move id="rlj5" angle="-49.829348315097256"/>
        <move id="rlj6" angle="24.22786551062368"/>
    </slot>
    <slot delta="0.08036267286531659">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="3.688730053575007"/>
        <move id="laj2" angle="-43.296440670075356"/>
        <move id="laj3" angle="-16.746847270400167"/>
        <move id="laj4" angle="-55.09418418753541"/>
        <move id="raj1" angle="2.8963021662911643"/>
        <move id="raj2" angle="26.239614965349595"/>
        <move id="raj3" angle="-43.543206515696674"/>
        <move id="raj4" angle="1.1110220980843661"/>
        <move id="tj1" angle="-13.013558453523835"/>
        <move id="llj1" angle="-67.14070921928692"/>
        <move id="llj2" angle="-8.945550262475143"/>
        <move id="llj3" angle="38.106847249237745"/>
        <move id="llj4" angle="45.93284744019497"/>
        <move id="llj5" angle="-35.094881314210696"/>
        <move id="llj6" angle="-23.407513194115072"/>
        <move id="rlj1" angle="-99.09501679974036"/>
        <move id="rlj2" angle="11.32056660730943"/>
        <move id="rlj3" angle="-50.61272515203777"/>
        <move id="rlj4" angle="5.055861289249284"/>
        <move id="rlj5" angle="-4.718726093205497"/>
        <move id="rlj6" angle="-24.926435656424193"/>
    </slot>
</behavior>
