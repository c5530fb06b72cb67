<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.05161917548475518">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="33.904714870597914"/>
        <move id="laj2" angle="-44.30940417160373"/>
        <move id="laj3" angle="-53.85206770154396"/>
        <move id="laj4" angle="-55.53520378932919"/>
        <move id="raj1" angle="8.801880306749155"/>
        <move id="raj2" angle="93.35038524866943"/>
        <move id="raj3" angle="-4.31724270769109"/>
        <move id="raj4" angle="16.03560437725965"/>
        <move id="tj1" angle="26.81622181032509"/>
        <move id="llj1" angle="-48.663150230069895"/>
        <move id="llj2" angle="0.17995901731143427"/>
        <move id="llj3" angle="-15.901883614715878"/>
        <move id="llj4" angle="30.07659944811769"/>
        <move id="llj5" angle="10.426424720901537"/>
        <move id="llj6" angle="13.800012961122157"/>
        <move id="rlj1" angle="-32.32907859260804"/>
        <move id="rlj2" angle="-34.66997135967055"/>
        <move id="rlj3" angle="10.805325350433225"/>
        <move id="rlj4" angle="7.110377765176644"/>
        <move id="rlj5" angle="-27.154843423139592"/>
        <move id="rlj6" angle="11.032661534075231"/>
    </slot>
    <slot delta="0.040259281703193615">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-7.853345119619377"/>
        <move id="laj2" angle="-89.88763747436772"/>
        <move id="laj3" angle="-25.466087369609063"/>
        <move id="laj4" angle="-6.653896197911749"/>
        <move id="raj1" angle="63.85489888868155"/>
        <move id="raj2" angle="56.57277158682889"/>
        <move id="raj3" angle="-32.02622051634669"/>
        <move id="raj4" angle="49.406163627600186"/>
        <move id="tj1" angle="-6.738814820699943"/>
        <move id="llj1" angle="-41.262727500138695"/>
        <move id="llj2" angle="82.68681596842828"/>
        <move id="llj3" angle="45.772677202948"/>
        <move id="llj4" angle="111.62992531704525"/>
        <move id="llj5" angle="17.441591867765673"/>
        <move id="llj6" angle="24.7962494483822"/>
        <move id="rlj1" angle="79.92881828519091"/>
        <move id="rlj2" angle="-55.42734853121773"/>
        <move id="rlj3" angle="53.605794873134954"/>
        <move id="rlj4" angle="0.23429970131784833"/>
        <move id="rlj5" angle="-32.56429063396135"/>
        <move id="rlj6" angle="15.00201923878896"/>
    </slot>
    <slot delta="0.04182636968147975">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="27.026232475690335"/>
        <move id="laj2" angle="-65.46955617874119"/>
        <move id="laj3" angle="-10.71902820947944"/>
        <move id="laj4" angle="-17.97705063395955"/>
        <move id="raj1" angle="30.955924208672883"/>
        <move id="raj2" angle="44.70649901307431"/>
        <move id="raj3" angle="-28.847437922098983"/>
        <move id="raj4" angle="51.51378517434984"/>
        <move id="tj1" angle="23.3144996713447"/>
        <move id="llj1" angle="37.79640812392099"/>
        <move id="llj2" angle="-11.22520461679533"/>
        <move id="llj3" angle="-52.718650199299546"/>
        <move id="llj4" angle="35.942624442488054"/>
        <move id="llj5" angle="5.810901276060449"/>
        <move id="llj6" angle="-4.8674347949031755"/>
        <move id="rlj1" angle="-31.123728244815908"/>
        <move id="rlj2" angle="4.121716708725913"/>
        <move id="rlj3" angle="37.90104550310814"/>
        <move id="rlj4" angle="67.05673982650376"/>
        <move id="rlj5" angle="-49.470313180440215"/>
        <move id="rlj6" angle="24.572225950801716"/>
    </slot>
    <slot delta="0.07842822996668139">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="3.739257586859509"/>
        <move id="laj2" angle="-44.71475479128042"/>
        <move id="laj3" angle="-19.936472867001136"/>
        <move id="laj4" angle="-52.1971436749758"/>
        <move id="raj1" angle="7.768535457214099"/>
        <move id="raj2" angle="26.845398647620485"/>
        <move id="raj3" angle="-48.85007178568473"/>
        <move id="raj4" angle="1.5835235766887494"/>
        <move id="tj1" angle="-15.487942386780084"/>
        <move id="llj1" angle="-64.08545981000842"/>
        <move id="llj2" angle="-9.193352872662299"/>
        <move id="llj3" angle="39.43656220485608"/>
        <move id="llj4" angle="45.92920900354766"/>
        <move id="llj5" angle="-34.21639721216093"/>
        <move id="llj6" angle="-21.49256153653319"/>
        <move id="rlj1" angle="-95.16169521273841"/>
        <move id="rlj2" angle="7.75156207961092"/>
        <move id="rlj3" angle="-51.62868474377453"/>
        <move id="rlj4" angle="5.295203446778421"/>
        <move id="rlj5" angle="-3.8461655450930152"/>
        <move id="rlj6" angle="-24.40895879607223"/>
    </slot>
</behavior>
