<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4832167056288276">
        <move id="lleg1" angle="-45.09807458656694"/>
        <move id="rleg1" angle="-45.09807458656694"/>
        <move id="lleg2" angle="-2.461466126542792"/>
        <move id="rleg2" angle="2.461466126542792"/>
        <move id="lleg3" angle="51.32675608228679"/>
        <move id="rleg3" angle="51.32675608228679"/>
        <move id="lleg4" angle="-13.543132269758274"/>
        <move id="rleg4" angle="-13.543132269758274"/>
        <move id="lleg5" angle="42.80482160073281"/>
        <move id="rleg5" angle="42.80482160073281"/>
        <move id="lleg6" angle="-10.493283551599106"/>
        <move id="rleg6" angle="10.493283551599106"/>
        <move id="larm1" angle="5.686622660622845"/>
        <move id="rarm1" angle="5.686622660622845"/>
        <move id="larm2" angle="65.25152830698615"/>
        <move id="rarm2" angle="-65.25152830698615"/>
        <move id="larm3" angle="104.6845214873892"/>
        <move id="rarm3" angle="-104.6845214873892"/>
        <move id="larm4" angle="-24.498808691577565"/>
        <move id="rarm4" angle="24.498808691577565"/>
    </slot>
    <slot delta="0.22823613439932486">
        <move id="lleg1" angle="-14.657394824800605"/>
        <move id="rleg1" angle="-14.657394824800605"/>
        <move id="lleg2" angle="6.834086140931497"/>
        <move id="rleg2" angle="-6.834086140931497"/>
        <move id="lleg3" angle="73.81534247202597"/>
        <move id="rleg3" angle="73.81534247202597"/>
        <move id="lleg4" angle="-30.60588673274229"/>
        <move id="rleg4" angle="-30.60588673274229"/>
        <move id="lleg5" angle="-33.366119843667335"/>
        <move id="rleg5" angle="-33.366119843667335"/>
        <move id="lleg6" angle="-35.80990258457136"/>
        <move id="rleg6" angle="35.80990258457136"/>
        <move id="larm1" angle="94.82331704660747"/>
        <move id="rarm1" angle="94.82331704660747"/>
        <move id="larm2" angle="60.940090295083756"/>
        <move id="rarm2" angle="-60.940090295083756"/>
        <move id="larm3" angle="-39.91423583823564"/>
        <move id="rarm3" angle="39.91423583823564"/>
        <move id="larm4" angle="-69.7274415364721"/>
        <move id="rarm4" angle="69.7274415364721"/>
    </slot>
    <slot delta="0.20484889921057484">
        <move id="lleg1" angle="-55.11804039896394"/>
        <move id="rleg1" angle="-55.11804039896394"/>
        <move id="lleg2" angle="0.22555409837783813"/>
        <move id="rleg2" angle="-0.22555409837783813"/>
        <move id="lleg3" angle="67.06236020215071"/>
        <move id="rleg3" angle="67.06236020215071"/>
        <move id="lleg4" angle="-48.64874454075465"/>
        <move id="rleg4" angle="-48.64874454075465"/>
        <move id="lleg5" angle="37.37925886841418"/>
        <move id="rleg5" angle="37.37925886841418"/>
        <move id="lleg6" angle="9.043671336788407"/>
        <move id="rleg6" angle="-9.043671336788407"/>
        <move id="larm1" angle="119.77199795776589"/>
        <move id="rarm1" angle="119.77199795776589"/>
        <move id="larm2" angle="82.72989020394517"/>
        <move id="rarm2" angle="-82.72989020394517"/>
        <move id="larm3" angle="-7.448961302152796"/>
        <move id="rarm3" angle="7.448961302152796"/>
        <move id="larm4" angle="-3.7301258889416715"/>
        <move id="rarm4" angle="3.7301258889416715"/>
    </slot>
    <slot delta="0.33481910538023263">
        <move id="lleg1" angle="-39.1298531636967"/>
        <move id="rleg1" angle="-39.1298531636967"/>
        <move id="lleg2" angle="-1.6486188835066038"/>
        <move id="rleg2" angle="1.6486188835066038"/>
        <move id="lleg3" angle="76.93748864788004"/>
        <move id="rleg3" angle="76.93748864788004"/>
        <move id="lleg4" angle="-129.42485825030798"/>
        <move id="rleg4" angle="-129.42485825030798"/>
        <move id="lleg5" angle="-3.387290900800828"/>
        <move id="rleg5" angle="-3.387290900800828"/>
        <move id="lleg6" angle="-0.5072387534954075"/>
        <move id="rleg6" angle="0.5072387534954075"/>
        <move id="larm1" angle="96.75861904203596"/>
        <move id="rarm1" angle="96.75861904203596"/>
        <move id="larm2" angle="67.94011176004494"/>
        <move id="rarm2" angle="-67.94011176004494"/>
        <move id="larm3" angle="49.782948717501554"/>
        <move id="rarm3" angle="-49.782948717501554"/>
        <move id="larm4" angle="-15.66066562672215"/>
        <move id="rarm4" angle="15.66066562672215"/>
    </slot>
    <slot delta="0.10781400584173986">
        <move id="lleg1" angle="-61.389197083497145"/>
        <move id="rleg1" angle="-61.389197083497145"/>
        <move id="lleg2" angle="2.2642699034027913"/>
        <move id="rleg2" angle="-2.2642699034027913"/>
        <move id="lleg3" angle="63.267481758096594"/>
        <move id="rleg3" angle="63.267481758096594"/>
        <move id="lleg4" angle="-97.6263676935859"/>
        <move id="rleg4" angle="-97.6263676935859"/>
        <move id="lleg5" angle="-10.907115511084136"/>
        <move id="rleg5" angle="-10.907115511084136"/>
        <move id="lleg6" angle="-1.5058856473030957"/>
        <move id="rleg6" angle="1.5058856473030957"/>
        <move id="larm1" angle="-118.95177433862166"/>
        <move id="rarm1" angle="-118.95177433862166"/>
        <move id="larm2" angle="6.488194289785115"/>
        <move id="rarm2" angle="-6.488194289785115"/>
        <move id="larm3" angle="-82.19897391173845"/>
        <move id="rarm3" angle="82.19897391173845"/>
        <move id="larm4" angle="-27.7828401417704"/>
        <move id="rarm4" angle="27.7828401417704"/>
    </slot>
</behavior>
