<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.00302543615745215" task.switch_phase="0.19625339565939817" task.switch_slow="0.6577294984816255" task.switch_pace="0.19862377487221342" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.040290750028372777">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-30.319037122393617"/>
        <move id="rleg1" angle="-0.052066625507123376"/>
        <move id="lleg2" angle="22.56968942193646"/>
        <move id="rleg2" angle="4.717306653762307"/>
        <move id="lleg3" angle="37.89640517742182"/>
        <move id="rleg3" angle="59.141081038314226"/>
        <move id="lleg4" angle="-71.0203899530278"/>
        <move id="rleg4" angle="-103.41054541576595"/>
        <move id="lleg5" angle="52.981479837742796"/>
        <move id="rleg5" angle="26.954896293018216"/>
        <move id="lleg6" angle="16.66267915140302"/>
        <move id="rleg6" angle="34.68239976428212"/>
        <move id="larm1" angle="-81.94196410884288"/>
        <move id="rarm1" angle="-21.929457138859576"/>
        <move id="larm2" angle="84.750333760022"/>
        <move id="rarm2" angle="-24.911359555885795"/>
        <move id="larm3" angle="5.310017249246911"/>
        <move id="rarm3" angle="-17.879677937094318"/>
        <move id="larm4" angle="-6.750580113421144"/>
        <move id="rarm4" angle="13.965086222591857"/>
    </slot>
    <slot delta="0.040056856167351974">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-7.13199132313818"/>
        <move id="rleg1" angle="-28.104596928409148"/>
        <move id="lleg2" angle="-11.817926139217384"/>
        <move id="rleg2" angle="-11.825890758584805"/>
        <move id="lleg3" angle="44.72101752956805"/>
        <move id="rleg3" angle="84.55306410102818"/>
        <move id="lleg4" angle="-55.639505518216865"/>
        <move id="rleg4" angle="-24.511283840263076"/>
        <move id="lleg5" angle="17.08506755289107"/>
        <move id="rleg5" angle="-26.008049680619997"/>
        <move id="lleg6" angle="-6.174145977497396"/>
        <move id="rleg6" angle="-10.731794502893397"/>
        <move id="larm1" angle="-71.04410112683458"/>
        <move id="rarm1" angle="-118.9744782868134"/>
        <move id="larm2" angle="93.25538024957956"/>
        <move id="rarm2" angle="-57.00792330843547"/>
        <move id="larm3" angle="-2.527500075951174"/>
        <move id="rarm3" angle="37.11620107502264"/>
        <move id="larm4" angle="-76.66169972641025"/>
        <move id="rarm4" angle="30.437026293124532"/>
    </slot>
    <slot delta="0.34225274187799765">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.7377021462128184"/>
        <move id="rleg1" angle="-0.11826861868273397"/>
        <move id="lleg2" angle="10.65134023226863"/>
        <move id="rleg2" angle="-38.17522424679487"/>
        <move id="lleg3" angle="19.999661914330012"/>
        <move id="rleg3" angle="33.62896896434769"/>
        <move id="lleg4" angle="-22.224544909019464"/>
        <move id="rleg4" angle="-16.637345360865268"/>
        <move id="lleg5" angle="57.08418896232373"/>
        <move id="rleg5" angle="15.34277479049647"/>
        <move id="lleg6" angle="-7.981040264812041"/>
        <move id="rleg6" angle="43.537663741723954"/>
        <move id="larm1" angle="-74.0455709061425"/>
        <move id="rarm1" angle="-114.7890621112396"/>
        <move id="larm2" angle="24.717627140352736"/>
        <move id="rarm2" angle="-89.02056408297966"/>
        <move id="larm3" angle="-92.59457363416584"/>
        <move id="rarm3" angle="79.68589916661182"/>
        <move id="larm4" angle="-2.75288764243777"/>
        <move id="rarm4" angle="19.228785166713255"/>
    </slot>
</behavior>
