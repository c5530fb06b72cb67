<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.011193047192265288" task.switch_phase="0.22686852097134658" task.switch_slow="0.9854993442308735" task.switch_pace="0.184028940849087" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.04323529957984095">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-38.73931486723456"/>
        <move id="rleg1" angle="-10.548724688829317"/>
        <move id="lleg2" angle="18.17834659510935"/>
        <move id="rleg2" angle="24.063938385048957"/>
        <move id="lleg3" angle="33.80421646238425"/>
        <move id="rleg3" angle="38.566516677012956"/>
        <move id="lleg4" angle="-34.72367733547178"/>
        <move id="rleg4" angle="-109.88872648186477"/>
        <move id="lleg5" angle="62.58716794585447"/>
        <move id="rleg5" angle="44.28376645765588"/>
        <move id="lleg6" angle="9.640293031781262"/>
        <move id="rleg6" angle="-4.239435613726499"/>
        <move id="larm1" angle="-80.29637025110429"/>
        <move id="rarm1" angle="-64.32630744854305"/>
        <move id="larm2" angle="29.48450657279044"/>
        <move id="rarm2" angle="-18.35925433379667"/>
        <move id="larm3" angle="-15.380988901706552"/>
        <move id="rarm3" angle="30.98114691278395"/>
        <move id="larm4" angle="-61.26733980803699"/>
        <move id="rarm4" angle="84.32758133925421"/>
    </slot>
    <slot delta="0.04000527359877899">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-8.558624923106734"/>
        <move id="rleg1" angle="0.8611949037925655"/>
        <move id="lleg2" angle="26.078679798939255"/>
        <move id="rleg2" angle="-13.159625254693161"/>
        <move id="lleg3" angle="6.888393088638419"/>
        <move id="rleg3" angle="97.46638107644743"/>
        <move id="lleg4" angle="0.9731071049270668"/>
        <move id="rleg4" angle="-8.280388621089074"/>
        <move id="lleg5" angle="39.34907027969383"/>
        <move id="rleg5" angle="29.74510000560329"/>
        <move id="lleg6" angle="-1.3974163861639113"/>
        <move id="rleg6" angle="32.821004041953195"/>
        <move id="larm1" angle="-68.11507779047315"/>
        <move id="rarm1" angle="-119.78872138006979"/>
        <move id="larm2" angle="31.380595838166347"/>
        <move id="rarm2" angle="-74.20259512242146"/>
        <move id="larm3" angle="-23.72328952108073"/>
        <move id="rarm3" angle="-2.2286123903966804"/>
        <move id="larm4" angle="-42.887303023677745"/>
        <move id="rarm4" angle="66.76928304751885"/>
    </slot>
    <slot delta="0.08234511879713999">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-13.22161484931149"/>
        <move id="rleg1" angle="-20.54625858360695"/>
        <move id="lleg2" angle="-24.570957970120656"/>
        <move id="rleg2" angle="-44.11446660333397"/>
        <move id="lleg3" angle="-15.23690377978746"/>
        <move id="rleg3" angle="30.75253363792367"/>
        <move id="lleg4" angle="-28.119984527898644"/>
        <move id="rleg4" angle="-13.630833876294119"/>
        <move id="lleg5" angle="74.36484208736466"/>
        <move id="rleg5" angle="20.602123679892493"/>
        <move id="lleg6" angle="-5.458646748819195"/>
        <move id="rleg6" angle="24.03690151661663"/>
        <move id="larm1" angle="-45.67059429334461"/>
        <move id="rarm1" angle="-81.76305395116688"/>
        <move id="larm2" angle="47.68989753414206"/>
        <move id="rarm2" angle="-37.94329990251582"/>
        <move id="larm3" angle="-117.19420174904437"/>
        <move id="rarm3" angle="61.83555632146154"/>
        <move id="larm4" angle="-72.06921389106438"/>
        <move id="rarm4" angle="50.57978130539535"/>
    </slot>
</behavior>
