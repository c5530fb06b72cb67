<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.05757672070263218" task.switch_phase="0.6013606530616652" task.switch_slow="0.8736599590386853" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.11451500853377064">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.47499578828769984"/>
        <move id="rleg1" angle="-15.31020569245647"/>
        <move id="lleg2" angle="41.492684079677545"/>
        <move id="rleg2" angle="-7.443700714649429"/>
        <move id="lleg3" angle="-1.8155791238866055"/>
        <move id="rleg3" angle="74.04866439359719"/>
        <move id="lleg4" angle="-26.412891737881665"/>
        <move id="rleg4" angle="-107.42413771538641"/>
        <move id="lleg5" angle="62.96649393488358"/>
        <move id="rleg5" angle="62.77621724921676"/>
        <move id="lleg6" angle="-27.338644965639958"/>
        <move id="rleg6" angle="-6.136969831752429"/>
        <move id="larm1" angle="-109.25276856105364"/>
        <move id="rarm1" angle="-19.559566172957943"/>
        <move id="larm2" angle="57.11505821997075"/>
        <move id="rarm2" angle="-20.356684568133787"/>
        <move id="larm3" angle="-24.418016184873537"/>
        <move id="rarm3" angle="6.738219392979056"/>
        <move id="larm4" angle="-24.449589729993747"/>
        <move id="rarm4" angle="45.857804037784405"/>
    </slot>
    <slot delta="0.048746317436402696">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.3193720974949201"/>
        <move id="rleg1" angle="-13.097667464381864"/>
        <move id="lleg2" angle="10.281772336096523"/>
        <move id="rleg2" angle="-42.91898172712135"/>
        <move id="lleg3" angle="51.22945951463069"/>
        <move id="rleg3" angle="93.70058820744939"/>
        <move id="lleg4" angle="-42.001569197717565"/>
        <move id="rleg4" angle="-43.137623439526635"/>
        <move id="lleg5" angle="48.477216720568705"/>
        <move id="rleg5" angle="-14.571697668932345"/>
        <move id="lleg6" angle="4.782741915657155"/>
        <move id="rleg6" angle="22.126030865306944"/>
        <move id="larm1" angle="-69.71484259382021"/>
        <move id="rarm1" angle="-108.33122894623149"/>
        <move id="larm2" angle="60.51541133476648"/>
        <move id="rarm2" angle="-66.14103218555738"/>
        <move id="larm3" angle="0.4745431520675396"/>
        <move id="rarm3" angle="39.34760087322077"/>
        <move id="larm4" angle="-62.31237229571704"/>
        <move id="rarm4" angle="23.264166393737227"/>
    </slot>
    <slot delta="0.460388189156172">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.9994214116260665"/>
        <move id="rleg1" angle="0.998564094611325"/>
        <move id="lleg2" angle="11.949777687884506"/>
        <move id="rleg2" angle="-32.046652162184074"/>
        <move id="lleg3" angle="27.3830232953471"/>
        <move id="rleg3" angle="52.89003365054353"/>
        <move id="lleg4" angle="-18.95976994260849"/>
        <move id="rleg4" angle="-35.437136105042725"/>
        <move id="lleg5" angle="40.120383204057305"/>
        <move id="rleg5" angle="5.385230153067262"/>
        <move id="lleg6" angle="22.77630153013832"/>
        <move id="rleg6" angle="44.95726769342663"/>
        <move id="larm1" angle="-74.93312870335933"/>
        <move id="rarm1" angle="-104.81231616613603"/>
        <move id="larm2" angle="62.878236290454154"/>
        <move id="rarm2" angle="-50.48258932482426"/>
        <move id="larm3" angle="-79.9485474573487"/>
        <move id="rarm3" angle="81.84666819046551"/>
        <move id="larm4" angle="-47.04415606622263"/>
        <move id="rarm4" angle="5.598481619483535"/>
    </slot>
</behavior>
