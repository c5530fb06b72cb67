<?xml version="1.0" encoding="utf-8"?>
<gait name="hand_gait" description="by hand: the engine defaults with 12 cm steps at 0.35 s a stride (0.51 m/s on MuJoCo, no noise)" task.name="walk" task.start_pose="standing_bent_knees" sim.engine="mujoco">
    <param name="period" value="0.35"/>
    <param name="step_length" value="0.12"/>
    <param name="step_height" value="0.025"/>
    <param name="hip_height" value="0.19"/>
    <param name="sway" value="4.0"/>
    <param name="sway_phase" value="0.0"/>
    <param name="double_support" value="0.1"/>
    <param name="lean" value="5.0"/>
    <param name="ankle_offset" value="0.0"/>
    <param name="width" value="0.0"/>
    <param name="arm_swing" value="10.0"/>
    <param name="arm_out" value="10.0"/>
    <param name="ramp" value="1.0"/>
    <param name="gyro_pitch" value="0.0"/>
    <param name="gyro_roll" value="0.0"/>
    <param name="steer" value="0.3"/>
    <param name="max_turn" value="10.0"/>
</gait>
