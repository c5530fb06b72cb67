<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.06712062758431403">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-8.279605452309701"/>
        <move id="3" angle="-26.63770117366462"/>
        <move id="4" angle="8.03496153702994"/>
        <move id="5" angle="-14.006841028629673"/>
        <move id="6" angle="40.390890281077624"/>
        <move id="7" angle="56.084259509259915"/>
        <move id="8" angle="0.9489619273739862"/>
        <move id="9" angle="-69.60914343517206"/>
        <move id="10" angle="16.512610580190348"/>
        <move id="11" angle="49.085645000263234"/>
        <move id="12" angle="-0.24351952805056243"/>
        <move id="13" angle="-14.425851344359549"/>
        <move id="14" angle="-84.44957235149087"/>
        <move id="15" angle="-69.87507115730433"/>
        <move id="16" angle="41.44482598625072"/>
        <move id="17" angle="62.247619919292816"/>
        <move id="18" angle="25.79289184416851"/>
        <move id="19" angle="26.119387659252656"/>
        <move id="20" angle="37.04466415964909"/>
        <move id="21" angle="69.80499130333634"/>
    </slot>
    <slot delta="0.042477445002258224">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-32.79775721671688"/>
        <move id="3" angle="-13.060733469737364"/>
        <move id="4" angle="6.629155391706224"/>
        <move id="5" angle="7.407137777762458"/>
        <move id="6" angle="11.914684627115964"/>
        <move id="7" angle="69.96568836842727"/>
        <move id="8" angle="-21.219331981505412"/>
        <move id="9" angle="-42.074119196053175"/>
        <move id="10" angle="10.443894078533985"/>
        <move id="11" angle="-31.379058847436763"/>
        <move id="12" angle="-36.05449721387731"/>
        <move id="13" angle="-43.710810600844574"/>
        <move id="14" angle="-64.36656942729388"/>
        <move id="15" angle="-112.99006225715164"/>
        <move id="16" angle="70.47355405998175"/>
        <move id="17" angle="16.80034078400093"/>
        <move id="18" angle="35.89088445418705"/>
        <move id="19" angle="51.89590398953648"/>
        <move id="20" angle="2.0541444154765074"/>
        <move id="21" angle="30.764093092823707"/>
    </slot>
    <slot delta="0.0428420439333705">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-30.819184564905644"/>
        <move id="3" angle="-12.652299813988824"/>
        <move id="4" angle="-0.5048170570685215"/>
        <move id="5" angle="12.180405736579942"/>
        <move id="6" angle="33.79522300741859"/>
        <move id="7" angle="74.73272247670928"/>
        <move id="8" angle="-15.405612164686428"/>
        <move id="9" angle="-39.61669009956673"/>
        <move id="10" angle="6.896159319117501"/>
        <move id="11" angle="13.150886198130763"/>
        <move id="12" angle="-2.992927867012421"/>
        <move id="13" angle="-5.1845898484373105"/>
        <move id="14" angle="-77.93374802985022"/>
        <move id="15" angle="-89.31098089318441"/>
        <move id="16" angle="46.1947462097932"/>
        <move id="17" angle="75.40190170349086"/>
        <move id="18" angle="103.00149280994535"/>
        <move id="19" angle="86.04210767455012"/>
        <move id="20" angle="-0.17796330339282918"/>
        <move id="21" angle="61.10157989578349"/>
    </slot>
    <slot delta="0.15453630179736808">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-28.98707055671582"/>
        <move id="3" angle="-1.4168730683032464"/>
        <move id="4" angle="-13.873349690609556"/>
        <move id="5" angle="22.70318360714751"/>
        <move id="6" angle="-13.62822327000201"/>
        <move id="7" angle="34.2308756577934"/>
        <move id="8" angle="-0.5514062777129709"/>
        <move id="9" angle="-49.36452328551725"/>
        <move id="10" angle="28.635436520179454"/>
        <move id="11" angle="-13.375790377061566"/>
        <move id="12" angle="-10.059805118320709"/>
        <move id="13" angle="-14.702144471338906"/>
        <move id="14" angle="-98.25720630336437"/>
        <move id="15" angle="-57.12092577879809"/>
        <move id="16" angle="57.92623763936396"/>
        <move id="17" angle="47.25889395118473"/>
        <move id="18" angle="102.25208850130676"/>
        <move id="19" angle="77.90961337467074"/>
        <move id="20" angle="10.005997002325202"/>
        <move id="21" angle="38.84299855041048"/>
    </slot>
</behavior>
