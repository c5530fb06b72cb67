<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49101636073813876">
        <move id="lleg1" angle="-28.995017017228"/>
        <move id="rleg1" angle="-28.995017017228"/>
        <move id="lleg2" angle="25.699757456491994"/>
        <move id="rleg2" angle="-25.699757456491994"/>
        <move id="lleg3" angle="62.72910870412699"/>
        <move id="rleg3" angle="62.72910870412699"/>
        <move id="lleg4" angle="-5.993238596068201"/>
        <move id="rleg4" angle="-5.993238596068201"/>
        <move id="lleg5" angle="35.9352531220475"/>
        <move id="rleg5" angle="35.9352531220475"/>
        <move id="lleg6" angle="-22.146544180217212"/>
        <move id="rleg6" angle="22.146544180217212"/>
        <move id="larm1" angle="106.42538025175902"/>
        <move id="rarm1" angle="106.42538025175902"/>
        <move id="larm2" angle="31.235062129980555"/>
        <move id="rarm2" angle="-31.235062129980555"/>
        <move id="larm3" angle="72.6567772491266"/>
        <move id="rarm3" angle="-72.6567772491266"/>
        <move id="larm4" angle="-89.36238399500043"/>
        <move id="rarm4" angle="89.36238399500043"/>
    </slot>
    <slot delta="0.10136376419660514">
        <move id="lleg1" angle="-80.1088312509732"/>
        <move id="rleg1" angle="-80.1088312509732"/>
        <move id="lleg2" angle="34.805092129041284"/>
        <move id="rleg2" angle="-34.805092129041284"/>
        <move id="lleg3" angle="52.325447693682094"/>
        <move id="rleg3" angle="52.325447693682094"/>
        <move id="lleg4" angle="0.5640883427340562"/>
        <move id="rleg4" angle="0.5640883427340562"/>
        <move id="lleg5" angle="4.785250255556605"/>
        <move id="rleg5" angle="4.785250255556605"/>
        <move id="lleg6" angle="-1.0075465440030023"/>
        <move id="rleg6" angle="1.0075465440030023"/>
        <move id="larm1" angle="-27.500270595914056"/>
        <move id="rarm1" angle="-27.500270595914056"/>
        <move id="larm2" angle="32.961933891651945"/>
        <move id="rarm2" angle="-32.961933891651945"/>
        <move id="larm3" angle="12.1491815161138"/>
        <move id="rarm3" angle="-12.1491815161138"/>
        <move id="larm4" angle="-42.320226409262766"/>
        <move id="rarm4" angle="42.320226409262766"/>
    </slot>
    <slot delta="0.07176237111570245">
        <move id="lleg1" angle="-89.92795966733817"/>
        <move id="rleg1" angle="-89.92795966733817"/>
        <move id="lleg2" angle="14.871932058095418"/>
        <move id="rleg2" angle="-14.871932058095418"/>
        <move id="lleg3" angle="64.23436322226512"/>
        <move id="rleg3" angle="64.23436322226512"/>
        <move id="lleg4" angle="-112.2997228590545"/>
        <move id="rleg4" angle="-112.2997228590545"/>
        <move id="lleg5" angle="-44.537769119109655"/>
        <move id="rleg5" angle="-44.537769119109655"/>
        <move id="lleg6" angle="22.997413469506498"/>
        <move id="rleg6" angle="-22.997413469506498"/>
        <move id="larm1" angle="61.8395664781277"/>
        <move id="rarm1" angle="61.8395664781277"/>
        <move id="larm2" angle="15.22196434639228"/>
        <move id="rarm2" angle="-15.22196434639228"/>
        <move id="larm3" angle="9.958951639384278"/>
        <move id="rarm3" angle="-9.958951639384278"/>
        <move id="larm4" angle="-53.98204184358627"/>
        <move id="rarm4" angle="53.98204184358627"/>
    </slot>
    <slot delta="0.18615488464729493">
        <move id="lleg1" angle="-73.21959850334233"/>
        <move id="rleg1" angle="-73.21959850334233"/>
        <move id="lleg2" angle="36.916077596965394"/>
        <move id="rleg2" angle="-36.916077596965394"/>
        <move id="lleg3" angle="29.865146154134514"/>
        <move id="rleg3" angle="29.865146154134514"/>
        <move id="lleg4" angle="-66.49978838583212"/>
        <move id="rleg4" angle="-66.49978838583212"/>
        <move id="lleg5" angle="-18.076068045682405"/>
        <move id="rleg5" angle="-18.076068045682405"/>
        <move id="lleg6" angle="-19.80682135565724"/>
        <move id="rleg6" angle="19.80682135565724"/>
        <move id="larm1" angle="119.50184523804688"/>
        <move id="rarm1" angle="119.50184523804688"/>
        <move id="larm2" angle="14.7738407798684"/>
        <move id="rarm2" angle="-14.7738407798684"/>
        <move id="larm3" angle="50.593666028039294"/>
        <move id="rarm3" angle="-50.593666028039294"/>
        <move id="larm4" angle="-75.86590040210557"/>
        <move id="rarm4" angle="75.86590040210557"/>
    </slot>
    <slot delta="0.14056091926811187">
        <move id="lleg1" angle="0.8039312092127666"/>
        <move id="rleg1" angle="0.8039312092127666"/>
        <move id="lleg2" angle="-8.030476197850755"/>
        <move id="rleg2" angle="8.030476197850755"/>
        <move id="lleg3" angle="1.217707880624877"/>
        <move id="rleg3" angle="1.217707880624877"/>
        <move id="lleg4" angle="-28.486004800653404"/>
        <move id="rleg4" angle="-28.486004800653404"/>
        <move id="lleg5" angle="3.2038677366972106"/>
        <move id="rleg5" angle="3.2038677366972106"/>
        <move id="lleg6" angle="-33.469832555530814"/>
        <move id="rleg6" angle="33.469832555530814"/>
        <move id="larm1" angle="-7.510331855006157"/>
        <move id="rarm1" angle="-7.510331855006157"/>
        <move id="larm2" angle="59.79064551326162"/>
        <move id="rarm2" angle="-59.79064551326162"/>
        <move id="larm3" angle="76.2349163576117"/>
        <move id="rarm3" angle="-76.2349163576117"/>
        <move id="larm4" angle="-49.57396211588822"/>
        <move id="rarm4" angle="49.57396211588822"/>
    </slot>
</behavior>
