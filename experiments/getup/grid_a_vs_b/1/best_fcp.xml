<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4934986071003174">
        <move id="2" angle="-40.314553912177544"/>
        <move id="3" angle="-40.314553912177544"/>
        <move id="4" angle="12.207166633328072"/>
        <move id="5" angle="12.207166633328072"/>
        <move id="6" angle="88.59354166644874"/>
        <move id="7" angle="88.59354166644874"/>
        <move id="8" angle="-19.299164615578718"/>
        <move id="9" angle="-19.299164615578718"/>
        <move id="10" angle="74.73885369422358"/>
        <move id="11" angle="74.73885369422358"/>
        <move id="12" angle="12.086063763145255"/>
        <move id="13" angle="12.086063763145255"/>
        <move id="14" angle="105.23218492550411"/>
        <move id="15" angle="105.23218492550411"/>
        <move id="16" angle="68.32423177963926"/>
        <move id="17" angle="68.32423177963926"/>
        <move id="18" angle="79.3213596887605"/>
        <move id="19" angle="79.3213596887605"/>
        <move id="20" angle="27.63418436137085"/>
        <move id="21" angle="27.63418436137085"/>
    </slot>
    <slot delta="0.34679486216313266">
        <move id="2" angle="-89.95909894996936"/>
        <move id="3" angle="-89.95909894996936"/>
        <move id="4" angle="3.6026829024669915"/>
        <move id="5" angle="3.6026829024669915"/>
        <move id="6" angle="44.355103907262745"/>
        <move id="7" angle="44.355103907262745"/>
        <move id="8" angle="-5.033669220476625"/>
        <move id="9" angle="-5.033669220476625"/>
        <move id="10" angle="15.781908507519589"/>
        <move id="11" angle="15.781908507519589"/>
        <move id="12" angle="21.97062656909705"/>
        <move id="13" angle="21.97062656909705"/>
        <move id="14" angle="113.14983118110545"/>
        <move id="15" angle="113.14983118110545"/>
        <move id="16" angle="72.80135694849798"/>
        <move id="17" angle="72.80135694849798"/>
        <move id="18" angle="-118.26957704558144"/>
        <move id="19" angle="-118.26957704558144"/>
        <move id="20" angle="89.67358691544885"/>
        <move id="21" angle="89.67358691544885"/>
    </slot>
    <slot delta="0.17955995567133068">
        <move id="2" angle="-86.52583363370026"/>
        <move id="3" angle="-86.52583363370026"/>
        <move id="4" angle="24.460377870668516"/>
        <move id="5" angle="24.460377870668516"/>
        <move id="6" angle="-0.2758158531380168"/>
        <move id="7" angle="-0.2758158531380168"/>
        <move id="8" angle="-15.159391337999537"/>
        <move id="9" angle="-15.159391337999537"/>
        <move id="10" angle="74.17518893076499"/>
        <move id="11" angle="74.17518893076499"/>
        <move id="12" angle="8.402390542494437"/>
        <move id="13" angle="8.402390542494437"/>
        <move id="14" angle="-18.904563175674355"/>
        <move id="15" angle="-18.904563175674355"/>
        <move id="16" angle="17.729940991118106"/>
        <move id="17" angle="17.729940991118106"/>
        <move id="18" angle="63.03112079620838"/>
        <move id="19" angle="63.03112079620838"/>
        <move id="20" angle="-0.2340734612838986"/>
        <move id="21" angle="-0.2340734612838986"/>
    </slot>
    <slot delta="0.09357818004241927">
        <move id="2" angle="-29.385080709046015"/>
        <move id="3" angle="-29.385080709046015"/>
        <move id="4" angle="42.13908837189999"/>
        <move id="5" angle="42.13908837189999"/>
        <move id="6" angle="-5.504904393868387"/>
        <move id="7" angle="-5.504904393868387"/>
        <move id="8" angle="-5.15098691495443"/>
        <move id="9" angle="-5.15098691495443"/>
        <move id="10" angle="33.19302139481498"/>
        <move id="11" angle="33.19302139481498"/>
        <move id="12" angle="-7.568149100898772"/>
        <move id="13" angle="-7.568149100898772"/>
        <move id="14" angle="-118.82483309408755"/>
        <move id="15" angle="-118.82483309408755"/>
        <move id="16" angle="50.08321543520381"/>
        <move id="17" angle="50.08321543520381"/>
        <move id="18" angle="-7.746393457950958"/>
        <move id="19" angle="-7.746393457950958"/>
        <move id="20" angle="29.324738048312426"/>
        <move id="21" angle="29.324738048312426"/>
    </slot>
    <slot delta="0.07000896771802441">
        <move id="2" angle="-23.72466376966034"/>
        <move id="3" angle="-23.72466376966034"/>
        <move id="4" angle="40.20045951165116"/>
        <move id="5" angle="40.20045951165116"/>
        <move id="6" angle="25.320408661272282"/>
        <move id="7" angle="25.320408661272282"/>
        <move id="8" angle="-53.46449099355728"/>
        <move id="9" angle="-53.46449099355728"/>
        <move id="10" angle="37.166383481896304"/>
        <move id="11" angle="37.166383481896304"/>
        <move id="12" angle="-5.928794720593636"/>
        <move id="13" angle="-5.928794720593636"/>
        <move id="14" angle="107.74197121237954"/>
        <move id="15" angle="107.74197121237954"/>
        <move id="16" angle="17.52962161856258"/>
        <move id="17" angle="17.52962161856258"/>
        <move id="18" angle="119.8324933432257"/>
        <move id="19" angle="119.8324933432257"/>
        <move id="20" angle="0.3973797612243857"/>
        <move id="21" angle="0.3973797612243857"/>
    </slot>
</behavior>
