<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="front" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="118.36236625212463" sim.kd_legs="9.76726320615206" sim.kp_rest="68.45488544155575" sim.kd_rest="3.206302439340516" behaviour.profile="sinusoidal">
    <slot delta="0.7782082499152292">
        <move id="laj1" angle="-66.688888703491"/>
        <move id="laj2" angle="-69.8894974344285"/>
        <move id="laj3" angle="1.6377408988504172"/>
        <move id="laj4" angle="-101.42636314397205"/>
        <move id="raj1" angle="-66.688888703491"/>
        <move id="raj2" angle="69.8894974344285"/>
        <move id="raj3" angle="1.6377408988504172"/>
        <move id="raj4" angle="101.42636314397205"/>
        <move id="llj1" angle="84.47094136265888"/>
        <move id="llj2" angle="-3.113754735847433"/>
        <move id="llj3" angle="23.273024091064844"/>
        <move id="llj4" angle="77.4563243801334"/>
        <move id="llj5" angle="-15.244043296373953"/>
        <move id="llj6" angle="-6.183742508217492"/>
        <move id="rlj1" angle="84.47094136265888"/>
        <move id="rlj2" angle="3.113754735847433"/>
        <move id="rlj3" angle="-23.273024091064844"/>
        <move id="rlj4" angle="77.4563243801334"/>
        <move id="rlj5" angle="-15.244043296373953"/>
        <move id="rlj6" angle="6.183742508217492"/>
    </slot>
    <slot delta="0.7964512639130841">
        <move id="laj1" angle="4.768911760899787"/>
        <move id="laj2" angle="-70.31943370279699"/>
        <move id="laj3" angle="93.75074966462216"/>
        <move id="laj4" angle="-13.139179338958186"/>
        <move id="raj1" angle="4.768911760899787"/>
        <move id="raj2" angle="70.31943370279699"/>
        <move id="raj3" angle="93.75074966462216"/>
        <move id="raj4" angle="13.139179338958186"/>
        <move id="llj1" angle="63.87843745501873"/>
        <move id="llj2" angle="5.3314408630245875"/>
        <move id="llj3" angle="5.552899027446141"/>
        <move id="llj4" angle="34.270356180037936"/>
        <move id="llj5" angle="-49.83410636447445"/>
        <move id="llj6" angle="25.07975668923619"/>
        <move id="rlj1" angle="63.87843745501873"/>
        <move id="rlj2" angle="-5.3314408630245875"/>
        <move id="rlj3" angle="-5.552899027446141"/>
        <move id="rlj4" angle="34.270356180037936"/>
        <move id="rlj5" angle="-49.83410636447445"/>
        <move id="rlj6" angle="-25.07975668923619"/>
    </slot>
    <slot delta="0.7935462432696614">
        <move id="laj1" angle="40.45314036651095"/>
        <move id="laj2" angle="-93.75845788952316"/>
        <move id="laj3" angle="91.33579968735893"/>
        <move id="laj4" angle="-25.802124102977665"/>
        <move id="raj1" angle="40.45314036651095"/>
        <move id="raj2" angle="93.75845788952316"/>
        <move id="raj3" angle="91.33579968735893"/>
        <move id="raj4" angle="25.802124102977665"/>
        <move id="llj1" angle="65.04621268285544"/>
        <move id="llj2" angle="47.108159498795715"/>
        <move id="llj3" angle="48.541072783432966"/>
        <move id="llj4" angle="60.304810514999396"/>
        <move id="llj5" angle="-36.43182690178771"/>
        <move id="llj6" angle="20.53266269561128"/>
        <move id="rlj1" angle="65.04621268285544"/>
        <move id="rlj2" angle="-47.108159498795715"/>
        <move id="rlj3" angle="-48.541072783432966"/>
        <move id="rlj4" angle="60.304810514999396"/>
        <move id="rlj5" angle="-36.43182690178771"/>
        <move id="rlj6" angle="-20.53266269561128"/>
    </slot>
    <slot delta="0.2826449265329978">
        <move id="laj1" angle="-17.745371327177644"/>
        <move id="laj2" angle="-95.81973315900294"/>
        <move id="laj3" angle="60.98054554520047"/>
        <move id="laj4" angle="-0.00011634671057692003"/>
        <move id="raj1" angle="-17.745371327177644"/>
        <move id="raj2" angle="95.81973315900294"/>
        <move id="raj3" angle="60.98054554520047"/>
        <move id="raj4" angle="0.00011634671057692003"/>
        <move id="llj1" angle="67.8390124277753"/>
        <move id="llj2" angle="8.42408777381057"/>
        <move id="llj3" angle="23.311882339546244"/>
        <move id="llj4" angle="38.25186542806191"/>
        <move id="llj5" angle="4.329985428456716"/>
        <move id="llj6" angle="21.847909010820075"/>
        <move id="rlj1" angle="67.8390124277753"/>
        <move id="rlj2" angle="-8.42408777381057"/>
        <move id="rlj3" angle="-23.311882339546244"/>
        <move id="rlj4" angle="38.25186542806191"/>
        <move id="rlj5" angle="4.329985428456716"/>
        <move id="rlj6" angle="-21.847909010820075"/>
    </slot>
    <slot delta="0.7834412718491472">
        <move id="laj1" angle="57.90930428238121"/>
        <move id="laj2" angle="-59.57240067332419"/>
        <move id="laj3" angle="125.83127311172073"/>
        <move id="laj4" angle="-31.748452160125073"/>
        <move id="raj1" angle="57.90930428238121"/>
        <move id="raj2" angle="59.57240067332419"/>
        <move id="raj3" angle="125.83127311172073"/>
        <move id="raj4" angle="31.748452160125073"/>
        <move id="llj1" angle="57.84275658996337"/>
        <move id="llj2" angle="78.58495964854518"/>
        <move id="llj3" angle="51.83606227983097"/>
        <move id="llj4" angle="13.432668569718372"/>
        <move id="llj5" angle="8.88196936818845"/>
        <move id="llj6" angle="-5.703192992638584"/>
        <move id="rlj1" angle="57.84275658996337"/>
        <move id="rlj2" angle="-78.58495964854518"/>
        <move id="rlj3" angle="-51.83606227983097"/>
        <move id="rlj4" angle="13.432668569718372"/>
        <move id="rlj5" angle="8.88196936818845"/>
        <move id="rlj6" angle="5.703192992638584"/>
    </slot>
</behavior>
