<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.3715682873900537">
        <move id="2" angle="-16.97592570385128"/>
        <move id="3" angle="-16.97592570385128"/>
        <move id="4" angle="15.0877313850537"/>
        <move id="5" angle="15.0877313850537"/>
        <move id="6" angle="64.2492451193604"/>
        <move id="7" angle="64.2492451193604"/>
        <move id="8" angle="-5.1066049876535935"/>
        <move id="9" angle="-5.1066049876535935"/>
        <move id="10" angle="39.63048289681676"/>
        <move id="11" angle="39.63048289681676"/>
        <move id="12" angle="-5.112380265686504"/>
        <move id="13" angle="-5.112380265686504"/>
        <move id="14" angle="108.23064674884097"/>
        <move id="15" angle="108.23064674884097"/>
        <move id="16" angle="17.351469678269435"/>
        <move id="17" angle="17.351469678269435"/>
        <move id="18" angle="-68.49982315777159"/>
        <move id="19" angle="-68.49982315777159"/>
        <move id="20" angle="84.72891761107465"/>
        <move id="21" angle="84.72891761107465"/>
    </slot>
    <slot delta="0.12564870977727294">
        <move id="2" angle="-86.07917271870734"/>
        <move id="3" angle="-86.07917271870734"/>
        <move id="4" angle="17.30987255258806"/>
        <move id="5" angle="17.30987255258806"/>
        <move id="6" angle="55.18442004892798"/>
        <move id="7" angle="55.18442004892798"/>
        <move id="8" angle="-11.371136121771046"/>
        <move id="9" angle="-11.371136121771046"/>
        <move id="10" angle="1.2833988791150546"/>
        <move id="11" angle="1.2833988791150546"/>
        <move id="12" angle="-14.677811757411508"/>
        <move id="13" angle="-14.677811757411508"/>
        <move id="14" angle="-41.13784754096248"/>
        <move id="15" angle="-41.13784754096248"/>
        <move id="16" angle="53.3062781294385"/>
        <move id="17" angle="53.3062781294385"/>
        <move id="18" angle="-15.319403135317401"/>
        <move id="19" angle="-15.319403135317401"/>
        <move id="20" angle="58.64858880539796"/>
        <move id="21" angle="58.64858880539796"/>
    </slot>
    <slot delta="0.16585024151339628">
        <move id="2" angle="-86.27522601768663"/>
        <move id="3" angle="-86.27522601768663"/>
        <move id="4" angle="21.887030797780223"/>
        <move id="5" angle="21.887030797780223"/>
        <move id="6" angle="73.55440923636145"/>
        <move id="7" angle="73.55440923636145"/>
        <move id="8" angle="-129.5969650087686"/>
        <move id="9" angle="-129.5969650087686"/>
        <move id="10" angle="-40.972524535958115"/>
        <move id="11" angle="-40.972524535958115"/>
        <move id="12" angle="14.601645727554793"/>
        <move id="13" angle="14.601645727554793"/>
        <move id="14" angle="69.32945475678268"/>
        <move id="15" angle="69.32945475678268"/>
        <move id="16" angle="11.651492933202151"/>
        <move id="17" angle="11.651492933202151"/>
        <move id="18" angle="-14.945531154242975"/>
        <move id="19" angle="-14.945531154242975"/>
        <move id="20" angle="65.76060620958421"/>
        <move id="21" angle="65.76060620958421"/>
    </slot>
    <slot delta="0.06096121085139556">
        <move id="2" angle="-75.7720847107099"/>
        <move id="3" angle="-75.7720847107099"/>
        <move id="4" angle="25.50652971581128"/>
        <move id="5" angle="25.50652971581128"/>
        <move id="6" angle="43.52938038688386"/>
        <move id="7" angle="43.52938038688386"/>
        <move id="8" angle="-41.217536766442194"/>
        <move id="9" angle="-41.217536766442194"/>
        <move id="10" angle="-34.10304908688096"/>
        <move id="11" angle="-34.10304908688096"/>
        <move id="12" angle="-9.269855254253084"/>
        <move id="13" angle="-9.269855254253084"/>
        <move id="14" angle="119.81462536910892"/>
        <move id="15" angle="119.81462536910892"/>
        <move id="16" angle="29.952277001374792"/>
        <move id="17" angle="29.952277001374792"/>
        <move id="18" angle="-45.01463421413946"/>
        <move id="19" angle="-45.01463421413946"/>
        <move id="20" angle="79.56264451285622"/>
        <move id="21" angle="79.56264451285622"/>
    </slot>
    <slot delta="0.10110949347249609">
        <move id="2" angle="0.29550360270402365"/>
        <move id="3" angle="0.29550360270402365"/>
        <move id="4" angle="-7.438452248862504"/>
        <move id="5" angle="-7.438452248862504"/>
        <move id="6" angle="15.821785283751879"/>
        <move id="7" angle="15.821785283751879"/>
        <move id="8" angle="-30.54746279638051"/>
        <move id="9" angle="-30.54746279638051"/>
        <move id="10" angle="15.399780754122569"/>
        <move id="11" angle="15.399780754122569"/>
        <move id="12" angle="-32.689805697865765"/>
        <move id="13" angle="-32.689805697865765"/>
        <move id="14" angle="-15.566625992097695"/>
        <move id="15" angle="-15.566625992097695"/>
        <move id="16" angle="56.247848390040886"/>
        <move id="17" angle="56.247848390040886"/>
        <move id="18" angle="-70.38954413885195"/>
        <move id="19" angle="-70.38954413885195"/>
        <move id="20" angle="76.12731326993581"/>
        <move id="21" angle="76.12731326993581"/>
    </slot>
</behavior>
