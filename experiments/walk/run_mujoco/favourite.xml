<?xml version="1.0" encoding="utf-8"?>
<gait name="favourite" description="nao-lab CMA-ES walk: pycma's mean" robot.type_id="0" task.name="walk" sim.engine="mujoco" task.start_pose="standing_bent_knees" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005">
    <param name="period" value="0.27696822711761654"/>
    <param name="step_length" value="0.1446337745021669"/>
    <param name="step_height" value="0.04345455810387258"/>
    <param name="hip_height" value="0.16961399087999648"/>
    <param name="sway" value="2.382935212640718"/>
    <param name="sway_phase" value="0.1453559156533721"/>
    <param name="double_support" value="0.041822100052122654"/>
    <param name="lean" value="3.9027204066745806"/>
    <param name="ankle_offset" value="2.377528115443802"/>
    <param name="width" value="-3.656022787688926"/>
    <param name="arm_swing" value="0.0010416468246456508"/>
    <param name="arm_out" value="23.235015606822373"/>
    <param name="ramp" value="0.4808691242308102"/>
    <param name="gyro_pitch" value="0.0037167938458362304"/>
    <param name="gyro_roll" value="0.014299017185120375"/>
    <param name="steer" value="0.6385585079375858"/>
    <param name="max_turn" value="16.286090080381953"/>
</gait>
