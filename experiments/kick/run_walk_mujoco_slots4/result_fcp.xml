<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.09066403559040657" task.switch_phase="0.44727198137463875" task.switch_slow="0.9890273640482228" task.switch_pace="0.12061299653243539" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.08491201939889398">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-20.44098137128362"/>
        <move id="3" angle="-24.852459478063093"/>
        <move id="4" angle="26.933139285116376"/>
        <move id="5" angle="-12.243328054781024"/>
        <move id="6" angle="-0.2226470396908522"/>
        <move id="7" angle="17.849835618474206"/>
        <move id="8" angle="-32.073853383342325"/>
        <move id="9" angle="-115.28964808405233"/>
        <move id="10" angle="70.1037104787134"/>
        <move id="11" angle="59.64615817160991"/>
        <move id="12" angle="4.810370709062589"/>
        <move id="13" angle="-43.0748377967347"/>
        <move id="14" angle="-73.87308992746961"/>
        <move id="15" angle="-27.420932286666478"/>
        <move id="16" angle="72.70821802078639"/>
        <move id="17" angle="0.11091968483194137"/>
        <move id="18" angle="-30.874929081227364"/>
        <move id="19" angle="-17.19945795396001"/>
        <move id="20" angle="30.956505680594283"/>
        <move id="21" angle="26.267339709618057"/>
    </slot>
    <slot delta="0.10251511448548178">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-7.700195397881906"/>
        <move id="3" angle="-5.311941142375346"/>
        <move id="4" angle="37.66145739693465"/>
        <move id="5" angle="12.125161207496404"/>
        <move id="6" angle="49.475705296114356"/>
        <move id="7" angle="90.2254854381641"/>
        <move id="8" angle="-91.77445042784439"/>
        <move id="9" angle="-32.76075223299434"/>
        <move id="10" angle="26.104547353470615"/>
        <move id="11" angle="-31.370766155650713"/>
        <move id="12" angle="14.419108861006208"/>
        <move id="13" angle="-2.3976897142527847"/>
        <move id="14" angle="-113.51034833428193"/>
        <move id="15" angle="-117.4940163726646"/>
        <move id="16" angle="86.2812731995051"/>
        <move id="17" angle="75.83689929747095"/>
        <move id="18" angle="28.459533469310372"/>
        <move id="19" angle="67.83677738552575"/>
        <move id="20" angle="77.79722162912127"/>
        <move id="21" angle="54.86908385763912"/>
    </slot>
    <slot delta="0.040387626441270925">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-0.7114305730912207"/>
        <move id="3" angle="-21.004667767073276"/>
        <move id="4" angle="3.819107705450861"/>
        <move id="5" angle="33.92903958204761"/>
        <move id="6" angle="9.001659264698135"/>
        <move id="7" angle="59.96574746987432"/>
        <move id="8" angle="0.8965037191969856"/>
        <move id="9" angle="-8.791010109356655"/>
        <move id="10" angle="42.78239288900522"/>
        <move id="11" angle="29.44635139521327"/>
        <move id="12" angle="-34.23045915889059"/>
        <move id="13" angle="-15.472415240617085"/>
        <move id="14" angle="-86.86612961511129"/>
        <move id="15" angle="-110.2896771772877"/>
        <move id="16" angle="42.73183878211329"/>
        <move id="17" angle="29.481331260573057"/>
        <move id="18" angle="66.52429142429034"/>
        <move id="19" angle="114.79126555764526"/>
        <move id="20" angle="40.16986208428649"/>
        <move id="21" angle="28.226787522587383"/>
    </slot>
    <slot delta="0.04190624209842367">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-28.76211339126503"/>
        <move id="3" angle="-0.9779436876539904"/>
        <move id="4" angle="20.264983792466488"/>
        <move id="5" angle="14.37752466362732"/>
        <move id="6" angle="26.689017362473965"/>
        <move id="7" angle="19.04220849909936"/>
        <move id="8" angle="-32.094367460825765"/>
        <move id="9" angle="-35.39908506393169"/>
        <move id="10" angle="71.92198638412795"/>
        <move id="11" angle="3.195865359918443"/>
        <move id="12" angle="10.331934922387816"/>
        <move id="13" angle="-34.692913790846504"/>
        <move id="14" angle="-36.375767621306295"/>
        <move id="15" angle="-118.46364643979226"/>
        <move id="16" angle="61.168835955798485"/>
        <move id="17" angle="94.0133973851434"/>
        <move id="18" angle="88.28448167644152"/>
        <move id="19" angle="59.50188307394093"/>
        <move id="20" angle="22.64139159761094"/>
        <move id="21" angle="55.919609152642614"/>
    </slot>
</behavior>
