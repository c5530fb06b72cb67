<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.011193047192265288" task.switch_phase="0.22686852097134658" task.switch_slow="0.9854993442308735" task.switch_pace="0.184028940849087" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.04323529957984095">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-38.73931486723456"/>
        <move id="3" angle="-10.548724688829317"/>
        <move id="4" angle="18.17834659510935"/>
        <move id="5" angle="-24.063938385048957"/>
        <move id="6" angle="33.80421646238425"/>
        <move id="7" angle="38.566516677012956"/>
        <move id="8" angle="-34.72367733547178"/>
        <move id="9" angle="-109.88872648186477"/>
        <move id="10" angle="62.58716794585447"/>
        <move id="11" angle="44.28376645765588"/>
        <move id="12" angle="9.640293031781262"/>
        <move id="13" angle="4.239435613726499"/>
        <move id="14" angle="-80.29637025110429"/>
        <move id="15" angle="-64.32630744854305"/>
        <move id="16" angle="29.48450657279044"/>
        <move id="17" angle="18.35925433379667"/>
        <move id="18" angle="15.380988901706552"/>
        <move id="19" angle="30.98114691278395"/>
        <move id="20" angle="61.26733980803699"/>
        <move id="21" angle="84.32758133925421"/>
    </slot>
    <slot delta="0.04000527359877899">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-8.558624923106734"/>
        <move id="3" angle="0.8611949037925655"/>
        <move id="4" angle="26.078679798939255"/>
        <move id="5" angle="13.159625254693161"/>
        <move id="6" angle="6.888393088638419"/>
        <move id="7" angle="97.46638107644743"/>
        <move id="8" angle="0.9731071049270668"/>
        <move id="9" angle="-8.280388621089074"/>
        <move id="10" angle="39.34907027969383"/>
        <move id="11" angle="29.74510000560329"/>
        <move id="12" angle="-1.3974163861639113"/>
        <move id="13" angle="-32.821004041953195"/>
        <move id="14" angle="-68.11507779047315"/>
        <move id="15" angle="-119.78872138006979"/>
        <move id="16" angle="31.380595838166347"/>
        <move id="17" angle="74.20259512242146"/>
        <move id="18" angle="23.72328952108073"/>
        <move id="19" angle="-2.2286123903966804"/>
        <move id="20" angle="42.887303023677745"/>
        <move id="21" angle="66.76928304751885"/>
    </slot>
    <slot delta="0.08234511879713999">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-13.22161484931149"/>
        <move id="3" angle="-20.54625858360695"/>
        <move id="4" angle="-24.570957970120656"/>
        <move id="5" angle="44.11446660333397"/>
        <move id="6" angle="-15.23690377978746"/>
        <move id="7" angle="30.75253363792367"/>
        <move id="8" angle="-28.119984527898644"/>
        <move id="9" angle="-13.630833876294119"/>
        <move id="10" angle="74.36484208736466"/>
        <move id="11" angle="20.602123679892493"/>
        <move id="12" angle="-5.458646748819195"/>
        <move id="13" angle="-24.03690151661663"/>
        <move id="14" angle="-45.67059429334461"/>
        <move id="15" angle="-81.76305395116688"/>
        <move id="16" angle="47.68989753414206"/>
        <move id="17" angle="37.94329990251582"/>
        <move id="18" angle="117.19420174904437"/>
        <move id="19" angle="61.83555632146154"/>
        <move id="20" angle="72.06921389106438"/>
        <move id="21" angle="50.57978130539535"/>
    </slot>
</behavior>
