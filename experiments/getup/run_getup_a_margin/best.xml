<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49379702905949463">
        <move id="lleg1" angle="-24.116634332250722"/>
        <move id="rleg1" angle="-24.116634332250722"/>
        <move id="lleg2" angle="8.661810507403477"/>
        <move id="rleg2" angle="-8.661810507403477"/>
        <move id="lleg3" angle="44.75620513840407"/>
        <move id="rleg3" angle="44.75620513840407"/>
        <move id="lleg4" angle="0.8133433835857034"/>
        <move id="rleg4" angle="0.8133433835857034"/>
        <move id="lleg5" angle="70.91781467887873"/>
        <move id="rleg5" angle="70.91781467887873"/>
        <move id="lleg6" angle="-27.047010703694212"/>
        <move id="rleg6" angle="27.047010703694212"/>
        <move id="larm1" angle="37.613172342761786"/>
        <move id="rarm1" angle="37.613172342761786"/>
        <move id="larm2" angle="85.28160671228119"/>
        <move id="rarm2" angle="-85.28160671228119"/>
        <move id="larm3" angle="27.235052174877474"/>
        <move id="rarm3" angle="-27.235052174877474"/>
        <move id="larm4" angle="-40.717349012825565"/>
        <move id="rarm4" angle="40.717349012825565"/>
    </slot>
    <slot delta="0.44885714582095854">
        <move id="lleg1" angle="-63.67638922628701"/>
        <move id="rleg1" angle="-63.67638922628701"/>
        <move id="lleg2" angle="38.83047820633172"/>
        <move id="rleg2" angle="-38.83047820633172"/>
        <move id="lleg3" angle="61.603234458041996"/>
        <move id="rleg3" angle="61.603234458041996"/>
        <move id="lleg4" angle="-26.848341775740764"/>
        <move id="rleg4" angle="-26.848341775740764"/>
        <move id="lleg5" angle="-0.46720711509154356"/>
        <move id="rleg5" angle="-0.46720711509154356"/>
        <move id="lleg6" angle="-3.1521453281712297"/>
        <move id="rleg6" angle="3.1521453281712297"/>
        <move id="larm1" angle="3.318681350008525"/>
        <move id="rarm1" angle="3.318681350008525"/>
        <move id="larm2" angle="27.70893057793301"/>
        <move id="rarm2" angle="-27.70893057793301"/>
        <move id="larm3" angle="-39.21779571934797"/>
        <move id="rarm3" angle="39.21779571934797"/>
        <move id="larm4" angle="-87.68493437428066"/>
        <move id="rarm4" angle="87.68493437428066"/>
    </slot>
    <slot delta="0.1506530072729365">
        <move id="lleg1" angle="-88.59559839537391"/>
        <move id="rleg1" angle="-88.59559839537391"/>
        <move id="lleg2" angle="41.78912452679846"/>
        <move id="rleg2" angle="-41.78912452679846"/>
        <move id="lleg3" angle="85.73521656135868"/>
        <move id="rleg3" angle="85.73521656135868"/>
        <move id="lleg4" angle="-127.41669089324027"/>
        <move id="rleg4" angle="-127.41669089324027"/>
        <move id="lleg5" angle="9.700057904810993"/>
        <move id="rleg5" angle="9.700057904810993"/>
        <move id="lleg6" angle="-5.467173143168399"/>
        <move id="rleg6" angle="5.467173143168399"/>
        <move id="larm1" angle="55.98902085356501"/>
        <move id="rarm1" angle="55.98902085356501"/>
        <move id="larm2" angle="1.9660896861896529"/>
        <move id="rarm2" angle="-1.9660896861896529"/>
        <move id="larm3" angle="-5.475132534698897"/>
        <move id="rarm3" angle="5.475132534698897"/>
        <move id="larm4" angle="-0.12477036264232666"/>
        <move id="rarm4" angle="0.12477036264232666"/>
    </slot>
    <slot delta="0.060092399091475686">
        <move id="lleg1" angle="-70.08459247736317"/>
        <move id="rleg1" angle="-70.08459247736317"/>
        <move id="lleg2" angle="44.99730255905732"/>
        <move id="rleg2" angle="-44.99730255905732"/>
        <move id="lleg3" angle="50.450473411306255"/>
        <move id="rleg3" angle="50.450473411306255"/>
        <move id="lleg4" angle="-95.29105225046415"/>
        <move id="rleg4" angle="-95.29105225046415"/>
        <move id="lleg5" angle="-17.82080249795377"/>
        <move id="rleg5" angle="-17.82080249795377"/>
        <move id="lleg6" angle="-44.760026928488806"/>
        <move id="rleg6" angle="44.760026928488806"/>
        <move id="larm1" angle="119.97869875209346"/>
        <move id="rarm1" angle="119.97869875209346"/>
        <move id="larm2" angle="64.38099994722923"/>
        <move id="rarm2" angle="-64.38099994722923"/>
        <move id="larm3" angle="91.02448682152587"/>
        <move id="rarm3" angle="-91.02448682152587"/>
        <move id="larm4" angle="-13.47760334457941"/>
        <move id="rarm4" angle="13.47760334457941"/>
    </slot>
    <slot delta="0.11910509106318834">
        <move id="lleg1" angle="-31.594899676930282"/>
        <move id="rleg1" angle="-31.594899676930282"/>
        <move id="lleg2" angle="21.67846809187782"/>
        <move id="rleg2" angle="-21.67846809187782"/>
        <move id="lleg3" angle="10.532222595479503"/>
        <move id="rleg3" angle="10.532222595479503"/>
        <move id="lleg4" angle="-34.92074653176916"/>
        <move id="rleg4" angle="-34.92074653176916"/>
        <move id="lleg5" angle="-4.2449162251168495"/>
        <move id="rleg5" angle="-4.2449162251168495"/>
        <move id="lleg6" angle="-44.65922632706722"/>
        <move id="rleg6" angle="44.65922632706722"/>
        <move id="larm1" angle="8.839696005076188"/>
        <move id="rarm1" angle="8.839696005076188"/>
        <move id="larm2" angle="52.96504923381795"/>
        <move id="rarm2" angle="-52.96504923381795"/>
        <move id="larm3" angle="21.945931107474642"/>
        <move id="rarm3" angle="-21.945931107474642"/>
        <move id="larm4" angle="-73.91944663915015"/>
        <move id="rarm4" angle="73.91944663915015"/>
    </slot>
</behavior>
