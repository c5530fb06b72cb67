<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.21131414431300105">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-9.861438644702886"/>
        <move id="3" angle="-23.40682010570858"/>
        <move id="4" angle="37.41737499724864"/>
        <move id="5" angle="-24.698813996247367"/>
        <move id="6" angle="22.033999604404833"/>
        <move id="7" angle="51.99101052695851"/>
        <move id="8" angle="-5.862236514200568"/>
        <move id="9" angle="-51.15127158112819"/>
        <move id="10" angle="43.10727714179101"/>
        <move id="11" angle="4.990744009921387"/>
        <move id="12" angle="6.85280937936313"/>
        <move id="13" angle="-41.33358041529333"/>
        <move id="14" angle="-97.32694335040401"/>
        <move id="15" angle="-57.04307676989862"/>
        <move id="16" angle="57.82088450147191"/>
        <move id="17" angle="65.3495232091143"/>
        <move id="18" angle="65.81154781526132"/>
        <move id="19" angle="27.14816319899807"/>
        <move id="20" angle="12.126075802063902"/>
        <move id="21" angle="57.483275236446254"/>
    </slot>
    <slot delta="0.04206082556157032">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-43.9247826946371"/>
        <move id="3" angle="-21.317864877721824"/>
        <move id="4" angle="7.236967055667002"/>
        <move id="5" angle="15.23022848806541"/>
        <move id="6" angle="48.39459015222881"/>
        <move id="7" angle="90.51589777751367"/>
        <move id="8" angle="-62.29650237061058"/>
        <move id="9" angle="-14.746611900296195"/>
        <move id="10" angle="43.50344000640672"/>
        <move id="11" angle="-18.22087925823769"/>
        <move id="12" angle="-14.81126046929182"/>
        <move id="13" angle="-31.80765972468554"/>
        <move id="14" angle="-98.8732679875728"/>
        <move id="15" angle="-94.17871391009925"/>
        <move id="16" angle="49.55776735584261"/>
        <move id="17" angle="46.34630947531161"/>
        <move id="18" angle="22.561088368655092"/>
        <move id="19" angle="60.96283034439002"/>
        <move id="20" angle="4.3034126149818945"/>
        <move id="21" angle="10.187918050633165"/>
    </slot>
    <slot delta="0.11944674288560697">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-11.29021823208043"/>
        <move id="3" angle="-18.09842665509055"/>
        <move id="4" angle="-6.948875375785793"/>
        <move id="5" angle="10.681975804483095"/>
        <move id="6" angle="28.79523097320739"/>
        <move id="7" angle="63.450279192694374"/>
        <move id="8" angle="-32.673046710915386"/>
        <move id="9" angle="-22.555796799982538"/>
        <move id="10" angle="17.32158059768579"/>
        <move id="11" angle="-23.142484114278442"/>
        <move id="12" angle="-0.7652207730110216"/>
        <move id="13" angle="-36.387284659794226"/>
        <move id="14" angle="-94.59597103759292"/>
        <move id="15" angle="-58.48276156025629"/>
        <move id="16" angle="34.28550719075461"/>
        <move id="17" angle="48.74097632677575"/>
        <move id="18" angle="107.96603820918563"/>
        <move id="19" angle="72.1270822474461"/>
        <move id="20" angle="14.490321145679136"/>
        <move id="21" angle="51.52568641187369"/>
    </slot>
</behavior>
