<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.0647746319670542" task.switch_phase="0.727281588952256" task.switch_slow="0.9213699132305803" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.13144299750531616">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-2.981377122005334"/>
        <move id="3" angle="-19.327538296921176"/>
        <move id="4" angle="43.70104049036983"/>
        <move id="5" angle="0.38738556900047527"/>
        <move id="6" angle="-5.251446931091413"/>
        <move id="7" angle="66.83050711199073"/>
        <move id="8" angle="-12.931180495496406"/>
        <move id="9" angle="-107.18754118323689"/>
        <move id="10" angle="53.1010475444536"/>
        <move id="11" angle="66.20192036883674"/>
        <move id="12" angle="-25.76549451135378"/>
        <move id="13" angle="16.260336999785913"/>
        <move id="14" angle="-108.50640299328442"/>
        <move id="15" angle="-21.76897272849706"/>
        <move id="16" angle="61.63319316406451"/>
        <move id="17" angle="23.693274398405606"/>
        <move id="18" angle="30.08124048883345"/>
        <move id="19" angle="3.4849658018444316"/>
        <move id="20" angle="15.989049538773855"/>
        <move id="21" angle="51.17282417834856"/>
    </slot>
    <slot delta="0.05581252391772993">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-10.28017051877056"/>
        <move id="3" angle="-6.742715765226258"/>
        <move id="4" angle="15.909316746162837"/>
        <move id="5" angle="44.89432562774832"/>
        <move id="6" angle="33.52954479359932"/>
        <move id="7" angle="89.16776636112357"/>
        <move id="8" angle="-53.195471672204555"/>
        <move id="9" angle="-43.5115437183254"/>
        <move id="10" angle="42.77591810492689"/>
        <move id="11" angle="7.780991721360088"/>
        <move id="12" angle="-0.3918103409591822"/>
        <move id="13" angle="-23.26281633529924"/>
        <move id="14" angle="-43.25580708452763"/>
        <move id="15" angle="-108.0466340692671"/>
        <move id="16" angle="53.60283531561368"/>
        <move id="17" angle="70.06495104664646"/>
        <move id="18" angle="11.696525010759146"/>
        <move id="19" angle="30.221917408696715"/>
        <move id="20" angle="59.50139903666998"/>
        <move id="21" angle="26.2948035811559"/>
    </slot>
    <slot delta="0.46745693192175536">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.3261589349140834"/>
        <move id="3" angle="-5.078018867347417"/>
        <move id="4" angle="4.710836619415041"/>
        <move id="5" angle="36.13221419465278"/>
        <move id="6" angle="29.586624678865697"/>
        <move id="7" angle="65.1083053551794"/>
        <move id="8" angle="-1.87115082841499"/>
        <move id="9" angle="-44.82375744674127"/>
        <move id="10" angle="50.33445595403656"/>
        <move id="11" angle="-1.2149417118625365"/>
        <move id="12" angle="17.49422801557172"/>
        <move id="13" angle="-43.62587157247302"/>
        <move id="14" angle="-70.31139090593356"/>
        <move id="15" angle="-104.13383943466317"/>
        <move id="16" angle="54.99273881743342"/>
        <move id="17" angle="62.527421070417915"/>
        <move id="18" angle="73.75982476387156"/>
        <move id="19" angle="88.20905785319817"/>
        <move id="20" angle="47.806940101788605"/>
        <move id="21" angle="13.237191906962606"/>
    </slot>
</behavior>
