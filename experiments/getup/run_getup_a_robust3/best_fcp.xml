<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4964110450964643">
        <move id="2" angle="-13.89800891714943"/>
        <move id="3" angle="-13.89800891714943"/>
        <move id="4" angle="10.98189035906314"/>
        <move id="5" angle="10.98189035906314"/>
        <move id="6" angle="61.60415159138332"/>
        <move id="7" angle="61.60415159138332"/>
        <move id="8" angle="-4.006047538098533"/>
        <move id="9" angle="-4.006047538098533"/>
        <move id="10" angle="73.15217005933947"/>
        <move id="11" angle="73.15217005933947"/>
        <move id="12" angle="-29.988111761651716"/>
        <move id="13" angle="-29.988111761651716"/>
        <move id="14" angle="46.777023183722505"/>
        <move id="15" angle="46.777023183722505"/>
        <move id="16" angle="90.77775428608565"/>
        <move id="17" angle="90.77775428608565"/>
        <move id="18" angle="-10.183645814451934"/>
        <move id="19" angle="-10.183645814451934"/>
        <move id="20" angle="26.351726582358083"/>
        <move id="21" angle="26.351726582358083"/>
    </slot>
    <slot delta="0.11761427794052734">
        <move id="2" angle="-65.61994309329151"/>
        <move id="3" angle="-65.61994309329151"/>
        <move id="4" angle="44.876244384237125"/>
        <move id="5" angle="44.876244384237125"/>
        <move id="6" angle="58.63222531740069"/>
        <move id="7" angle="58.63222531740069"/>
        <move id="8" angle="-24.27153558436415"/>
        <move id="9" angle="-24.27153558436415"/>
        <move id="10" angle="-11.299561602180681"/>
        <move id="11" angle="-11.299561602180681"/>
        <move id="12" angle="-10.493202550191663"/>
        <move id="13" angle="-10.493202550191663"/>
        <move id="14" angle="-15.827145901624595"/>
        <move id="15" angle="-15.827145901624595"/>
        <move id="16" angle="45.14193172878616"/>
        <move id="17" angle="45.14193172878616"/>
        <move id="18" angle="41.39390810507311"/>
        <move id="19" angle="41.39390810507311"/>
        <move id="20" angle="85.06720832757559"/>
        <move id="21" angle="85.06720832757559"/>
    </slot>
    <slot delta="0.17305279910173266">
        <move id="2" angle="-88.13464750464111"/>
        <move id="3" angle="-88.13464750464111"/>
        <move id="4" angle="44.99691243745218"/>
        <move id="5" angle="44.99691243745218"/>
        <move id="6" angle="84.69871860127421"/>
        <move id="7" angle="84.69871860127421"/>
        <move id="8" angle="-129.22772558188365"/>
        <move id="9" angle="-129.22772558188365"/>
        <move id="10" angle="8.675247705513602"/>
        <move id="11" angle="8.675247705513602"/>
        <move id="12" angle="5.043648295683321"/>
        <move id="13" angle="5.043648295683321"/>
        <move id="14" angle="74.48163476297347"/>
        <move id="15" angle="74.48163476297347"/>
        <move id="16" angle="5.541960033288674"/>
        <move id="17" angle="5.541960033288674"/>
        <move id="18" angle="7.890129189552772"/>
        <move id="19" angle="7.890129189552772"/>
        <move id="20" angle="5.5190343379771285"/>
        <move id="21" angle="5.5190343379771285"/>
    </slot>
    <slot delta="0.06339820984210091">
        <move id="2" angle="-71.48270200728248"/>
        <move id="3" angle="-71.48270200728248"/>
        <move id="4" angle="42.058093219532694"/>
        <move id="5" angle="42.058093219532694"/>
        <move id="6" angle="36.42270632155683"/>
        <move id="7" angle="36.42270632155683"/>
        <move id="8" angle="-77.5904913840312"/>
        <move id="9" angle="-77.5904913840312"/>
        <move id="10" angle="-27.376574654704818"/>
        <move id="11" angle="-27.376574654704818"/>
        <move id="12" angle="-42.26383608144686"/>
        <move id="13" angle="-42.26383608144686"/>
        <move id="14" angle="119.48043465420412"/>
        <move id="15" angle="119.48043465420412"/>
        <move id="16" angle="56.64437000171007"/>
        <move id="17" angle="56.64437000171007"/>
        <move id="18" angle="-107.32305612813762"/>
        <move id="19" angle="-107.32305612813762"/>
        <move id="20" angle="17.166241022101513"/>
        <move id="21" angle="17.166241022101513"/>
    </slot>
    <slot delta="0.1754799200580418">
        <move id="2" angle="-27.85538713892761"/>
        <move id="3" angle="-27.85538713892761"/>
        <move id="4" angle="10.769983453422416"/>
        <move id="5" angle="10.769983453422416"/>
        <move id="6" angle="12.556545498102343"/>
        <move id="7" angle="12.556545498102343"/>
        <move id="8" angle="-20.68971691785802"/>
        <move id="9" angle="-20.68971691785802"/>
        <move id="10" angle="-2.0472980986434557"/>
        <move id="11" angle="-2.0472980986434557"/>
        <move id="12" angle="-41.562684001934"/>
        <move id="13" angle="-41.562684001934"/>
        <move id="14" angle="9.978987361084982"/>
        <move id="15" angle="9.978987361084982"/>
        <move id="16" angle="56.403791351091634"/>
        <move id="17" angle="56.403791351091634"/>
        <move id="18" angle="-1.4333284907983987"/>
        <move id="19" angle="-1.4333284907983987"/>
        <move id="20" angle="75.48820303611538"/>
        <move id="21" angle="75.48820303611538"/>
    </slot>
</behavior>
