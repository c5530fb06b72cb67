<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.00302543615745215" task.switch_phase="0.19625339565939817" task.switch_slow="0.6577294984816255" task.switch_pace="0.19862377487221342" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.040290750028372777">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-30.319037122393617"/>
        <move id="3" angle="-0.052066625507123376"/>
        <move id="4" angle="22.56968942193646"/>
        <move id="5" angle="-4.717306653762307"/>
        <move id="6" angle="37.89640517742182"/>
        <move id="7" angle="59.141081038314226"/>
        <move id="8" angle="-71.0203899530278"/>
        <move id="9" angle="-103.41054541576595"/>
        <move id="10" angle="52.981479837742796"/>
        <move id="11" angle="26.954896293018216"/>
        <move id="12" angle="16.66267915140302"/>
        <move id="13" angle="-34.68239976428212"/>
        <move id="14" angle="-81.94196410884288"/>
        <move id="15" angle="-21.929457138859576"/>
        <move id="16" angle="84.750333760022"/>
        <move id="17" angle="24.911359555885795"/>
        <move id="18" angle="-5.310017249246911"/>
        <move id="19" angle="-17.879677937094318"/>
        <move id="20" angle="6.750580113421144"/>
        <move id="21" angle="13.965086222591857"/>
    </slot>
    <slot delta="0.040056856167351974">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-7.13199132313818"/>
        <move id="3" angle="-28.104596928409148"/>
        <move id="4" angle="-11.817926139217384"/>
        <move id="5" angle="11.825890758584805"/>
        <move id="6" angle="44.72101752956805"/>
        <move id="7" angle="84.55306410102818"/>
        <move id="8" angle="-55.639505518216865"/>
        <move id="9" angle="-24.511283840263076"/>
        <move id="10" angle="17.08506755289107"/>
        <move id="11" angle="-26.008049680619997"/>
        <move id="12" angle="-6.174145977497396"/>
        <move id="13" angle="10.731794502893397"/>
        <move id="14" angle="-71.04410112683458"/>
        <move id="15" angle="-118.9744782868134"/>
        <move id="16" angle="93.25538024957956"/>
        <move id="17" angle="57.00792330843547"/>
        <move id="18" angle="2.527500075951174"/>
        <move id="19" angle="37.11620107502264"/>
        <move id="20" angle="76.66169972641025"/>
        <move id="21" angle="30.437026293124532"/>
    </slot>
    <slot delta="0.34225274187799765">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.7377021462128184"/>
        <move id="3" angle="-0.11826861868273397"/>
        <move id="4" angle="10.65134023226863"/>
        <move id="5" angle="38.17522424679487"/>
        <move id="6" angle="19.999661914330012"/>
        <move id="7" angle="33.62896896434769"/>
        <move id="8" angle="-22.224544909019464"/>
        <move id="9" angle="-16.637345360865268"/>
        <move id="10" angle="57.08418896232373"/>
        <move id="11" angle="15.34277479049647"/>
        <move id="12" angle="-7.981040264812041"/>
        <move id="13" angle="-43.537663741723954"/>
        <move id="14" angle="-74.0455709061425"/>
        <move id="15" angle="-114.7890621112396"/>
        <move id="16" angle="24.717627140352736"/>
        <move id="17" angle="89.02056408297966"/>
        <move id="18" angle="92.59457363416584"/>
        <move id="19" angle="79.68589916661182"/>
        <move id="20" angle="2.75288764243777"/>
        <move id="21" angle="19.228785166713255"/>
    </slot>
</behavior>
