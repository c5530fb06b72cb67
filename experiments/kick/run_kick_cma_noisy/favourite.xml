<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.040108046876264944">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-23.142977938600882"/>
        <move id="rleg1" angle="-13.160447051252747"/>
        <move id="lleg2" angle="38.821462410213734"/>
        <move id="rleg2" angle="0.6195843341513516"/>
        <move id="lleg3" angle="20.40188713823538"/>
        <move id="rleg3" angle="65.89647512994402"/>
        <move id="lleg4" angle="-20.621575961860664"/>
        <move id="rleg4" angle="-95.27462185291196"/>
        <move id="lleg5" angle="42.610699927155565"/>
        <move id="rleg5" angle="-0.04900803349437455"/>
        <move id="lleg6" angle="7.675965553384447"/>
        <move id="rleg6" angle="33.93820270690803"/>
        <move id="larm1" angle="-90.36145974924612"/>
        <move id="rarm1" angle="-57.53950228172532"/>
        <move id="larm2" angle="25.72818986085897"/>
        <move id="rarm2" angle="-43.87097068617361"/>
        <move id="larm3" angle="-62.727268425151294"/>
        <move id="rarm3" angle="34.53490519613327"/>
        <move id="larm4" angle="-24.629672629224554"/>
        <move id="rarm4" angle="5.31117053318335"/>
    </slot>
    <slot delta="0.1465914060164255">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-20.52426130496766"/>
        <move id="rleg1" angle="-20.07641515497764"/>
        <move id="lleg2" angle="-11.892001043801178"/>
        <move id="rleg2" angle="-35.94736084306195"/>
        <move id="lleg3" angle="8.188411475369456"/>
        <move id="rleg3" angle="63.25182584751714"/>
        <move id="lleg4" angle="-33.573774359121266"/>
        <move id="rleg4" angle="-54.271503984325506"/>
        <move id="lleg5" angle="15.38942529040305"/>
        <move id="rleg5" angle="2.6035574741104313"/>
        <move id="lleg6" angle="-41.948147663747434"/>
        <move id="rleg6" angle="32.56781935987073"/>
        <move id="larm1" angle="-77.61322417613056"/>
        <move id="rarm1" angle="-114.49823692477165"/>
        <move id="larm2" angle="58.72379202909324"/>
        <move id="rarm2" angle="-20.881191477615253"/>
        <move id="larm3" angle="-67.14921061961181"/>
        <move id="rarm3" angle="82.30727072428242"/>
        <move id="larm4" angle="-6.249699532649203"/>
        <move id="rarm4" angle="20.253129156518415"/>
    </slot>
    <slot delta="0.0410659556483311">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-20.2418352359027"/>
        <move id="rleg1" angle="-15.329783329993127"/>
        <move id="lleg2" angle="-23.260613742371206"/>
        <move id="rleg2" angle="-36.54526019427275"/>
        <move id="lleg3" angle="-1.3530333176305298"/>
        <move id="rleg3" angle="55.490120802649855"/>
        <move id="lleg4" angle="-19.773555796625224"/>
        <move id="rleg4" angle="-28.855505496381753"/>
        <move id="lleg5" angle="-16.25724139702584"/>
        <move id="rleg5" angle="-30.503854765843577"/>
        <move id="lleg6" angle="15.149247639561171"/>
        <move id="rleg6" angle="23.224876599031273"/>
        <move id="larm1" angle="-51.16389305196504"/>
        <move id="rarm1" angle="-90.60415289832923"/>
        <move id="larm2" angle="36.44915591926141"/>
        <move id="rarm2" angle="-30.467980144044"/>
        <move id="larm3" angle="-105.25684681199202"/>
        <move id="rarm3" angle="113.17080074300873"/>
        <move id="larm4" angle="-24.54621502013685"/>
        <move id="rarm4" angle="26.465891866117957"/>
    </slot>
</behavior>
