<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.2931326185534332">
        <move id="2" angle="-7.960927190872553"/>
        <move id="3" angle="-7.960927190872553"/>
        <move id="4" angle="41.82084866376768"/>
        <move id="5" angle="41.82084866376768"/>
        <move id="6" angle="-24.079627716581243"/>
        <move id="7" angle="-24.079627716581243"/>
        <move id="8" angle="-84.75561686377098"/>
        <move id="9" angle="-84.75561686377098"/>
        <move id="10" angle="-37.721451740174665"/>
        <move id="11" angle="-37.721451740174665"/>
        <move id="12" angle="13.299597415153862"/>
        <move id="13" angle="13.299597415153862"/>
        <move id="14" angle="-111.93221333468152"/>
        <move id="15" angle="-111.93221333468152"/>
        <move id="16" angle="70.79276004245186"/>
        <move id="17" angle="70.79276004245186"/>
        <move id="18" angle="104.61528238150059"/>
        <move id="19" angle="104.61528238150059"/>
        <move id="20" angle="53.04620492827213"/>
        <move id="21" angle="53.04620492827213"/>
    </slot>
    <slot delta="0.34943264119189577">
        <move id="2" angle="-2.8406279765969913"/>
        <move id="3" angle="-2.8406279765969913"/>
        <move id="4" angle="44.85245509412539"/>
        <move id="5" angle="44.85245509412539"/>
        <move id="6" angle="-24.906734089668596"/>
        <move id="7" angle="-24.906734089668596"/>
        <move id="8" angle="-41.85994184882581"/>
        <move id="9" angle="-41.85994184882581"/>
        <move id="10" angle="-20.453114399439475"/>
        <move id="11" angle="-20.453114399439475"/>
        <move id="12" angle="-4.280690681654164"/>
        <move id="13" angle="-4.280690681654164"/>
        <move id="14" angle="-71.87784412100719"/>
        <move id="15" angle="-71.87784412100719"/>
        <move id="16" angle="-0.999736637259883"/>
        <move id="17" angle="-0.999736637259883"/>
        <move id="18" angle="84.94805452268818"/>
        <move id="19" angle="84.94805452268818"/>
        <move id="20" angle="41.7278977946648"/>
        <move id="21" angle="41.7278977946648"/>
    </slot>
    <slot delta="0.48971394146828845">
        <move id="2" angle="-2.994742835582784"/>
        <move id="3" angle="-2.994742835582784"/>
        <move id="4" angle="38.41869596208099"/>
        <move id="5" angle="38.41869596208099"/>
        <move id="6" angle="-17.202428536031874"/>
        <move id="7" angle="-17.202428536031874"/>
        <move id="8" angle="-91.17088758963455"/>
        <move id="9" angle="-91.17088758963455"/>
        <move id="10" angle="20.500883038376983"/>
        <move id="11" angle="20.500883038376983"/>
        <move id="12" angle="-15.565629877466474"/>
        <move id="13" angle="-15.565629877466474"/>
        <move id="14" angle="-51.72100535169173"/>
        <move id="15" angle="-51.72100535169173"/>
        <move id="16" angle="-0.1420796129731955"/>
        <move id="17" angle="-0.1420796129731955"/>
        <move id="18" angle="29.484030782750878"/>
        <move id="19" angle="29.484030782750878"/>
        <move id="20" angle="14.987763056311707"/>
        <move id="21" angle="14.987763056311707"/>
    </slot>
    <slot delta="0.4956862902624201">
        <move id="2" angle="0.5269124280099504"/>
        <move id="3" angle="0.5269124280099504"/>
        <move id="4" angle="38.70139991667565"/>
        <move id="5" angle="38.70139991667565"/>
        <move id="6" angle="-19.997597046742936"/>
        <move id="7" angle="-19.997597046742936"/>
        <move id="8" angle="-83.7170859827693"/>
        <move id="9" angle="-83.7170859827693"/>
        <move id="10" angle="-18.835045520099214"/>
        <move id="11" angle="-18.835045520099214"/>
        <move id="12" angle="8.574243634142135"/>
        <move id="13" angle="8.574243634142135"/>
        <move id="14" angle="-47.94008780679606"/>
        <move id="15" angle="-47.94008780679606"/>
        <move id="16" angle="3.82164546004541"/>
        <move id="17" angle="3.82164546004541"/>
        <move id="18" angle="-33.37850560667586"/>
        <move id="19" angle="-33.37850560667586"/>
        <move id="20" angle="22.38225788072191"/>
        <move id="21" angle="22.38225788072191"/>
    </slot>
    <slot delta="0.49043839772431136">
        <move id="2" angle="-0.24295381578909314"/>
        <move id="3" angle="-0.24295381578909314"/>
        <move id="4" angle="40.51272852345407"/>
        <move id="5" angle="40.51272852345407"/>
        <move id="6" angle="-24.835586030586384"/>
        <move id="7" angle="-24.835586030586384"/>
        <move id="8" angle="-109.3611071964755"/>
        <move id="9" angle="-109.3611071964755"/>
        <move id="10" angle="-28.283378670849903"/>
        <move id="11" angle="-28.283378670849903"/>
        <move id="12" angle="-11.227880757890482"/>
        <move id="13" angle="-11.227880757890482"/>
        <move id="14" angle="-39.22576284500647"/>
        <move id="15" angle="-39.22576284500647"/>
        <move id="16" angle="-0.926190371010337"/>
        <move id="17" angle="-0.926190371010337"/>
        <move id="18" angle="-115.94615182164473"/>
        <move id="19" angle="-115.94615182164473"/>
        <move id="20" angle="3.3544779633660653"/>
        <move id="21" angle="3.3544779633660653"/>
    </slot>
</behavior>
