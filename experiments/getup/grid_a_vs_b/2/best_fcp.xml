<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4832167056288276">
        <move id="2" angle="-45.09807458656694"/>
        <move id="3" angle="-45.09807458656694"/>
        <move id="4" angle="-2.461466126542792"/>
        <move id="5" angle="-2.461466126542792"/>
        <move id="6" angle="51.32675608228679"/>
        <move id="7" angle="51.32675608228679"/>
        <move id="8" angle="-13.543132269758274"/>
        <move id="9" angle="-13.543132269758274"/>
        <move id="10" angle="42.80482160073281"/>
        <move id="11" angle="42.80482160073281"/>
        <move id="12" angle="-10.493283551599106"/>
        <move id="13" angle="-10.493283551599106"/>
        <move id="14" angle="5.686622660622845"/>
        <move id="15" angle="5.686622660622845"/>
        <move id="16" angle="65.25152830698615"/>
        <move id="17" angle="65.25152830698615"/>
        <move id="18" angle="-104.6845214873892"/>
        <move id="19" angle="-104.6845214873892"/>
        <move id="20" angle="24.498808691577565"/>
        <move id="21" angle="24.498808691577565"/>
    </slot>
    <slot delta="0.22823613439932486">
        <move id="2" angle="-14.657394824800605"/>
        <move id="3" angle="-14.657394824800605"/>
        <move id="4" angle="6.834086140931497"/>
        <move id="5" angle="6.834086140931497"/>
        <move id="6" angle="73.81534247202597"/>
        <move id="7" angle="73.81534247202597"/>
        <move id="8" angle="-30.60588673274229"/>
        <move id="9" angle="-30.60588673274229"/>
        <move id="10" angle="-33.366119843667335"/>
        <move id="11" angle="-33.366119843667335"/>
        <move id="12" angle="-35.80990258457136"/>
        <move id="13" angle="-35.80990258457136"/>
        <move id="14" angle="94.82331704660747"/>
        <move id="15" angle="94.82331704660747"/>
        <move id="16" angle="60.940090295083756"/>
        <move id="17" angle="60.940090295083756"/>
        <move id="18" angle="39.91423583823564"/>
        <move id="19" angle="39.91423583823564"/>
        <move id="20" angle="69.7274415364721"/>
        <move id="21" angle="69.7274415364721"/>
    </slot>
    <slot delta="0.20484889921057484">
        <move id="2" angle="-55.11804039896394"/>
        <move id="3" angle="-55.11804039896394"/>
        <move id="4" angle="0.22555409837783813"/>
        <move id="5" angle="0.22555409837783813"/>
        <move id="6" angle="67.06236020215071"/>
        <move id="7" angle="67.06236020215071"/>
        <move id="8" angle="-48.64874454075465"/>
        <move id="9" angle="-48.64874454075465"/>
        <move id="10" angle="37.37925886841418"/>
        <move id="11" angle="37.37925886841418"/>
        <move id="12" angle="9.043671336788407"/>
        <move id="13" angle="9.043671336788407"/>
        <move id="14" angle="119.77199795776589"/>
        <move id="15" angle="119.77199795776589"/>
        <move id="16" angle="82.72989020394517"/>
        <move id="17" angle="82.72989020394517"/>
        <move id="18" angle="7.448961302152796"/>
        <move id="19" angle="7.448961302152796"/>
        <move id="20" angle="3.7301258889416715"/>
        <move id="21" angle="3.7301258889416715"/>
    </slot>
    <slot delta="0.33481910538023263">
        <move id="2" angle="-39.1298531636967"/>
        <move id="3" angle="-39.1298531636967"/>
        <move id="4" angle="-1.6486188835066038"/>
        <move id="5" angle="-1.6486188835066038"/>
        <move id="6" angle="76.93748864788004"/>
        <move id="7" angle="76.93748864788004"/>
        <move id="8" angle="-129.42485825030798"/>
        <move id="9" angle="-129.42485825030798"/>
        <move id="10" angle="-3.387290900800828"/>
        <move id="11" angle="-3.387290900800828"/>
        <move id="12" angle="-0.5072387534954075"/>
        <move id="13" angle="-0.5072387534954075"/>
        <move id="14" angle="96.75861904203596"/>
        <move id="15" angle="96.75861904203596"/>
        <move id="16" angle="67.94011176004494"/>
        <move id="17" angle="67.94011176004494"/>
        <move id="18" angle="-49.782948717501554"/>
        <move id="19" angle="-49.782948717501554"/>
        <move id="20" angle="15.66066562672215"/>
        <move id="21" angle="15.66066562672215"/>
    </slot>
    <slot delta="0.10781400584173986">
        <move id="2" angle="-61.389197083497145"/>
        <move id="3" angle="-61.389197083497145"/>
        <move id="4" angle="2.2642699034027913"/>
        <move id="5" angle="2.2642699034027913"/>
        <move id="6" angle="63.267481758096594"/>
        <move id="7" angle="63.267481758096594"/>
        <move id="8" angle="-97.6263676935859"/>
        <move id="9" angle="-97.6263676935859"/>
        <move id="10" angle="-10.907115511084136"/>
        <move id="11" angle="-10.907115511084136"/>
        <move id="12" angle="-1.5058856473030957"/>
        <move id="13" angle="-1.5058856473030957"/>
        <move id="14" angle="-118.95177433862166"/>
        <move id="15" angle="-118.95177433862166"/>
        <move id="16" angle="6.488194289785115"/>
        <move id="17" angle="6.488194289785115"/>
        <move id="18" angle="82.19897391173845"/>
        <move id="19" angle="82.19897391173845"/>
        <move id="20" angle="27.7828401417704"/>
        <move id="21" angle="27.7828401417704"/>
    </slot>
</behavior>
