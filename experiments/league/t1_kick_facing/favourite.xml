<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="207.94405793172626" sim.kd_legs="6.735415845081992" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.04700599193753639">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="24.839739545775778"/>
        <move id="laj2" angle="-84.3150526353486"/>
        <move id="laj3" angle="-122.06636928932272"/>
        <move id="laj4" angle="-83.92364540144767"/>
        <move id="raj1" angle="47.54846113423236"/>
        <move id="raj2" angle="79.52593082081033"/>
        <move id="raj3" angle="-27.333189333099064"/>
        <move id="raj4" angle="2.684510537030057"/>
        <move id="tj1" angle="32.80015907844888"/>
        <move id="llj1" angle="-55.72690203318422"/>
        <move id="llj2" angle="5.95398794335113"/>
        <move id="llj3" angle="-31.179628709904907"/>
        <move id="llj4" angle="84.35040382971937"/>
        <move id="llj5" angle="-31.039604714998237"/>
        <move id="llj6" angle="-24.242394982958366"/>
        <move id="rlj1" angle="-16.62776232280848"/>
        <move id="rlj2" angle="-15.66040622597535"/>
        <move id="rlj3" angle="-33.42673341434385"/>
        <move id="rlj4" angle="16.530005004964668"/>
        <move id="rlj5" angle="13.511165016229775"/>
        <move id="rlj6" angle="-13.133649449006189"/>
    </slot>
    <slot delta="0.04209330737340623">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-6.274787078990585"/>
        <move id="laj2" angle="-99.65850512078966"/>
        <move id="laj3" angle="-9.229043901085369"/>
        <move id="laj4" angle="-17.257250452183783"/>
        <move id="raj1" angle="34.678203704971686"/>
        <move id="raj2" angle="66.52877787363664"/>
        <move id="raj3" angle="9.010134883480518"/>
        <move id="raj4" angle="18.261084045725607"/>
        <move id="tj1" angle="-2.853936361212938"/>
        <move id="llj1" angle="-66.54813726599389"/>
        <move id="llj2" angle="40.5615944409818"/>
        <move id="llj3" angle="47.813370419494554"/>
        <move id="llj4" angle="120.7685811089497"/>
        <move id="llj5" angle="19.358340682680165"/>
        <move id="llj6" angle="11.118284229262422"/>
        <move id="rlj1" angle="37.96447768347402"/>
        <move id="rlj2" angle="-55.94803573584908"/>
        <move id="rlj3" angle="6.861522984002164"/>
        <move id="rlj4" angle="33.39461381140588"/>
        <move id="rlj5" angle="5.034853632272039"/>
        <move id="rlj6" angle="21.59025475992589"/>
    </slot>
    <slot delta="0.040787182157840225">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="1.389561317562027"/>
        <move id="laj2" angle="-56.124924172440444"/>
        <move id="laj3" angle="10.200312632913736"/>
        <move id="laj4" angle="-65.73385070512164"/>
        <move id="raj1" angle="-20.798142382934493"/>
        <move id="raj2" angle="42.58610170655675"/>
        <move id="raj3" angle="-21.17828028629227"/>
        <move id="raj4" angle="13.181156827646687"/>
        <move id="tj1" angle="-1.158748562776843"/>
        <move id="llj1" angle="66.0625340994406"/>
        <move id="llj2" angle="27.02664182678165"/>
        <move id="llj3" angle="-55.77309582529681"/>
        <move id="llj4" angle="0.7476278351988166"/>
        <move id="llj5" angle="0.42387548966600974"/>
        <move id="llj6" angle="-14.745931204160668"/>
        <move id="rlj1" angle="3.6895234647177517"/>
        <move id="rlj2" angle="-42.3576548467403"/>
        <move id="rlj3" angle="1.0464545136715273"/>
        <move id="rlj4" angle="76.02339903368384"/>
        <move id="rlj5" angle="20.048605901812486"/>
        <move id="rlj6" angle="4.312137760983958"/>
    </slot>
    <slot delta="0.0404574339940865">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-15.883591504880819"/>
        <move id="laj2" angle="-99.39655826572323"/>
        <move id="laj3" angle="27.561369802929597"/>
        <move id="laj4" angle="-46.97368935326546"/>
        <move id="raj1" angle="52.13961339321608"/>
        <move id="raj2" angle="-1.4701940775419615"/>
        <move id="raj3" angle="-9.522651750832097"/>
        <move id="raj4" angle="12.4930497983182"/>
        <move id="tj1" angle="-30.076221121894655"/>
        <move id="llj1" angle="-66.43165930930464"/>
        <move id="llj2" angle="9.181148151702445"/>
        <move id="llj3" angle="16.55160958967339"/>
        <move id="llj4" angle="17.551883960652255"/>
        <move id="llj5" angle="-29.195849772488007"/>
        <move id="llj6" angle="-4.115871144775593"/>
        <move id="rlj1" angle="-103.12204677488202"/>
        <move id="rlj2" angle="8.644741939056082"/>
        <move id="rlj3" angle="-22.25800230132392"/>
        <move id="rlj4" angle="57.16169804687703"/>
        <move id="rlj5" angle="-28.489133789706994"/>
        <move id="rlj6" angle="-23.37534341054768"/>
    </slot>
</behavior>
