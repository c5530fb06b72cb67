<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="198.98767589600908" sim.kd_legs="5.341300350084945" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.040044013431757154">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="10.19645289604134"/>
        <move id="laj2" angle="-81.21994906753918"/>
        <move id="laj3" angle="-119.56936869617896"/>
        <move id="laj4" angle="-96.74683253638624"/>
        <move id="raj1" angle="44.26676231599317"/>
        <move id="raj2" angle="91.12151191106308"/>
        <move id="raj3" angle="-29.82191168538663"/>
        <move id="raj4" angle="7.530578692483997"/>
        <move id="tj1" angle="30.030656213219004"/>
        <move id="llj1" angle="-64.20075682933503"/>
        <move id="llj2" angle="12.938651163751992"/>
        <move id="llj3" angle="-35.45127051465812"/>
        <move id="llj4" angle="86.91779757046442"/>
        <move id="llj5" angle="-22.83446304078708"/>
        <move id="llj6" angle="-17.46687438555631"/>
        <move id="rlj1" angle="-17.692455499590388"/>
        <move id="rlj2" angle="-2.6205578534080374"/>
        <move id="rlj3" angle="-36.00933432784968"/>
        <move id="rlj4" angle="19.314400946307398"/>
        <move id="rlj5" angle="16.352718751998978"/>
        <move id="rlj6" angle="-20.666209103508304"/>
    </slot>
    <slot delta="0.043394631979313716">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-8.043838846722146"/>
        <move id="laj2" angle="-99.55384699155483"/>
        <move id="laj3" angle="0.263340315444772"/>
        <move id="laj4" angle="-11.973725313400422"/>
        <move id="raj1" angle="45.35667364641304"/>
        <move id="raj2" angle="50.29774672003319"/>
        <move id="raj3" angle="0.5105202442964512"/>
        <move id="raj4" angle="25.9321774719382"/>
        <move id="tj1" angle="-2.5410203735937245"/>
        <move id="llj1" angle="-69.37492380766855"/>
        <move id="llj2" angle="35.45683574160463"/>
        <move id="llj3" angle="44.65268787709924"/>
        <move id="llj4" angle="125.74923868670766"/>
        <move id="llj5" angle="19.921657429096534"/>
        <move id="llj6" angle="20.463900969369057"/>
        <move id="rlj1" angle="57.42307810987819"/>
        <move id="rlj2" angle="-54.69741400791892"/>
        <move id="rlj3" angle="4.705949633062261"/>
        <move id="rlj4" angle="29.56256744270206"/>
        <move id="rlj5" angle="6.912904543667821"/>
        <move id="rlj6" angle="19.865735897179015"/>
    </slot>
    <slot delta="0.047393314963686144">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-13.030948537405791"/>
        <move id="laj2" angle="-65.18411870237138"/>
        <move id="laj3" angle="17.112230296566267"/>
        <move id="laj4" angle="-77.76298261213857"/>
        <move id="raj1" angle="-17.5416331296601"/>
        <move id="raj2" angle="41.30629335904979"/>
        <move id="raj3" angle="-13.711289639307452"/>
        <move id="raj4" angle="25.43532981576574"/>
        <move id="tj1" angle="5.292867823249516"/>
        <move id="llj1" angle="72.48021130249619"/>
        <move id="llj2" angle="30.49873370885833"/>
        <move id="llj3" angle="-52.15744556744611"/>
        <move id="llj4" angle="0.4979312920561718"/>
        <move id="llj5" angle="15.626735677868275"/>
        <move id="llj6" angle="-16.578041871885247"/>
        <move id="rlj1" angle="-0.11071908172817757"/>
        <move id="rlj2" angle="-46.412049440848286"/>
        <move id="rlj3" angle="-0.29394608200828287"/>
        <move id="rlj4" angle="80.04432281622528"/>
        <move id="rlj5" angle="20.0248952815244"/>
        <move id="rlj6" angle="-0.5010327309234768"/>
    </slot>
    <slot delta="0.04024010688235076">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-18.656096856696593"/>
        <move id="laj2" angle="-98.59630922932685"/>
        <move id="laj3" angle="5.387091334588835"/>
        <move id="laj4" angle="-46.21658073846878"/>
        <move id="raj1" angle="51.139145819426425"/>
        <move id="raj2" angle="-4.3005847732832265"/>
        <move id="raj3" angle="-7.797977456623059"/>
        <move id="raj4" angle="10.413056080616624"/>
        <move id="tj1" angle="-23.099367734876836"/>
        <move id="llj1" angle="-70.53673294310869"/>
        <move id="llj2" angle="13.012237765099094"/>
        <move id="llj3" angle="27.165138132938907"/>
        <move id="llj4" angle="11.886476349579768"/>
        <move id="llj5" angle="-18.653560732315373"/>
        <move id="llj6" angle="-4.8635237489589365"/>
        <move id="rlj1" angle="-99.56983701916492"/>
        <move id="rlj2" angle="11.426609547482393"/>
        <move id="rlj3" angle="-24.02912603304444"/>
        <move id="rlj4" angle="59.20614722110281"/>
        <move id="rlj5" angle="-30.289792329110327"/>
        <move id="rlj6" angle="-23.148138298202895"/>
    </slot>
</behavior>
