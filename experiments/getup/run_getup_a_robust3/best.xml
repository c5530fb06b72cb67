<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4964110450964643">
        <move id="lleg1" angle="-13.89800891714943"/>
        <move id="rleg1" angle="-13.89800891714943"/>
        <move id="lleg2" angle="10.98189035906314"/>
        <move id="rleg2" angle="-10.98189035906314"/>
        <move id="lleg3" angle="61.60415159138332"/>
        <move id="rleg3" angle="61.60415159138332"/>
        <move id="lleg4" angle="-4.006047538098533"/>
        <move id="rleg4" angle="-4.006047538098533"/>
        <move id="lleg5" angle="73.15217005933947"/>
        <move id="rleg5" angle="73.15217005933947"/>
        <move id="lleg6" angle="-29.988111761651716"/>
        <move id="rleg6" angle="29.988111761651716"/>
        <move id="larm1" angle="46.777023183722505"/>
        <move id="rarm1" angle="46.777023183722505"/>
        <move id="larm2" angle="90.77775428608565"/>
        <move id="rarm2" angle="-90.77775428608565"/>
        <move id="larm3" angle="10.183645814451934"/>
        <move id="rarm3" angle="-10.183645814451934"/>
        <move id="larm4" angle="-26.351726582358083"/>
        <move id="rarm4" angle="26.351726582358083"/>
    </slot>
    <slot delta="0.11761427794052734">
        <move id="lleg1" angle="-65.61994309329151"/>
        <move id="rleg1" angle="-65.61994309329151"/>
        <move id="lleg2" angle="44.876244384237125"/>
        <move id="rleg2" angle="-44.876244384237125"/>
        <move id="lleg3" angle="58.63222531740069"/>
        <move id="rleg3" angle="58.63222531740069"/>
        <move id="lleg4" angle="-24.27153558436415"/>
        <move id="rleg4" angle="-24.27153558436415"/>
        <move id="lleg5" angle="-11.299561602180681"/>
        <move id="rleg5" angle="-11.299561602180681"/>
        <move id="lleg6" angle="-10.493202550191663"/>
        <move id="rleg6" angle="10.493202550191663"/>
        <move id="larm1" angle="-15.827145901624595"/>
        <move id="rarm1" angle="-15.827145901624595"/>
        <move id="larm2" angle="45.14193172878616"/>
        <move id="rarm2" angle="-45.14193172878616"/>
        <move id="larm3" angle="-41.39390810507311"/>
        <move id="rarm3" angle="41.39390810507311"/>
        <move id="larm4" angle="-85.06720832757559"/>
        <move id="rarm4" angle="85.06720832757559"/>
    </slot>
    <slot delta="0.17305279910173266">
        <move id="lleg1" angle="-88.13464750464111"/>
        <move id="rleg1" angle="-88.13464750464111"/>
        <move id="lleg2" angle="44.99691243745218"/>
        <move id="rleg2" angle="-44.99691243745218"/>
        <move id="lleg3" angle="84.69871860127421"/>
        <move id="rleg3" angle="84.69871860127421"/>
        <move id="lleg4" angle="-129.22772558188365"/>
        <move id="rleg4" angle="-129.22772558188365"/>
        <move id="lleg5" angle="8.675247705513602"/>
        <move id="rleg5" angle="8.675247705513602"/>
        <move id="lleg6" angle="5.043648295683321"/>
        <move id="rleg6" angle="-5.043648295683321"/>
        <move id="larm1" angle="74.48163476297347"/>
        <move id="rarm1" angle="74.48163476297347"/>
        <move id="larm2" angle="5.541960033288674"/>
        <move id="rarm2" angle="-5.541960033288674"/>
        <move id="larm3" angle="-7.890129189552772"/>
        <move id="rarm3" angle="7.890129189552772"/>
        <move id="larm4" angle="-5.5190343379771285"/>
        <move id="rarm4" angle="5.5190343379771285"/>
    </slot>
    <slot delta="0.06339820984210091">
        <move id="lleg1" angle="-71.48270200728248"/>
        <move id="rleg1" angle="-71.48270200728248"/>
        <move id="lleg2" angle="42.058093219532694"/>
        <move id="rleg2" angle="-42.058093219532694"/>
        <move id="lleg3" angle="36.42270632155683"/>
        <move id="rleg3" angle="36.42270632155683"/>
        <move id="lleg4" angle="-77.5904913840312"/>
        <move id="rleg4" angle="-77.5904913840312"/>
        <move id="lleg5" angle="-27.376574654704818"/>
        <move id="rleg5" angle="-27.376574654704818"/>
        <move id="lleg6" angle="-42.26383608144686"/>
        <move id="rleg6" angle="42.26383608144686"/>
        <move id="larm1" angle="119.48043465420412"/>
        <move id="rarm1" angle="119.48043465420412"/>
        <move id="larm2" angle="56.64437000171007"/>
        <move id="rarm2" angle="-56.64437000171007"/>
        <move id="larm3" angle="107.32305612813762"/>
        <move id="rarm3" angle="-107.32305612813762"/>
        <move id="larm4" angle="-17.166241022101513"/>
        <move id="rarm4" angle="17.166241022101513"/>
    </slot>
    <slot delta="0.1754799200580418">
        <move id="lleg1" angle="-27.85538713892761"/>
        <move id="rleg1" angle="-27.85538713892761"/>
        <move id="lleg2" angle="10.769983453422416"/>
        <move id="rleg2" angle="-10.769983453422416"/>
        <move id="lleg3" angle="12.556545498102343"/>
        <move id="rleg3" angle="12.556545498102343"/>
        <move id="lleg4" angle="-20.68971691785802"/>
        <move id="rleg4" angle="-20.68971691785802"/>
        <move id="lleg5" angle="-2.0472980986434557"/>
        <move id="rleg5" angle="-2.0472980986434557"/>
        <move id="lleg6" angle="-41.562684001934"/>
        <move id="rleg6" angle="41.562684001934"/>
        <move id="larm1" angle="9.978987361084982"/>
        <move id="rarm1" angle="9.978987361084982"/>
        <move id="larm2" angle="56.403791351091634"/>
        <move id="rarm2" angle="-56.403791351091634"/>
        <move id="larm3" angle="1.4333284907983987"/>
        <move id="rarm3" angle="-1.4333284907983987"/>
        <move id="larm4" angle="-75.48820303611538"/>
        <move id="rarm4" angle="75.48820303611538"/>
    </slot>
</behavior>
