<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.4908435735652682">
        <move id="lleg1" angle="-21.542831400847895"/>
        <move id="rleg1" angle="-21.542831400847895"/>
        <move id="lleg2" angle="18.27553918728867"/>
        <move id="rleg2" angle="-18.27553918728867"/>
        <move id="lleg3" angle="61.62862285177056"/>
        <move id="rleg3" angle="61.62862285177056"/>
        <move id="lleg4" angle="0.860854063121355"/>
        <move id="rleg4" angle="0.860854063121355"/>
        <move id="lleg5" angle="49.78497766440615"/>
        <move id="rleg5" angle="49.78497766440615"/>
        <move id="lleg6" angle="-15.546220494569667"/>
        <move id="rleg6" angle="15.546220494569667"/>
        <move id="larm1" angle="97.32389528852698"/>
        <move id="rarm1" angle="97.32389528852698"/>
        <move id="larm2" angle="51.3282811481626"/>
        <move id="rarm2" angle="-51.3282811481626"/>
        <move id="larm3" angle="43.82380997088751"/>
        <move id="rarm3" angle="-43.82380997088751"/>
        <move id="larm4" angle="-89.75529323421414"/>
        <move id="rarm4" angle="89.75529323421414"/>
    </slot>
    <slot delta="0.15143806698324824">
        <move id="lleg1" angle="-83.51644278678465"/>
        <move id="rleg1" angle="-83.51644278678465"/>
        <move id="lleg2" angle="36.66183783479161"/>
        <move id="rleg2" angle="-36.66183783479161"/>
        <move id="lleg3" angle="51.63760398967324"/>
        <move id="rleg3" angle="51.63760398967324"/>
        <move id="lleg4" angle="-0.09799680730378313"/>
        <move id="rleg4" angle="-0.09799680730378313"/>
        <move id="lleg5" angle="-0.48250335893806096"/>
        <move id="rleg5" angle="-0.48250335893806096"/>
        <move id="lleg6" angle="-0.15269740290507272"/>
        <move id="rleg6" angle="0.15269740290507272"/>
        <move id="larm1" angle="-19.691544735821804"/>
        <move id="rarm1" angle="-19.691544735821804"/>
        <move id="larm2" angle="34.26169692542232"/>
        <move id="rarm2" angle="-34.26169692542232"/>
        <move id="larm3" angle="22.01051341488978"/>
        <move id="rarm3" angle="-22.01051341488978"/>
        <move id="larm4" angle="-60.095326554841925"/>
        <move id="rarm4" angle="60.095326554841925"/>
    </slot>
    <slot delta="0.09572221350976425">
        <move id="lleg1" angle="-82.38055529455222"/>
        <move id="rleg1" angle="-82.38055529455222"/>
        <move id="lleg2" angle="31.087677295400503"/>
        <move id="rleg2" angle="-31.087677295400503"/>
        <move id="lleg3" angle="62.5797092586765"/>
        <move id="rleg3" angle="62.5797092586765"/>
        <move id="lleg4" angle="-102.01052944043508"/>
        <move id="rleg4" angle="-102.01052944043508"/>
        <move id="lleg5" angle="-27.796823045030422"/>
        <move id="rleg5" angle="-27.796823045030422"/>
        <move id="lleg6" angle="8.403318725927022"/>
        <move id="rleg6" angle="-8.403318725927022"/>
        <move id="larm1" angle="29.805158422248546"/>
        <move id="rarm1" angle="29.805158422248546"/>
        <move id="larm2" angle="17.71419889650974"/>
        <move id="rarm2" angle="-17.71419889650974"/>
        <move id="larm3" angle="-6.024783594552691"/>
        <move id="rarm3" angle="6.024783594552691"/>
        <move id="larm4" angle="-40.395068419479806"/>
        <move id="rarm4" angle="40.395068419479806"/>
    </slot>
    <slot delta="0.32318537987765344">
        <move id="lleg1" angle="-78.1649297670618"/>
        <move id="rleg1" angle="-78.1649297670618"/>
        <move id="lleg2" angle="37.39373701077152"/>
        <move id="rleg2" angle="-37.39373701077152"/>
        <move id="lleg3" angle="44.76758034025417"/>
        <move id="rleg3" angle="44.76758034025417"/>
        <move id="lleg4" angle="-55.571165801833715"/>
        <move id="rleg4" angle="-55.571165801833715"/>
        <move id="lleg5" angle="-28.259607006542993"/>
        <move id="rleg5" angle="-28.259607006542993"/>
        <move id="lleg6" angle="-15.779793187946641"/>
        <move id="rleg6" angle="15.779793187946641"/>
        <move id="larm1" angle="106.83489129787067"/>
        <move id="rarm1" angle="106.83489129787067"/>
        <move id="larm2" angle="32.67078783372915"/>
        <move id="rarm2" angle="-32.67078783372915"/>
        <move id="larm3" angle="34.26620147107129"/>
        <move id="rarm3" angle="-34.26620147107129"/>
        <move id="larm4" angle="-54.27232897454174"/>
        <move id="rarm4" angle="54.27232897454174"/>
    </slot>
    <slot delta="0.23550521655176354">
        <move id="lleg1" angle="-1.6005041244026685"/>
        <move id="rleg1" angle="-1.6005041244026685"/>
        <move id="lleg2" angle="18.171124976780405"/>
        <move id="rleg2" angle="-18.171124976780405"/>
        <move id="lleg3" angle="25.90518151627824"/>
        <move id="rleg3" angle="25.90518151627824"/>
        <move id="lleg4" angle="-61.28646065683682"/>
        <move id="rleg4" angle="-61.28646065683682"/>
        <move id="lleg5" angle="25.73128756084405"/>
        <move id="rleg5" angle="25.73128756084405"/>
        <move id="lleg6" angle="-23.31448914520007"/>
        <move id="rleg6" angle="23.31448914520007"/>
        <move id="larm1" angle="-6.811962250512732"/>
        <move id="rarm1" angle="-6.811962250512732"/>
        <move id="larm2" angle="62.051450329714"/>
        <move id="rarm2" angle="-62.051450329714"/>
        <move id="larm3" angle="76.71350827493313"/>
        <move id="rarm3" angle="-76.71350827493313"/>
        <move id="larm4" angle="-48.62607590917237"/>
        <move id="rarm4" angle="48.62607590917237"/>
    </slot>
</behavior>
