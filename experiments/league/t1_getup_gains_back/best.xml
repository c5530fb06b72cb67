<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="251.63696426370157" sim.kd_legs="5.989665969800321" sim.kp_rest="149.97200096346694" sim.kd_rest="4.6628761473095" behaviour.profile="sinusoidal">
    <slot delta="0.7224699431515291">
        <move id="laj1" angle="-176.37961179944284"/>
        <move id="laj2" angle="82.08463747117892"/>
        <move id="laj3" angle="-95.17122011751289"/>
        <move id="laj4" angle="-97.60890014131104"/>
        <move id="raj1" angle="-176.37961179944284"/>
        <move id="raj2" angle="-82.08463747117892"/>
        <move id="raj3" angle="-95.17122011751289"/>
        <move id="raj4" angle="97.60890014131104"/>
        <move id="llj1" angle="-99.80434869040977"/>
        <move id="llj2" angle="-10.974814437228789"/>
        <move id="llj3" angle="-34.00798237723551"/>
        <move id="llj4" angle="3.948874206068647"/>
        <move id="llj5" angle="5.150013089818792"/>
        <move id="llj6" angle="22.662555513225463"/>
        <move id="rlj1" angle="-99.80434869040977"/>
        <move id="rlj2" angle="10.974814437228789"/>
        <move id="rlj3" angle="34.00798237723551"/>
        <move id="rlj4" angle="3.948874206068647"/>
        <move id="rlj5" angle="5.150013089818792"/>
        <move id="rlj6" angle="-22.662555513225463"/>
    </slot>
    <slot delta="0.765470000489276">
        <move id="laj1" angle="-163.83858806348098"/>
        <move id="laj2" angle="33.58159320277415"/>
        <move id="laj3" angle="-66.55759557248732"/>
        <move id="laj4" angle="-26.540644788313024"/>
        <move id="raj1" angle="-163.83858806348098"/>
        <move id="raj2" angle="-33.58159320277415"/>
        <move id="raj3" angle="-66.55759557248732"/>
        <move id="raj4" angle="26.540644788313024"/>
        <move id="llj1" angle="-98.60032830221053"/>
        <move id="llj2" angle="9.124457741339022"/>
        <move id="llj3" angle="-50.251297568633944"/>
        <move id="llj4" angle="0.694292169553761"/>
        <move id="llj5" angle="5.833120591048328"/>
        <move id="llj6" angle="-14.05614190421193"/>
        <move id="rlj1" angle="-98.60032830221053"/>
        <move id="rlj2" angle="-9.124457741339022"/>
        <move id="rlj3" angle="50.251297568633944"/>
        <move id="rlj4" angle="0.694292169553761"/>
        <move id="rlj5" angle="5.833120591048328"/>
        <move id="rlj6" angle="14.05614190421193"/>
    </slot>
    <slot delta="0.4043972048668461">
        <move id="laj1" angle="-175.539421173984"/>
        <move id="laj2" angle="54.506311136135196"/>
        <move id="laj3" angle="-53.187258460445115"/>
        <move id="laj4" angle="-78.4400042966855"/>
        <move id="raj1" angle="-175.539421173984"/>
        <move id="raj2" angle="-54.506311136135196"/>
        <move id="raj3" angle="-53.187258460445115"/>
        <move id="raj4" angle="78.4400042966855"/>
        <move id="llj1" angle="-103.13235626651313"/>
        <move id="llj2" angle="26.43188165900485"/>
        <move id="llj3" angle="26.93406619327112"/>
        <move id="llj4" angle="6.596742269243725"/>
        <move id="llj5" angle="4.594275000269079"/>
        <move id="llj6" angle="25.207602256032317"/>
        <move id="rlj1" angle="-103.13235626651313"/>
        <move id="rlj2" angle="-26.43188165900485"/>
        <move id="rlj3" angle="-26.93406619327112"/>
        <move id="rlj4" angle="6.596742269243725"/>
        <move id="rlj5" angle="4.594275000269079"/>
        <move id="rlj6" angle="-25.207602256032317"/>
    </slot>
    <slot delta="0.7999977064903248">
        <move id="laj1" angle="-187.57725558484876"/>
        <move id="laj2" angle="89.29928330014614"/>
        <move id="laj3" angle="-117.26731627264382"/>
        <move id="laj4" angle="-0.0001961290955421191"/>
        <move id="raj1" angle="-187.57725558484876"/>
        <move id="raj2" angle="-89.29928330014614"/>
        <move id="raj3" angle="-117.26731627264382"/>
        <move id="raj4" angle="0.0001961290955421191"/>
        <move id="llj1" angle="-81.75161580103138"/>
        <move id="llj2" angle="23.381667182195024"/>
        <move id="llj3" angle="51.88724999443188"/>
        <move id="llj4" angle="0.00030392216318943065"/>
        <move id="llj5" angle="-13.490425987401778"/>
        <move id="llj6" angle="3.472171578642758"/>
        <move id="rlj1" angle="-81.75161580103138"/>
        <move id="rlj2" angle="-23.381667182195024"/>
        <move id="rlj3" angle="-51.88724999443188"/>
        <move id="rlj4" angle="0.00030392216318943065"/>
        <move id="rlj5" angle="-13.490425987401778"/>
        <move id="rlj6" angle="-3.472171578642758"/>
    </slot>
    <slot delta="0.7961775727760592">
        <move id="laj1" angle="-184.9979660748807"/>
        <move id="laj2" angle="29.60430743498419"/>
        <move id="laj3" angle="-107.74645959916734"/>
        <move id="laj4" angle="-0.07097206064899098"/>
        <move id="raj1" angle="-184.9979660748807"/>
        <move id="raj2" angle="-29.60430743498419"/>
        <move id="raj3" angle="-107.74645959916734"/>
        <move id="raj4" angle="0.07097206064899098"/>
        <move id="llj1" angle="-101.75026926347083"/>
        <move id="llj2" angle="41.21044830697023"/>
        <move id="llj3" angle="46.2389496758646"/>
        <move id="llj4" angle="48.07636649204653"/>
        <move id="llj5" angle="-23.45697094523055"/>
        <move id="llj6" angle="24.13338160999337"/>
        <move id="rlj1" angle="-101.75026926347083"/>
        <move id="rlj2" angle="-41.21044830697023"/>
        <move id="rlj3" angle="-46.2389496758646"/>
        <move id="rlj4" angle="48.07636649204653"/>
        <move id="rlj5" angle="-23.45697094523055"/>
        <move id="rlj6" angle="-24.13338160999337"/>
    </slot>
</behavior>
