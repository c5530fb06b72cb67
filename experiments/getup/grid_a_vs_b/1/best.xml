<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4934986071003174">
        <move id="lleg1" angle="-40.314553912177544"/>
        <move id="rleg1" angle="-40.314553912177544"/>
        <move id="lleg2" angle="12.207166633328072"/>
        <move id="rleg2" angle="-12.207166633328072"/>
        <move id="lleg3" angle="88.59354166644874"/>
        <move id="rleg3" angle="88.59354166644874"/>
        <move id="lleg4" angle="-19.299164615578718"/>
        <move id="rleg4" angle="-19.299164615578718"/>
        <move id="lleg5" angle="74.73885369422358"/>
        <move id="rleg5" angle="74.73885369422358"/>
        <move id="lleg6" angle="12.086063763145255"/>
        <move id="rleg6" angle="-12.086063763145255"/>
        <move id="larm1" angle="105.23218492550411"/>
        <move id="rarm1" angle="105.23218492550411"/>
        <move id="larm2" angle="68.32423177963926"/>
        <move id="rarm2" angle="-68.32423177963926"/>
        <move id="larm3" angle="-79.3213596887605"/>
        <move id="rarm3" angle="79.3213596887605"/>
        <move id="larm4" angle="-27.63418436137085"/>
        <move id="rarm4" angle="27.63418436137085"/>
    </slot>
    <slot delta="0.34679486216313266">
        <move id="lleg1" angle="-89.95909894996936"/>
        <move id="rleg1" angle="-89.95909894996936"/>
        <move id="lleg2" angle="3.6026829024669915"/>
        <move id="rleg2" angle="-3.6026829024669915"/>
        <move id="lleg3" angle="44.355103907262745"/>
        <move id="rleg3" angle="44.355103907262745"/>
        <move id="lleg4" angle="-5.033669220476625"/>
        <move id="rleg4" angle="-5.033669220476625"/>
        <move id="lleg5" angle="15.781908507519589"/>
        <move id="rleg5" angle="15.781908507519589"/>
        <move id="lleg6" angle="21.97062656909705"/>
        <move id="rleg6" angle="-21.97062656909705"/>
        <move id="larm1" angle="113.14983118110545"/>
        <move id="rarm1" angle="113.14983118110545"/>
        <move id="larm2" angle="72.80135694849798"/>
        <move id="rarm2" angle="-72.80135694849798"/>
        <move id="larm3" angle="118.26957704558144"/>
        <move id="rarm3" angle="-118.26957704558144"/>
        <move id="larm4" angle="-89.67358691544885"/>
        <move id="rarm4" angle="89.67358691544885"/>
    </slot>
    <slot delta="0.17955995567133068">
        <move id="lleg1" angle="-86.52583363370026"/>
        <move id="rleg1" angle="-86.52583363370026"/>
        <move id="lleg2" angle="24.460377870668516"/>
        <move id="rleg2" angle="-24.460377870668516"/>
        <move id="lleg3" angle="-0.2758158531380168"/>
        <move id="rleg3" angle="-0.2758158531380168"/>
        <move id="lleg4" angle="-15.159391337999537"/>
        <move id="rleg4" angle="-15.159391337999537"/>
        <move id="lleg5" angle="74.17518893076499"/>
        <move id="rleg5" angle="74.17518893076499"/>
        <move id="lleg6" angle="8.402390542494437"/>
        <move id="rleg6" angle="-8.402390542494437"/>
        <move id="larm1" angle="-18.904563175674355"/>
        <move id="rarm1" angle="-18.904563175674355"/>
        <move id="larm2" angle="17.729940991118106"/>
        <move id="rarm2" angle="-17.729940991118106"/>
        <move id="larm3" angle="-63.03112079620838"/>
        <move id="rarm3" angle="63.03112079620838"/>
        <move id="larm4" angle="0.2340734612838986"/>
        <move id="rarm4" angle="-0.2340734612838986"/>
    </slot>
    <slot delta="0.09357818004241927">
        <move id="lleg1" angle="-29.385080709046015"/>
        <move id="rleg1" angle="-29.385080709046015"/>
        <move id="lleg2" angle="42.13908837189999"/>
        <move id="rleg2" angle="-42.13908837189999"/>
        <move id="lleg3" angle="-5.504904393868387"/>
        <move id="rleg3" angle="-5.504904393868387"/>
        <move id="lleg4" angle="-5.15098691495443"/>
        <move id="rleg4" angle="-5.15098691495443"/>
        <move id="lleg5" angle="33.19302139481498"/>
        <move id="rleg5" angle="33.19302139481498"/>
        <move id="lleg6" angle="-7.568149100898772"/>
        <move id="rleg6" angle="7.568149100898772"/>
        <move id="larm1" angle="-118.82483309408755"/>
        <move id="rarm1" angle="-118.82483309408755"/>
        <move id="larm2" angle="50.08321543520381"/>
        <move id="rarm2" angle="-50.08321543520381"/>
        <move id="larm3" angle="7.746393457950958"/>
        <move id="rarm3" angle="-7.746393457950958"/>
        <move id="larm4" angle="-29.324738048312426"/>
        <move id="rarm4" angle="29.324738048312426"/>
    </slot>
    <slot delta="0.07000896771802441">
        <move id="lleg1" angle="-23.72466376966034"/>
        <move id="rleg1" angle="-23.72466376966034"/>
        <move id="lleg2" angle="40.20045951165116"/>
        <move id="rleg2" angle="-40.20045951165116"/>
        <move id="lleg3" angle="25.320408661272282"/>
        <move id="rleg3" angle="25.320408661272282"/>
        <move id="lleg4" angle="-53.46449099355728"/>
        <move id="rleg4" angle="-53.46449099355728"/>
        <move id="lleg5" angle="37.166383481896304"/>
        <move id="rleg5" angle="37.166383481896304"/>
        <move id="lleg6" angle="-5.928794720593636"/>
        <move id="rleg6" angle="5.928794720593636"/>
        <move id="larm1" angle="107.74197121237954"/>
        <move id="rarm1" angle="107.74197121237954"/>
        <move id="larm2" angle="17.52962161856258"/>
        <move id="rarm2" angle="-17.52962161856258"/>
        <move id="larm3" angle="-119.8324933432257"/>
        <move id="rarm3" angle="119.8324933432257"/>
        <move id="larm4" angle="-0.3973797612243857"/>
        <move id="rarm4" angle="0.3973797612243857"/>
    </slot>
</behavior>
