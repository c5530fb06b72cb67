<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="215.51442805934406" sim.kd_legs="5.12771210946671" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.04507870267509904">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="2.1433991027251196"/>
        <move id="laj2" angle="-78.33779364635986"/>
        <move id="laj3" angle="-124.49538534342155"/>
        <move id="laj4" angle="-77.84225165028067"/>
        <move id="raj1" angle="48.94702559366922"/>
        <move id="raj2" angle="81.01954991065722"/>
        <move id="raj3" angle="-30.429270254259187"/>
        <move id="raj4" angle="6.635219366850482"/>
        <move id="tj1" angle="28.26963796794179"/>
        <move id="llj1" angle="-50.49270682921155"/>
        <move id="llj2" angle="8.481945704091455"/>
        <move id="llj3" angle="-28.139013485731972"/>
        <move id="llj4" angle="90.85031270801139"/>
        <move id="llj5" angle="-23.966792496012005"/>
        <move id="llj6" angle="-24.84679065726398"/>
        <move id="rlj1" angle="-16.701216752054528"/>
        <move id="rlj2" angle="-2.8191584555818707"/>
        <move id="rlj3" angle="-34.026104332995445"/>
        <move id="rlj4" angle="18.97949621217024"/>
        <move id="rlj5" angle="20.04989753285598"/>
        <move id="rlj6" angle="-15.25630156187468"/>
    </slot>
    <slot delta="0.041888072402664095">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-19.113674577285586"/>
        <move id="laj2" angle="-99.34261396959384"/>
        <move id="laj3" angle="1.035586195295032"/>
        <move id="laj4" angle="-13.838818550775848"/>
        <move id="raj1" angle="51.569251666041104"/>
        <move id="raj2" angle="62.86810147316324"/>
        <move id="raj3" angle="4.653526754037557"/>
        <move id="raj4" angle="10.8841895463045"/>
        <move id="tj1" angle="-13.742849263033136"/>
        <move id="llj1" angle="-70.47292239461487"/>
        <move id="llj2" angle="28.73937060081947"/>
        <move id="llj3" angle="53.754199135855295"/>
        <move id="llj4" angle="123.31616504167926"/>
        <move id="llj5" angle="19.80738734195881"/>
        <move id="llj6" angle="10.992708560636807"/>
        <move id="rlj1" angle="51.13860682678382"/>
        <move id="rlj2" angle="-49.611281795382205"/>
        <move id="rlj3" angle="3.8480944449690213"/>
        <move id="rlj4" angle="32.71092990195033"/>
        <move id="rlj5" angle="0.7235162594503848"/>
        <move id="rlj6" angle="24.931268596482603"/>
    </slot>
    <slot delta="0.04152146452005609">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-3.2322274187714157"/>
        <move id="laj2" angle="-53.27136313542769"/>
        <move id="laj3" angle="15.373044637983377"/>
        <move id="laj4" angle="-85.44168716628486"/>
        <move id="raj1" angle="-11.666515703740153"/>
        <move id="raj2" angle="41.19740261443989"/>
        <move id="raj3" angle="-30.541714420968464"/>
        <move id="raj4" angle="21.576310292594034"/>
        <move id="tj1" angle="-6.074610393852133"/>
        <move id="llj1" angle="67.31196919686002"/>
        <move id="llj2" angle="38.65735010370388"/>
        <move id="llj3" angle="-57.25855855379931"/>
        <move id="llj4" angle="4.9893642168886634e-05"/>
        <move id="llj5" angle="6.35100383211487"/>
        <move id="llj6" angle="-2.635566333450331"/>
        <move id="rlj1" angle="2.352743549635541"/>
        <move id="rlj2" angle="-59.858694923232136"/>
        <move id="rlj3" angle="1.6188493653072484"/>
        <move id="rlj4" angle="74.29316479049967"/>
        <move id="rlj5" angle="17.698436272347955"/>
        <move id="rlj6" angle="3.428591238760564"/>
    </slot>
    <slot delta="0.04000197272202329">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-34.45009488564909"/>
        <move id="laj2" angle="-99.30089088794215"/>
        <move id="laj3" angle="17.01780125350861"/>
        <move id="laj4" angle="-65.87889144657902"/>
        <move id="raj1" angle="60.28476744422363"/>
        <move id="raj2" angle="-9.37161796442986"/>
        <move id="raj3" angle="-20.066140462482622"/>
        <move id="raj4" angle="9.040164098751722"/>
        <move id="tj1" angle="-16.53442959197725"/>
        <move id="llj1" angle="-58.32948370236765"/>
        <move id="llj2" angle="18.852471779034545"/>
        <move id="llj3" angle="11.032594318901445"/>
        <move id="llj4" angle="15.993526328471955"/>
        <move id="llj5" angle="-21.934977977640003"/>
        <move id="llj6" angle="-0.4722895193280472"/>
        <move id="rlj1" angle="-100.57486043088818"/>
        <move id="rlj2" angle="9.475206277624167"/>
        <move id="rlj3" angle="-25.34697151947404"/>
        <move id="rlj4" angle="66.5052720761429"/>
        <move id="rlj5" angle="-29.95317655921348"/>
        <move id="rlj6" angle="-23.41513625914056"/>
    </slot>
</behavior>
