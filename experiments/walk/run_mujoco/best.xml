<?xml version="1.0" encoding="utf-8"?>
<gait name="best" description="nao-lab CMA-ES walk: the best candidate sampled" robot.type_id="0" task.name="walk" sim.engine="mujoco" task.start_pose="standing_bent_knees" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005">
    <param name="period" value="0.27954262003342817"/>
    <param name="step_length" value="0.14567951382269606"/>
    <param name="step_height" value="0.04336390202441355"/>
    <param name="hip_height" value="0.1696001510649977"/>
    <param name="sway" value="2.0254549949657803"/>
    <param name="sway_phase" value="0.146140966343859"/>
    <param name="double_support" value="0.03986769328053527"/>
    <param name="lean" value="4.849361165179259"/>
    <param name="ankle_offset" value="2.46433094747578"/>
    <param name="width" value="-3.8921265035241337"/>
    <param name="arm_swing" value="0.048972756925881114"/>
    <param name="arm_out" value="23.283299059190437"/>
    <param name="ramp" value="0.5607044070445506"/>
    <param name="gyro_pitch" value="0.0053448465477025225"/>
    <param name="gyro_roll" value="0.012031588615930192"/>
    <param name="steer" value="0.5995395788310266"/>
    <param name="max_turn" value="16.33479140450933"/>
</gait>
