<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="228.660109941636" sim.kd_legs="6.2262897950874425" sim.kp_rest="171.47559986381697" sim.kd_rest="5.581054177589075" behaviour.profile="sinusoidal">
    <slot delta="0.060052755316140814">
        <move id="laj1" angle="65.74181022534123"/>
        <move id="laj2" angle="-74.62100992521577"/>
        <move id="laj3" angle="47.422474797141476"/>
        <move id="laj4" angle="-13.845762525310505"/>
        <move id="raj1" angle="65.74181022534123"/>
        <move id="raj2" angle="74.62100992521577"/>
        <move id="raj3" angle="47.422474797141476"/>
        <move id="raj4" angle="13.845762525310505"/>
        <move id="llj1" angle="-100.98689218514346"/>
        <move id="llj2" angle="14.355905341195836"/>
        <move id="llj3" angle="38.73882531399567"/>
        <move id="llj4" angle="18.818692808028146"/>
        <move id="llj5" angle="-16.437777383777586"/>
        <move id="llj6" angle="-8.378135816930378"/>
        <move id="rlj1" angle="-100.98689218514346"/>
        <move id="rlj2" angle="-14.355905341195836"/>
        <move id="rlj3" angle="-38.73882531399567"/>
        <move id="rlj4" angle="18.818692808028146"/>
        <move id="rlj5" angle="-16.437777383777586"/>
        <move id="rlj6" angle="8.378135816930378"/>
    </slot>
    <slot delta="0.06454307833306551">
        <move id="laj1" angle="54.166193807453695"/>
        <move id="laj2" angle="-95.52968973384881"/>
        <move id="laj3" angle="0.3285222370591825"/>
        <move id="laj4" angle="-23.021115382988384"/>
        <move id="raj1" angle="54.166193807453695"/>
        <move id="raj2" angle="95.52968973384881"/>
        <move id="raj3" angle="0.3285222370591825"/>
        <move id="raj4" angle="23.021115382988384"/>
        <move id="llj1" angle="-86.76880199641118"/>
        <move id="llj2" angle="14.996019936324"/>
        <move id="llj3" angle="54.30602111957939"/>
        <move id="llj4" angle="0.19074760383995193"/>
        <move id="llj5" angle="-30.15529104270855"/>
        <move id="llj6" angle="-7.783543084365988"/>
        <move id="rlj1" angle="-86.76880199641118"/>
        <move id="rlj2" angle="-14.996019936324"/>
        <move id="rlj3" angle="-54.30602111957939"/>
        <move id="rlj4" angle="0.19074760383995193"/>
        <move id="rlj5" angle="-30.15529104270855"/>
        <move id="rlj6" angle="7.783543084365988"/>
    </slot>
    <slot delta="0.06000704391790178">
        <move id="laj1" angle="44.79107793696857"/>
        <move id="laj2" angle="-92.09306399700397"/>
        <move id="laj3" angle="-41.57386801932826"/>
        <move id="laj4" angle="-5.8126191960908855"/>
        <move id="raj1" angle="44.79107793696857"/>
        <move id="raj2" angle="92.09306399700397"/>
        <move id="raj3" angle="-41.57386801932826"/>
        <move id="raj4" angle="5.8126191960908855"/>
        <move id="llj1" angle="-70.61624537846964"/>
        <move id="llj2" angle="-6.941930318867588"/>
        <move id="llj3" angle="-28.578909685393903"/>
        <move id="llj4" angle="132.39241323570252"/>
        <move id="llj5" angle="-25.94276835159834"/>
        <move id="llj6" angle="-14.6573338036901"/>
        <move id="rlj1" angle="-70.61624537846964"/>
        <move id="rlj2" angle="6.941930318867588"/>
        <move id="rlj3" angle="28.578909685393903"/>
        <move id="rlj4" angle="132.39241323570252"/>
        <move id="rlj5" angle="-25.94276835159834"/>
        <move id="rlj6" angle="14.6573338036901"/>
    </slot>
    <slot delta="0.06169026940752624">
        <move id="laj1" angle="69.09816163273004"/>
        <move id="laj2" angle="-77.94658836091006"/>
        <move id="laj3" angle="-17.741159363744686"/>
        <move id="laj4" angle="-0.8669052657462188"/>
        <move id="raj1" angle="69.09816163273004"/>
        <move id="raj2" angle="77.94658836091006"/>
        <move id="raj3" angle="-17.741159363744686"/>
        <move id="raj4" angle="0.8669052657462188"/>
        <move id="llj1" angle="-8.357349832200299"/>
        <move id="llj2" angle="4.586675201992879"/>
        <move id="llj3" angle="-56.57038025750833"/>
        <move id="llj4" angle="82.20670604077685"/>
        <move id="llj5" angle="16.065567184224747"/>
        <move id="llj6" angle="-9.318027057129028"/>
        <move id="rlj1" angle="-8.357349832200299"/>
        <move id="rlj2" angle="-4.586675201992879"/>
        <move id="rlj3" angle="56.57038025750833"/>
        <move id="rlj4" angle="82.20670604077685"/>
        <move id="rlj5" angle="16.065567184224747"/>
        <move id="rlj6" angle="9.318027057129028"/>
    </slot>
    <slot delta="0.061942531278046">
        <move id="laj1" angle="69.62937304665317"/>
        <move id="laj2" angle="-99.17141322189428"/>
        <move id="laj3" angle="38.11436140037532"/>
        <move id="laj4" angle="-0.856019940052029"/>
        <move id="raj1" angle="69.62937304665317"/>
        <move id="raj2" angle="99.17141322189428"/>
        <move id="raj3" angle="38.11436140037532"/>
        <move id="raj4" angle="0.856019940052029"/>
        <move id="llj1" angle="16.640279275799827"/>
        <move id="llj2" angle="7.369594930274243"/>
        <move id="llj3" angle="-9.83676635150596"/>
        <move id="llj4" angle="126.74929165343846"/>
        <move id="llj5" angle="-48.2920052594641"/>
        <move id="llj6" angle="8.038936080914446"/>
        <move id="rlj1" angle="16.640279275799827"/>
        <move id="rlj2" angle="-7.369594930274243"/>
        <move id="rlj3" angle="9.83676635150596"/>
        <move id="rlj4" angle="126.74929165343846"/>
        <move id="rlj5" angle="-48.2920052594641"/>
        <move id="rlj6" angle="-8.038936080914446"/>
    </slot>
    <slot delta="0.06320428846763375">
        <move id="laj1" angle="-145.34372223404986"/>
        <move id="laj2" angle="-41.52845134623042"/>
        <move id="laj3" angle="0.5148890132494728"/>
        <move id="laj4" angle="-15.016221929161055"/>
        <move id="raj1" angle="-145.34372223404986"/>
        <move id="raj2" angle="41.52845134623042"/>
        <move id="raj3" angle="0.5148890132494728"/>
        <move id="raj4" angle="15.016221929161055"/>
        <move id="llj1" angle="-98.2496250240081"/>
        <move id="llj2" angle="11.424491039940502"/>
        <move id="llj3" angle="-4.843626711882102"/>
        <move id="llj4" angle="120.02898515194605"/>
        <move id="llj5" angle="-38.790962813654545"/>
        <move id="llj6" angle="-25.204806872492675"/>
        <move id="rlj1" angle="-98.2496250240081"/>
        <move id="rlj2" angle="-11.424491039940502"/>
        <move id="rlj3" angle="4.843626711882102"/>
        <move id="rlj4" angle="120.02898515194605"/>
        <move id="rlj5" angle="-38.790962813654545"/>
        <move id="rlj6" angle="25.204806872492675"/>
    </slot>
    <slot delta="0.062274503141576225">
        <move id="laj1" angle="-77.66027622354484"/>
        <move id="laj2" angle="-69.35062173981657"/>
        <move id="laj3" angle="-8.348619875381274"/>
        <move id="laj4" angle="-5.105506867655357"/>
        <move id="raj1" angle="-77.66027622354484"/>
        <move id="raj2" angle="69.35062173981657"/>
        <move id="raj3" angle="-8.348619875381274"/>
        <move id="raj4" angle="5.105506867655357"/>
        <move id="llj1" angle="-89.6918965161674"/>
        <move id="llj2" angle="26.557188490831926"/>
        <move id="llj3" angle="7.409410746632901"/>
        <move id="llj4" angle="98.84503976426055"/>
        <move id="llj5" angle="-23.34827317930069"/>
        <move id="llj6" angle="-11.220983491105232"/>
        <move id="rlj1" angle="-89.6918965161674"/>
        <move id="rlj2" angle="-26.557188490831926"/>
        <move id="rlj3" angle="-7.409410746632901"/>
        <move id="rlj4" angle="98.84503976426055"/>
        <move id="rlj5" angle="-23.34827317930069"/>
        <move id="rlj6" angle="11.220983491105232"/>
    </slot>
    <slot delta="0.15694796780844456">
        <move id="laj1" angle="-21.23787714449209"/>
        <move id="laj2" angle="-53.02230777126795"/>
        <move id="laj3" angle="64.49951345790069"/>
        <move id="laj4" angle="-40.453469224579024"/>
        <move id="raj1" angle="-21.23787714449209"/>
        <move id="raj2" angle="53.02230777126795"/>
        <move id="raj3" angle="64.49951345790069"/>
        <move id="raj4" angle="40.453469224579024"/>
        <move id="llj1" angle="-4.915393932630593"/>
        <move id="llj2" angle="8.77701959642149"/>
        <move id="llj3" angle="22.238440725616428"/>
        <move id="llj4" angle="31.206077997898063"/>
        <move id="llj5" angle="1.5492154150389865"/>
        <move id="llj6" angle="-8.769849561052208"/>
        <move id="rlj1" angle="-4.915393932630593"/>
        <move id="rlj2" angle="-8.77701959642149"/>
        <move id="rlj3" angle="-22.238440725616428"/>
        <move id="rlj4" angle="31.206077997898063"/>
        <move id="rlj5" angle="1.5492154150389865"/>
        <move id="rlj6" angle="8.769849561052208"/>
    </slot>
</behavior>
