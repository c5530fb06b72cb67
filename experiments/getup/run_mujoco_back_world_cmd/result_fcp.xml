<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.4908435735652682">
        <move id="2" angle="-21.542831400847895"/>
        <move id="3" angle="-21.542831400847895"/>
        <move id="4" angle="18.27553918728867"/>
        <move id="5" angle="18.27553918728867"/>
        <move id="6" angle="61.62862285177056"/>
        <move id="7" angle="61.62862285177056"/>
        <move id="8" angle="0.860854063121355"/>
        <move id="9" angle="0.860854063121355"/>
        <move id="10" angle="49.78497766440615"/>
        <move id="11" angle="49.78497766440615"/>
        <move id="12" angle="-15.546220494569667"/>
        <move id="13" angle="-15.546220494569667"/>
        <move id="14" angle="97.32389528852698"/>
        <move id="15" angle="97.32389528852698"/>
        <move id="16" angle="51.3282811481626"/>
        <move id="17" angle="51.3282811481626"/>
        <move id="18" angle="-43.82380997088751"/>
        <move id="19" angle="-43.82380997088751"/>
        <move id="20" angle="89.75529323421414"/>
        <move id="21" angle="89.75529323421414"/>
    </slot>
    <slot delta="0.15143806698324824">
        <move id="2" angle="-83.51644278678465"/>
        <move id="3" angle="-83.51644278678465"/>
        <move id="4" angle="36.66183783479161"/>
        <move id="5" angle="36.66183783479161"/>
        <move id="6" angle="51.63760398967324"/>
        <move id="7" angle="51.63760398967324"/>
        <move id="8" angle="-0.09799680730378313"/>
        <move id="9" angle="-0.09799680730378313"/>
        <move id="10" angle="-0.48250335893806096"/>
        <move id="11" angle="-0.48250335893806096"/>
        <move id="12" angle="-0.15269740290507272"/>
        <move id="13" angle="-0.15269740290507272"/>
        <move id="14" angle="-19.691544735821804"/>
        <move id="15" angle="-19.691544735821804"/>
        <move id="16" angle="34.26169692542232"/>
        <move id="17" angle="34.26169692542232"/>
        <move id="18" angle="-22.01051341488978"/>
        <move id="19" angle="-22.01051341488978"/>
        <move id="20" angle="60.095326554841925"/>
        <move id="21" angle="60.095326554841925"/>
    </slot>
    <slot delta="0.09572221350976425">
        <move id="2" angle="-82.38055529455222"/>
        <move id="3" angle="-82.38055529455222"/>
        <move id="4" angle="31.087677295400503"/>
        <move id="5" angle="31.087677295400503"/>
        <move id="6" angle="62.5797092586765"/>
        <move id="7" angle="62.5797092586765"/>
        <move id="8" angle="-102.01052944043508"/>
        <move id="9" angle="-102.01052944043508"/>
        <move id="10" angle="-27.796823045030422"/>
        <move id="11" angle="-27.796823045030422"/>
        <move id="12" angle="8.403318725927022"/>
        <move id="13" angle="8.403318725927022"/>
        <move id="14" angle="29.805158422248546"/>
        <move id="15" angle="29.805158422248546"/>
        <move id="16" angle="17.71419889650974"/>
        <move id="17" angle="17.71419889650974"/>
        <move id="18" angle="6.024783594552691"/>
        <move id="19" angle="6.024783594552691"/>
        <move id="20" angle="40.395068419479806"/>
        <move id="21" angle="40.395068419479806"/>
    </slot>
    <slot delta="0.32318537987765344">
        <move id="2" angle="-78.1649297670618"/>
        <move id="3" angle="-78.1649297670618"/>
        <move id="4" angle="37.39373701077152"/>
        <move id="5" angle="37.39373701077152"/>
        <move id="6" angle="44.76758034025417"/>
        <move id="7" angle="44.76758034025417"/>
        <move id="8" angle="-55.571165801833715"/>
        <move id="9" angle="-55.571165801833715"/>
        <move id="10" angle="-28.259607006542993"/>
        <move id="11" angle="-28.259607006542993"/>
        <move id="12" angle="-15.779793187946641"/>
        <move id="13" angle="-15.779793187946641"/>
        <move id="14" angle="106.83489129787067"/>
        <move id="15" angle="106.83489129787067"/>
        <move id="16" angle="32.67078783372915"/>
        <move id="17" angle="32.67078783372915"/>
        <move id="18" angle="-34.26620147107129"/>
        <move id="19" angle="-34.26620147107129"/>
        <move id="20" angle="54.27232897454174"/>
        <move id="21" angle="54.27232897454174"/>
    </slot>
    <slot delta="0.23550521655176354">
        <move id="2" angle="-1.6005041244026685"/>
        <move id="3" angle="-1.6005041244026685"/>
        <move id="4" angle="18.171124976780405"/>
        <move id="5" angle="18.171124976780405"/>
        <move id="6" angle="25.90518151627824"/>
        <move id="7" angle="25.90518151627824"/>
        <move id="8" angle="-61.28646065683682"/>
        <move id="9" angle="-61.28646065683682"/>
        <move id="10" angle="25.73128756084405"/>
        <move id="11" angle="25.73128756084405"/>
        <move id="12" angle="-23.31448914520007"/>
        <move id="13" angle="-23.31448914520007"/>
        <move id="14" angle="-6.811962250512732"/>
        <move id="15" angle="-6.811962250512732"/>
        <move id="16" angle="62.051450329714"/>
        <move id="17" angle="62.051450329714"/>
        <move id="18" angle="-76.71350827493313"/>
        <move id="19" angle="-76.71350827493313"/>
        <move id="20" angle="48.62607590917237"/>
        <move id="21" angle="48.62607590917237"/>
    </slot>
</behavior>
