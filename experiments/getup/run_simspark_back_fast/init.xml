<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.3715682873900537">
        <move id="lleg1" angle="-16.97592570385128"/>
        <move id="rleg1" angle="-16.97592570385128"/>
        <move id="lleg2" angle="15.0877313850537"/>
        <move id="rleg2" angle="-15.0877313850537"/>
        <move id="lleg3" angle="64.2492451193604"/>
        <move id="rleg3" angle="64.2492451193604"/>
        <move id="lleg4" angle="-5.1066049876535935"/>
        <move id="rleg4" angle="-5.1066049876535935"/>
        <move id="lleg5" angle="39.63048289681676"/>
        <move id="rleg5" angle="39.63048289681676"/>
        <move id="lleg6" angle="-5.112380265686504"/>
        <move id="rleg6" angle="5.112380265686504"/>
        <move id="larm1" angle="108.23064674884097"/>
        <move id="rarm1" angle="108.23064674884097"/>
        <move id="larm2" angle="17.351469678269435"/>
        <move id="rarm2" angle="-17.351469678269435"/>
        <move id="larm3" angle="68.49982315777159"/>
        <move id="rarm3" angle="-68.49982315777159"/>
        <move id="larm4" angle="-84.72891761107465"/>
        <move id="rarm4" angle="84.72891761107465"/>
    </slot>
    <slot delta="0.12564870977727294">
        <move id="lleg1" angle="-86.07917271870734"/>
        <move id="rleg1" angle="-86.07917271870734"/>
        <move id="lleg2" angle="17.30987255258806"/>
        <move id="rleg2" angle="-17.30987255258806"/>
        <move id="lleg3" angle="55.18442004892798"/>
        <move id="rleg3" angle="55.18442004892798"/>
        <move id="lleg4" angle="-11.371136121771046"/>
        <move id="rleg4" angle="-11.371136121771046"/>
        <move id="lleg5" angle="1.2833988791150546"/>
        <move id="rleg5" angle="1.2833988791150546"/>
        <move id="lleg6" angle="-14.677811757411508"/>
        <move id="rleg6" angle="14.677811757411508"/>
        <move id="larm1" angle="-41.13784754096248"/>
        <move id="rarm1" angle="-41.13784754096248"/>
        <move id="larm2" angle="53.3062781294385"/>
        <move id="rarm2" angle="-53.3062781294385"/>
        <move id="larm3" angle="15.319403135317401"/>
        <move id="rarm3" angle="-15.319403135317401"/>
        <move id="larm4" angle="-58.64858880539796"/>
        <move id="rarm4" angle="58.64858880539796"/>
    </slot>
    <slot delta="0.16585024151339628">
        <move id="lleg1" angle="-86.27522601768663"/>
        <move id="rleg1" angle="-86.27522601768663"/>
        <move id="lleg2" angle="21.887030797780223"/>
        <move id="rleg2" angle="-21.887030797780223"/>
        <move id="lleg3" angle="73.55440923636145"/>
        <move id="rleg3" angle="73.55440923636145"/>
        <move id="lleg4" angle="-129.5969650087686"/>
        <move id="rleg4" angle="-129.5969650087686"/>
        <move id="lleg5" angle="-40.972524535958115"/>
        <move id="rleg5" angle="-40.972524535958115"/>
        <move id="lleg6" angle="14.601645727554793"/>
        <move id="rleg6" angle="-14.601645727554793"/>
        <move id="larm1" angle="69.32945475678268"/>
        <move id="rarm1" angle="69.32945475678268"/>
        <move id="larm2" angle="11.651492933202151"/>
        <move id="rarm2" angle="-11.651492933202151"/>
        <move id="larm3" angle="14.945531154242975"/>
        <move id="rarm3" angle="-14.945531154242975"/>
        <move id="larm4" angle="-65.76060620958421"/>
        <move id="rarm4" angle="65.76060620958421"/>
    </slot>
    <slot delta="0.06096121085139556">
        <move id="lleg1" angle="-75.7720847107099"/>
        <move id="rleg1" angle="-75.7720847107099"/>
        <move id="lleg2" angle="25.50652971581128"/>
        <move id="rleg2" angle="-25.50652971581128"/>
        <move id="lleg3" angle="43.52938038688386"/>
        <move id="rleg3" angle="43.52938038688386"/>
        <move id="lleg4" angle="-41.217536766442194"/>
        <move id="rleg4" angle="-41.217536766442194"/>
        <move id="lleg5" angle="-34.10304908688096"/>
        <move id="rleg5" angle="-34.10304908688096"/>
        <move id="lleg6" angle="-9.269855254253084"/>
        <move id="rleg6" angle="9.269855254253084"/>
        <move id="larm1" angle="119.81462536910892"/>
        <move id="rarm1" angle="119.81462536910892"/>
        <move id="larm2" angle="29.952277001374792"/>
        <move id="rarm2" angle="-29.952277001374792"/>
        <move id="larm3" angle="45.01463421413946"/>
        <move id="rarm3" angle="-45.01463421413946"/>
        <move id="larm4" angle="-79.56264451285622"/>
        <move id="rarm4" angle="79.56264451285622"/>
    </slot>
    <slot delta="0.10110949347249609">
        <move id="lleg1" angle="0.29550360270402365"/>
        <move id="rleg1" angle="0.29550360270402365"/>
        <move id="lleg2" angle="-7.438452248862504"/>
        <move id="rleg2" angle="7.438452248862504"/>
        <move id="lleg3" angle="15.821785283751879"/>
        <move id="rleg3" angle="15.821785283751879"/>
        <move id="lleg4" angle="-30.54746279638051"/>
        <move id="rleg4" angle="-30.54746279638051"/>
        <move id="lleg5" angle="15.399780754122569"/>
        <move id="rleg5" angle="15.399780754122569"/>
        <move id="lleg6" angle="-32.689805697865765"/>
        <move id="rleg6" angle="32.689805697865765"/>
        <move id="larm1" angle="-15.566625992097695"/>
        <move id="rarm1" angle="-15.566625992097695"/>
        <move id="larm2" angle="56.247848390040886"/>
        <move id="rarm2" angle="-56.247848390040886"/>
        <move id="larm3" angle="70.38954413885195"/>
        <move id="rarm3" angle="-70.38954413885195"/>
        <move id="larm4" angle="-76.12731326993581"/>
        <move id="rarm4" angle="76.12731326993581"/>
    </slot>
</behavior>
