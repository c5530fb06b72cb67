<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.040108046876264944">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-23.142977938600882"/>
        <move id="3" angle="-13.160447051252747"/>
        <move id="4" angle="38.821462410213734"/>
        <move id="5" angle="-0.6195843341513516"/>
        <move id="6" angle="20.40188713823538"/>
        <move id="7" angle="65.89647512994402"/>
        <move id="8" angle="-20.621575961860664"/>
        <move id="9" angle="-95.27462185291196"/>
        <move id="10" angle="42.610699927155565"/>
        <move id="11" angle="-0.04900803349437455"/>
        <move id="12" angle="7.675965553384447"/>
        <move id="13" angle="-33.93820270690803"/>
        <move id="14" angle="-90.36145974924612"/>
        <move id="15" angle="-57.53950228172532"/>
        <move id="16" angle="25.72818986085897"/>
        <move id="17" angle="43.87097068617361"/>
        <move id="18" angle="62.727268425151294"/>
        <move id="19" angle="34.53490519613327"/>
        <move id="20" angle="24.629672629224554"/>
        <move id="21" angle="5.31117053318335"/>
    </slot>
    <slot delta="0.1465914060164255">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-20.52426130496766"/>
        <move id="3" angle="-20.07641515497764"/>
        <move id="4" angle="-11.892001043801178"/>
        <move id="5" angle="35.94736084306195"/>
        <move id="6" angle="8.188411475369456"/>
        <move id="7" angle="63.25182584751714"/>
        <move id="8" angle="-33.573774359121266"/>
        <move id="9" angle="-54.271503984325506"/>
        <move id="10" angle="15.38942529040305"/>
        <move id="11" angle="2.6035574741104313"/>
        <move id="12" angle="-41.948147663747434"/>
        <move id="13" angle="-32.56781935987073"/>
        <move id="14" angle="-77.61322417613056"/>
        <move id="15" angle="-114.49823692477165"/>
        <move id="16" angle="58.72379202909324"/>
        <move id="17" angle="20.881191477615253"/>
        <move id="18" angle="67.14921061961181"/>
        <move id="19" angle="82.30727072428242"/>
        <move id="20" angle="6.249699532649203"/>
        <move id="21" angle="20.253129156518415"/>
    </slot>
    <slot delta="0.0410659556483311">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-20.2418352359027"/>
        <move id="3" angle="-15.329783329993127"/>
        <move id="4" angle="-23.260613742371206"/>
        <move id="5" angle="36.54526019427275"/>
        <move id="6" angle="-1.3530333176305298"/>
        <move id="7" angle="55.490120802649855"/>
        <move id="8" angle="-19.773555796625224"/>
        <move id="9" angle="-28.855505496381753"/>
        <move id="10" angle="-16.25724139702584"/>
        <move id="11" angle="-30.503854765843577"/>
        <move id="12" angle="15.149247639561171"/>
        <move id="13" angle="-23.224876599031273"/>
        <move id="14" angle="-51.16389305196504"/>
        <move id="15" angle="-90.60415289832923"/>
        <move id="16" angle="36.44915591926141"/>
        <move id="17" angle="30.467980144044"/>
        <move id="18" angle="105.25684681199202"/>
        <move id="19" angle="113.17080074300873"/>
        <move id="20" angle="24.54621502013685"/>
        <move id="21" angle="26.465891866117957"/>
    </slot>
</behavior>
