<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.0647746319670542" task.switch_phase="0.727281588952256" task.switch_slow="0.9213699132305803" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.13144299750531616">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-2.981377122005334"/>
        <move id="rleg1" angle="-19.327538296921176"/>
        <move id="lleg2" angle="43.70104049036983"/>
        <move id="rleg2" angle="-0.38738556900047527"/>
        <move id="lleg3" angle="-5.251446931091413"/>
        <move id="rleg3" angle="66.83050711199073"/>
        <move id="lleg4" angle="-12.931180495496406"/>
        <move id="rleg4" angle="-107.18754118323689"/>
        <move id="lleg5" angle="53.1010475444536"/>
        <move id="rleg5" angle="66.20192036883674"/>
        <move id="lleg6" angle="-25.76549451135378"/>
        <move id="rleg6" angle="-16.260336999785913"/>
        <move id="larm1" angle="-108.50640299328442"/>
        <move id="rarm1" angle="-21.76897272849706"/>
        <move id="larm2" angle="61.63319316406451"/>
        <move id="rarm2" angle="-23.693274398405606"/>
        <move id="larm3" angle="-30.08124048883345"/>
        <move id="rarm3" angle="3.4849658018444316"/>
        <move id="larm4" angle="-15.989049538773855"/>
        <move id="rarm4" angle="51.17282417834856"/>
    </slot>
    <slot delta="0.05581252391772993">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-10.28017051877056"/>
        <move id="rleg1" angle="-6.742715765226258"/>
        <move id="lleg2" angle="15.909316746162837"/>
        <move id="rleg2" angle="-44.89432562774832"/>
        <move id="lleg3" angle="33.52954479359932"/>
        <move id="rleg3" angle="89.16776636112357"/>
        <move id="lleg4" angle="-53.195471672204555"/>
        <move id="rleg4" angle="-43.5115437183254"/>
        <move id="lleg5" angle="42.77591810492689"/>
        <move id="rleg5" angle="7.780991721360088"/>
        <move id="lleg6" angle="-0.3918103409591822"/>
        <move id="rleg6" angle="23.26281633529924"/>
        <move id="larm1" angle="-43.25580708452763"/>
        <move id="rarm1" angle="-108.0466340692671"/>
        <move id="larm2" angle="53.60283531561368"/>
        <move id="rarm2" angle="-70.06495104664646"/>
        <move id="larm3" angle="-11.696525010759146"/>
        <move id="rarm3" angle="30.221917408696715"/>
        <move id="larm4" angle="-59.50139903666998"/>
        <move id="rarm4" angle="26.2948035811559"/>
    </slot>
    <slot delta="0.46745693192175536">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.3261589349140834"/>
        <move id="rleg1" angle="-5.078018867347417"/>
        <move id="lleg2" angle="4.710836619415041"/>
        <move id="rleg2" angle="-36.13221419465278"/>
        <move id="lleg3" angle="29.586624678865697"/>
        <move id="rleg3" angle="65.1083053551794"/>
        <move id="lleg4" angle="-1.87115082841499"/>
        <move id="rleg4" angle="-44.82375744674127"/>
        <move id="lleg5" angle="50.33445595403656"/>
        <move id="rleg5" angle="-1.2149417118625365"/>
        <move id="lleg6" angle="17.49422801557172"/>
        <move id="rleg6" angle="43.62587157247302"/>
        <move id="larm1" angle="-70.31139090593356"/>
        <move id="rarm1" angle="-104.13383943466317"/>
        <move id="larm2" angle="54.99273881743342"/>
        <move id="rarm2" angle="-62.527421070417915"/>
        <move id="larm3" angle="-73.75982476387156"/>
        <move id="rarm3" angle="88.20905785319817"/>
        <move id="larm4" angle="-47.806940101788605"/>
        <move id="rarm4" angle="13.237191906962606"/>
    </slot>
</behavior>
