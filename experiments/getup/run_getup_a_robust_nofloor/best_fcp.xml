<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.41486432599853496">
        <move id="2" angle="-11.360763917378293"/>
        <move id="3" angle="-11.360763917378293"/>
        <move id="4" angle="9.446739861293693"/>
        <move id="5" angle="9.446739861293693"/>
        <move id="6" angle="69.86969482502701"/>
        <move id="7" angle="69.86969482502701"/>
        <move id="8" angle="0.7494477763864502"/>
        <move id="9" angle="0.7494477763864502"/>
        <move id="10" angle="74.526492154288"/>
        <move id="11" angle="74.526492154288"/>
        <move id="12" angle="-30.15717038080421"/>
        <move id="13" angle="-30.15717038080421"/>
        <move id="14" angle="44.48819993601314"/>
        <move id="15" angle="44.48819993601314"/>
        <move id="16" angle="76.70104521905292"/>
        <move id="17" angle="76.70104521905292"/>
        <move id="18" angle="-25.950421641156733"/>
        <move id="19" angle="-25.950421641156733"/>
        <move id="20" angle="27.871740169808383"/>
        <move id="21" angle="27.871740169808383"/>
    </slot>
    <slot delta="0.10689501646671393">
        <move id="2" angle="-57.03474491341768"/>
        <move id="3" angle="-57.03474491341768"/>
        <move id="4" angle="40.67453396269893"/>
        <move id="5" angle="40.67453396269893"/>
        <move id="6" angle="52.42309182083178"/>
        <move id="7" angle="52.42309182083178"/>
        <move id="8" angle="-22.096080367635718"/>
        <move id="9" angle="-22.096080367635718"/>
        <move id="10" angle="-3.238440097440183"/>
        <move id="11" angle="-3.238440097440183"/>
        <move id="12" angle="-10.252853123034793"/>
        <move id="13" angle="-10.252853123034793"/>
        <move id="14" angle="-14.659717441538877"/>
        <move id="15" angle="-14.659717441538877"/>
        <move id="16" angle="36.1512915528066"/>
        <move id="17" angle="36.1512915528066"/>
        <move id="18" angle="48.85215689554659"/>
        <move id="19" angle="48.85215689554659"/>
        <move id="20" angle="83.44082474895406"/>
        <move id="21" angle="83.44082474895406"/>
    </slot>
    <slot delta="0.09760528875976486">
        <move id="2" angle="-89.72425115688245"/>
        <move id="3" angle="-89.72425115688245"/>
        <move id="4" angle="34.322503404231654"/>
        <move id="5" angle="34.322503404231654"/>
        <move id="6" angle="83.10005893111106"/>
        <move id="7" angle="83.10005893111106"/>
        <move id="8" angle="-129.66235477803485"/>
        <move id="9" angle="-129.66235477803485"/>
        <move id="10" angle="-3.4101834591622673"/>
        <move id="11" angle="-3.4101834591622673"/>
        <move id="12" angle="-2.477232736636653"/>
        <move id="13" angle="-2.477232736636653"/>
        <move id="14" angle="72.27136238405906"/>
        <move id="15" angle="72.27136238405906"/>
        <move id="16" angle="6.829370371624438"/>
        <move id="17" angle="6.829370371624438"/>
        <move id="18" angle="12.31205598915766"/>
        <move id="19" angle="12.31205598915766"/>
        <move id="20" angle="-0.9515084391688315"/>
        <move id="21" angle="-0.9515084391688315"/>
    </slot>
    <slot delta="0.07606994132049863">
        <move id="2" angle="-70.2284847491274"/>
        <move id="3" angle="-70.2284847491274"/>
        <move id="4" angle="42.36012240830067"/>
        <move id="5" angle="42.36012240830067"/>
        <move id="6" angle="24.06960439435484"/>
        <move id="7" angle="24.06960439435484"/>
        <move id="8" angle="-63.8095326236218"/>
        <move id="9" angle="-63.8095326236218"/>
        <move id="10" angle="-7.234941889616302"/>
        <move id="11" angle="-7.234941889616302"/>
        <move id="12" angle="-34.47545712523261"/>
        <move id="13" angle="-34.47545712523261"/>
        <move id="14" angle="119.65015228260313"/>
        <move id="15" angle="119.65015228260313"/>
        <move id="16" angle="81.44959248632318"/>
        <move id="17" angle="81.44959248632318"/>
        <move id="18" angle="-105.33502538885749"/>
        <move id="19" angle="-105.33502538885749"/>
        <move id="20" angle="22.56047391124487"/>
        <move id="21" angle="22.56047391124487"/>
    </slot>
    <slot delta="0.07238351825858795">
        <move id="2" angle="-50.773710927058744"/>
        <move id="3" angle="-50.773710927058744"/>
        <move id="4" angle="20.468211183972148"/>
        <move id="5" angle="20.468211183972148"/>
        <move id="6" angle="17.029706948756058"/>
        <move id="7" angle="17.029706948756058"/>
        <move id="8" angle="-28.590570089909573"/>
        <move id="9" angle="-28.590570089909573"/>
        <move id="10" angle="-1.3032209399953665"/>
        <move id="11" angle="-1.3032209399953665"/>
        <move id="12" angle="-18.612916299110257"/>
        <move id="13" angle="-18.612916299110257"/>
        <move id="14" angle="13.826047077073461"/>
        <move id="15" angle="13.826047077073461"/>
        <move id="16" angle="74.2431851826022"/>
        <move id="17" angle="74.2431851826022"/>
        <move id="18" angle="24.201403569676543"/>
        <move id="19" angle="24.201403569676543"/>
        <move id="20" angle="66.91736781317123"/>
        <move id="21" angle="66.91736781317123"/>
    </slot>
</behavior>
