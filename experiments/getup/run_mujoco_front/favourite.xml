<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.2931326185534332">
        <move id="lleg1" angle="-7.960927190872553"/>
        <move id="rleg1" angle="-7.960927190872553"/>
        <move id="lleg2" angle="41.82084866376768"/>
        <move id="rleg2" angle="-41.82084866376768"/>
        <move id="lleg3" angle="-24.079627716581243"/>
        <move id="rleg3" angle="-24.079627716581243"/>
        <move id="lleg4" angle="-84.75561686377098"/>
        <move id="rleg4" angle="-84.75561686377098"/>
        <move id="lleg5" angle="-37.721451740174665"/>
        <move id="rleg5" angle="-37.721451740174665"/>
        <move id="lleg6" angle="13.299597415153862"/>
        <move id="rleg6" angle="-13.299597415153862"/>
        <move id="larm1" angle="-111.93221333468152"/>
        <move id="rarm1" angle="-111.93221333468152"/>
        <move id="larm2" angle="70.79276004245186"/>
        <move id="rarm2" angle="-70.79276004245186"/>
        <move id="larm3" angle="-104.61528238150059"/>
        <move id="rarm3" angle="104.61528238150059"/>
        <move id="larm4" angle="-53.04620492827213"/>
        <move id="rarm4" angle="53.04620492827213"/>
    </slot>
    <slot delta="0.34943264119189577">
        <move id="lleg1" angle="-2.8406279765969913"/>
        <move id="rleg1" angle="-2.8406279765969913"/>
        <move id="lleg2" angle="44.85245509412539"/>
        <move id="rleg2" angle="-44.85245509412539"/>
        <move id="lleg3" angle="-24.906734089668596"/>
        <move id="rleg3" angle="-24.906734089668596"/>
        <move id="lleg4" angle="-41.85994184882581"/>
        <move id="rleg4" angle="-41.85994184882581"/>
        <move id="lleg5" angle="-20.453114399439475"/>
        <move id="rleg5" angle="-20.453114399439475"/>
        <move id="lleg6" angle="-4.280690681654164"/>
        <move id="rleg6" angle="4.280690681654164"/>
        <move id="larm1" angle="-71.87784412100719"/>
        <move id="rarm1" angle="-71.87784412100719"/>
        <move id="larm2" angle="-0.999736637259883"/>
        <move id="rarm2" angle="0.999736637259883"/>
        <move id="larm3" angle="-84.94805452268818"/>
        <move id="rarm3" angle="84.94805452268818"/>
        <move id="larm4" angle="-41.7278977946648"/>
        <move id="rarm4" angle="41.7278977946648"/>
    </slot>
    <slot delta="0.48971394146828845">
        <move id="lleg1" angle="-2.994742835582784"/>
        <move id="rleg1" angle="-2.994742835582784"/>
        <move id="lleg2" angle="38.41869596208099"/>
        <move id="rleg2" angle="-38.41869596208099"/>
        <move id="lleg3" angle="-17.202428536031874"/>
        <move id="rleg3" angle="-17.202428536031874"/>
        <move id="lleg4" angle="-91.17088758963455"/>
        <move id="rleg4" angle="-91.17088758963455"/>
        <move id="lleg5" angle="20.500883038376983"/>
        <move id="rleg5" angle="20.500883038376983"/>
        <move id="lleg6" angle="-15.565629877466474"/>
        <move id="rleg6" angle="15.565629877466474"/>
        <move id="larm1" angle="-51.72100535169173"/>
        <move id="rarm1" angle="-51.72100535169173"/>
        <move id="larm2" angle="-0.1420796129731955"/>
        <move id="rarm2" angle="0.1420796129731955"/>
        <move id="larm3" angle="-29.484030782750878"/>
        <move id="rarm3" angle="29.484030782750878"/>
        <move id="larm4" angle="-14.987763056311707"/>
        <move id="rarm4" angle="14.987763056311707"/>
    </slot>
    <slot delta="0.4956862902624201">
        <move id="lleg1" angle="0.5269124280099504"/>
        <move id="rleg1" angle="0.5269124280099504"/>
        <move id="lleg2" angle="38.70139991667565"/>
        <move id="rleg2" angle="-38.70139991667565"/>
        <move id="lleg3" angle="-19.997597046742936"/>
        <move id="rleg3" angle="-19.997597046742936"/>
        <move id="lleg4" angle="-83.7170859827693"/>
        <move id="rleg4" angle="-83.7170859827693"/>
        <move id="lleg5" angle="-18.835045520099214"/>
        <move id="rleg5" angle="-18.835045520099214"/>
        <move id="lleg6" angle="8.574243634142135"/>
        <move id="rleg6" angle="-8.574243634142135"/>
        <move id="larm1" angle="-47.94008780679606"/>
        <move id="rarm1" angle="-47.94008780679606"/>
        <move id="larm2" angle="3.82164546004541"/>
        <move id="rarm2" angle="-3.82164546004541"/>
        <move id="larm3" angle="33.37850560667586"/>
        <move id="rarm3" angle="-33.37850560667586"/>
        <move id="larm4" angle="-22.38225788072191"/>
        <move id="rarm4" angle="22.38225788072191"/>
    </slot>
    <slot delta="0.49043839772431136">
        <move id="lleg1" angle="-0.24295381578909314"/>
        <move id="rleg1" angle="-0.24295381578909314"/>
        <move id="lleg2" angle="40.51272852345407"/>
        <move id="rleg2" angle="-40.51272852345407"/>
        <move id="lleg3" angle="-24.835586030586384"/>
        <move id="rleg3" angle="-24.835586030586384"/>
        <move id="lleg4" angle="-109.3611071964755"/>
        <move id="rleg4" angle="-109.3611071964755"/>
        <move id="lleg5" angle="-28.283378670849903"/>
        <move id="rleg5" angle="-28.283378670849903"/>
        <move id="lleg6" angle="-11.227880757890482"/>
        <move id="rleg6" angle="11.227880757890482"/>
        <move id="larm1" angle="-39.22576284500647"/>
        <move id="rarm1" angle="-39.22576284500647"/>
        <move id="larm2" angle="-0.926190371010337"/>
        <move id="rarm2" angle="0.926190371010337"/>
        <move id="larm3" angle="115.94615182164473"/>
        <move id="rarm3" angle="-115.94615182164473"/>
        <move id="larm4" angle="-3.3544779633660653"/>
        <move id="rarm4" angle="3.3544779633660653"/>
    </slot>
</behavior>
