<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="349.72565116801536" sim.kd_legs="9.165419793087972" sim.kp_rest="250.5601587306702" sim.kd_rest="4.824599492506149" behaviour.profile="sinusoidal">
    <slot delta="0.06273139908180539">
        <move id="laj1" angle="68.37918015624824"/>
        <move id="laj2" angle="-70.09447141138821"/>
        <move id="laj3" angle="35.98968476199188"/>
        <move id="laj4" angle="-1.363088203845912"/>
        <move id="raj1" angle="68.37918015624824"/>
        <move id="raj2" angle="70.09447141138821"/>
        <move id="raj3" angle="35.98968476199188"/>
        <move id="raj4" angle="1.363088203845912"/>
        <move id="llj1" angle="-94.8674559052806"/>
        <move id="llj2" angle="-9.454437570736546"/>
        <move id="llj3" angle="40.848000125919114"/>
        <move id="llj4" angle="16.172020612855633"/>
        <move id="llj5" angle="-9.61437979246324"/>
        <move id="llj6" angle="-9.831666142448526"/>
        <move id="rlj1" angle="-94.8674559052806"/>
        <move id="rlj2" angle="9.454437570736546"/>
        <move id="rlj3" angle="-40.848000125919114"/>
        <move id="rlj4" angle="16.172020612855633"/>
        <move id="rlj5" angle="-9.61437979246324"/>
        <move id="rlj6" angle="9.831666142448526"/>
    </slot>
    <slot delta="0.06040596354137101">
        <move id="laj1" angle="54.00492512015914"/>
        <move id="laj2" angle="-67.40134412440469"/>
        <move id="laj3" angle="-9.644728879495538"/>
        <move id="laj4" angle="-16.224615129067004"/>
        <move id="raj1" angle="54.00492512015914"/>
        <move id="raj2" angle="67.40134412440469"/>
        <move id="raj3" angle="-9.644728879495538"/>
        <move id="raj4" angle="16.224615129067004"/>
        <move id="llj1" angle="-89.1550535135198"/>
        <move id="llj2" angle="8.849794678934508"/>
        <move id="llj3" angle="44.816633320842456"/>
        <move id="llj4" angle="2.778825994099995"/>
        <move id="llj5" angle="4.026428981040631"/>
        <move id="llj6" angle="-12.253450275334057"/>
        <move id="rlj1" angle="-89.1550535135198"/>
        <move id="rlj2" angle="-8.849794678934508"/>
        <move id="rlj3" angle="-44.816633320842456"/>
        <move id="rlj4" angle="2.778825994099995"/>
        <move id="rlj5" angle="4.026428981040631"/>
        <move id="rlj6" angle="12.253450275334057"/>
    </slot>
    <slot delta="0.060080137407402326">
        <move id="laj1" angle="44.343499203634366"/>
        <move id="laj2" angle="-84.91840773499831"/>
        <move id="laj3" angle="-36.36995881667869"/>
        <move id="laj4" angle="-21.72705762935561"/>
        <move id="raj1" angle="44.343499203634366"/>
        <move id="raj2" angle="84.91840773499831"/>
        <move id="raj3" angle="-36.36995881667869"/>
        <move id="raj4" angle="21.72705762935561"/>
        <move id="llj1" angle="-83.06126684218738"/>
        <move id="llj2" angle="26.041226135652565"/>
        <move id="llj3" angle="-26.958178968107937"/>
        <move id="llj4" angle="120.74791968241814"/>
        <move id="llj5" angle="-32.539603539416525"/>
        <move id="llj6" angle="-2.879329550430434"/>
        <move id="rlj1" angle="-83.06126684218738"/>
        <move id="rlj2" angle="-26.041226135652565"/>
        <move id="rlj3" angle="26.958178968107937"/>
        <move id="rlj4" angle="120.74791968241814"/>
        <move id="rlj5" angle="-32.539603539416525"/>
        <move id="rlj6" angle="2.879329550430434"/>
    </slot>
    <slot delta="0.0642405468148521">
        <move id="laj1" angle="69.89325632290972"/>
        <move id="laj2" angle="-90.86231226798697"/>
        <move id="laj3" angle="-27.64082615635631"/>
        <move id="laj4" angle="-1.121005810608807"/>
        <move id="raj1" angle="69.89325632290972"/>
        <move id="raj2" angle="90.86231226798697"/>
        <move id="raj3" angle="-27.64082615635631"/>
        <move id="raj4" angle="1.121005810608807"/>
        <move id="llj1" angle="2.632768154435311"/>
        <move id="llj2" angle="-7.680555428415975"/>
        <move id="llj3" angle="-15.26326897887336"/>
        <move id="llj4" angle="82.2334190393518"/>
        <move id="llj5" angle="-0.24661386677693287"/>
        <move id="llj6" angle="-17.555984304796546"/>
        <move id="rlj1" angle="2.632768154435311"/>
        <move id="rlj2" angle="7.680555428415975"/>
        <move id="rlj3" angle="15.26326897887336"/>
        <move id="rlj4" angle="82.2334190393518"/>
        <move id="rlj5" angle="-0.24661386677693287"/>
        <move id="rlj6" angle="17.555984304796546"/>
    </slot>
    <slot delta="0.16106381089713212">
        <move id="laj1" angle="67.3165988182661"/>
        <move id="laj2" angle="-89.59990676123073"/>
        <move id="laj3" angle="44.98888182013965"/>
        <move id="laj4" angle="-0.004458710791631404"/>
        <move id="raj1" angle="67.3165988182661"/>
        <move id="raj2" angle="89.59990676123073"/>
        <move id="raj3" angle="44.98888182013965"/>
        <move id="raj4" angle="0.004458710791631404"/>
        <move id="llj1" angle="-24.717772420257376"/>
        <move id="llj2" angle="14.621452640456393"/>
        <move id="llj3" angle="29.67069797609186"/>
        <move id="llj4" angle="133.65787199738176"/>
        <move id="llj5" angle="-48.173288256546286"/>
        <move id="llj6" angle="22.44813138099542"/>
        <move id="rlj1" angle="-24.717772420257376"/>
        <move id="rlj2" angle="-14.621452640456393"/>
        <move id="rlj3" angle="-29.67069797609186"/>
        <move id="rlj4" angle="133.65787199738176"/>
        <move id="rlj5" angle="-48.173288256546286"/>
        <move id="rlj6" angle="-22.44813138099542"/>
    </slot>
    <slot delta="0.08529325574771857">
        <move id="laj1" angle="-139.78688807651235"/>
        <move id="laj2" angle="-60.84065042095762"/>
        <move id="laj3" angle="-22.20485952502756"/>
        <move id="laj4" angle="-23.08685555385953"/>
        <move id="raj1" angle="-139.78688807651235"/>
        <move id="raj2" angle="60.84065042095762"/>
        <move id="raj3" angle="-22.20485952502756"/>
        <move id="raj4" angle="23.08685555385953"/>
        <move id="llj1" angle="-99.25994197799048"/>
        <move id="llj2" angle="2.8470002340852574"/>
        <move id="llj3" angle="-20.40844150336876"/>
        <move id="llj4" angle="132.28979054543447"/>
        <move id="llj5" angle="-48.727797768509376"/>
        <move id="llj6" angle="-21.115332911520053"/>
        <move id="rlj1" angle="-99.25994197799048"/>
        <move id="rlj2" angle="-2.8470002340852574"/>
        <move id="rlj3" angle="20.40844150336876"/>
        <move id="rlj4" angle="132.28979054543447"/>
        <move id="rlj5" angle="-48.727797768509376"/>
        <move id="rlj6" angle="21.115332911520053"/>
    </slot>
    <slot delta="0.06857629479616226">
        <move id="laj1" angle="-84.12349170383573"/>
        <move id="laj2" angle="-82.0243277149549"/>
        <move id="laj3" angle="-5.931473665137915"/>
        <move id="laj4" angle="-11.7243883761466"/>
        <move id="raj1" angle="-84.12349170383573"/>
        <move id="raj2" angle="82.0243277149549"/>
        <move id="raj3" angle="-5.931473665137915"/>
        <move id="raj4" angle="11.7243883761466"/>
        <move id="llj1" angle="-96.42468083563324"/>
        <move id="llj2" angle="14.65830869945415"/>
        <move id="llj3" angle="13.159338965000288"/>
        <move id="llj4" angle="100.34628886801501"/>
        <move id="llj5" angle="-27.09756743293072"/>
        <move id="llj6" angle="-10.297587156417167"/>
        <move id="rlj1" angle="-96.42468083563324"/>
        <move id="rlj2" angle="-14.65830869945415"/>
        <move id="rlj3" angle="-13.159338965000288"/>
        <move id="rlj4" angle="100.34628886801501"/>
        <move id="rlj5" angle="-27.09756743293072"/>
        <move id="rlj6" angle="10.297587156417167"/>
    </slot>
    <slot delta="0.2129292151059322">
        <move id="laj1" angle="3.664932894507885"/>
        <move id="laj2" angle="-58.021773334589724"/>
        <move id="laj3" angle="26.79153556209593"/>
        <move id="laj4" angle="-11.070106326977609"/>
        <move id="raj1" angle="3.664932894507885"/>
        <move id="raj2" angle="58.021773334589724"/>
        <move id="raj3" angle="26.79153556209593"/>
        <move id="raj4" angle="11.070106326977609"/>
        <move id="llj1" angle="-30.509499728493445"/>
        <move id="llj2" angle="7.593455771824733"/>
        <move id="llj3" angle="20.378938953170916"/>
        <move id="llj4" angle="25.125164267170547"/>
        <move id="llj5" angle="-9.561507878757126"/>
        <move id="llj6" angle="0.9719533631194643"/>
        <move id="rlj1" angle="-30.509499728493445"/>
        <move id="rlj2" angle="-7.593455771824733"/>
        <move id="rlj3" angle="-20.378938953170916"/>
        <move id="rlj4" angle="25.125164267170547"/>
        <move id="rlj5" angle="-9.561507878757126"/>
        <move id="rlj6" angle="-0.9719533631194643"/>
    </slot>
</behavior>
