<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.1995883477996803">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-12.852271680565186"/>
        <move id="3" angle="-20.193700219976833"/>
        <move id="4" angle="38.69609371993315"/>
        <move id="5" angle="-24.794737414596607"/>
        <move id="6" angle="22.643868946290166"/>
        <move id="7" angle="43.76605885471322"/>
        <move id="8" angle="-15.231436728774696"/>
        <move id="9" angle="-47.13714156392865"/>
        <move id="10" angle="44.34559140074785"/>
        <move id="11" angle="17.167955568646324"/>
        <move id="12" angle="7.378354361980691"/>
        <move id="13" angle="-40.79665312431248"/>
        <move id="14" angle="-92.98325541011398"/>
        <move id="15" angle="-64.54890188511905"/>
        <move id="16" angle="56.01937051566544"/>
        <move id="17" angle="59.787708624483926"/>
        <move id="18" angle="64.19375781774684"/>
        <move id="19" angle="27.98984929991324"/>
        <move id="20" angle="14.350733417689106"/>
        <move id="21" angle="56.61182988498421"/>
    </slot>
    <slot delta="0.047630877275434254">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-48.442096685328195"/>
        <move id="3" angle="-15.668932717550211"/>
        <move id="4" angle="6.22284380576259"/>
        <move id="5" angle="21.306050333118815"/>
        <move id="6" angle="46.28832500243884"/>
        <move id="7" angle="91.70840044764086"/>
        <move id="8" angle="-64.08451138113645"/>
        <move id="9" angle="-13.51753711155903"/>
        <move id="10" angle="35.741548007240524"/>
        <move id="11" angle="-23.908232388292227"/>
        <move id="12" angle="-19.778712032392956"/>
        <move id="13" angle="-25.07853684806934"/>
        <move id="14" angle="-89.02819550679109"/>
        <move id="15" angle="-95.56290628441087"/>
        <move id="16" angle="42.51485472235369"/>
        <move id="17" angle="52.19359112479371"/>
        <move id="18" angle="25.605703748196404"/>
        <move id="19" angle="54.06017028648591"/>
        <move id="20" angle="2.1873289766415382"/>
        <move id="21" angle="4.147270960751529"/>
    </slot>
    <slot delta="0.12423556092368132">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-8.447200021274444"/>
        <move id="3" angle="-17.172322656976768"/>
        <move id="4" angle="-5.8252393208285085"/>
        <move id="5" angle="-3.3282036767662504"/>
        <move id="6" angle="27.98674913926829"/>
        <move id="7" angle="58.03847726961431"/>
        <move id="8" angle="-32.85234631430773"/>
        <move id="9" angle="-25.470446835300297"/>
        <move id="10" angle="24.086066591672207"/>
        <move id="11" angle="-17.382130915013224"/>
        <move id="12" angle="9.624093992763914"/>
        <move id="13" angle="-32.97365869562776"/>
        <move id="14" angle="-90.73628948063916"/>
        <move id="15" angle="-49.01090847914972"/>
        <move id="16" angle="38.8318973989451"/>
        <move id="17" angle="47.50990338776183"/>
        <move id="18" angle="112.8074889053115"/>
        <move id="19" angle="77.02089264814325"/>
        <move id="20" angle="25.433610650714947"/>
        <move id="21" angle="43.88801694693359"/>
    </slot>
</behavior>
