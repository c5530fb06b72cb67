<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.03455838689734297" task.switch_phase="0.2539256804734602" task.switch_slow="1.1999989080316502" task.switch_pace="0.1807145768079573" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="linear">
    <slot delta="0.04430575049936683">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-35.11730104636612"/>
        <move id="rleg1" angle="-8.316034724909905"/>
        <move id="lleg2" angle="13.407338579430451"/>
        <move id="rleg2" angle="19.847138656982622"/>
        <move id="lleg3" angle="31.076526736662665"/>
        <move id="rleg3" angle="39.181521087359755"/>
        <move id="lleg4" angle="-48.746794014366756"/>
        <move id="rleg4" angle="-129.9351862623367"/>
        <move id="lleg5" angle="64.40376066059763"/>
        <move id="rleg5" angle="46.198013452152466"/>
        <move id="lleg6" angle="6.378826136080278"/>
        <move id="rleg6" angle="-7.997675127713698"/>
        <move id="larm1" angle="-83.4039290921174"/>
        <move id="rarm1" angle="-43.71362289910245"/>
        <move id="larm2" angle="35.87809238958063"/>
        <move id="rarm2" angle="-11.181508241997804"/>
        <move id="larm3" angle="-18.86717322852256"/>
        <move id="rarm3" angle="46.1804926482126"/>
        <move id="larm4" angle="-52.56922764505518"/>
        <move id="rarm4" angle="85.57280043906835"/>
    </slot>
    <slot delta="0.04056195358942284">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.9480228846441179"/>
        <move id="rleg1" angle="-5.196057110002265"/>
        <move id="lleg2" angle="11.057358197241264"/>
        <move id="rleg2" angle="-0.2747151896079103"/>
        <move id="lleg3" angle="7.612373035335713"/>
        <move id="rleg3" angle="96.6206175749281"/>
        <move id="lleg4" angle="-4.257417045805099"/>
        <move id="rleg4" angle="-13.910327162247427"/>
        <move id="lleg5" angle="45.12218558756929"/>
        <move id="rleg5" angle="30.234411430375914"/>
        <move id="lleg6" angle="5.376762045286462"/>
        <move id="rleg6" angle="25.980572477471036"/>
        <move id="larm1" angle="-76.99433247468961"/>
        <move id="rarm1" angle="-102.09184218144513"/>
        <move id="larm2" angle="47.2126311486831"/>
        <move id="rarm2" angle="-54.83004358910564"/>
        <move id="larm3" angle="-19.797541694207787"/>
        <move id="rarm3" angle="-4.697274436602717"/>
        <move id="larm4" angle="-48.724594202104385"/>
        <move id="rarm4" angle="63.79755620264616"/>
    </slot>
    <slot delta="0.040292242571944144">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-21.99356519948288"/>
        <move id="rleg1" angle="-21.34313253253554"/>
        <move id="lleg2" angle="17.084668576090813"/>
        <move id="rleg2" angle="-32.299937413515416"/>
        <move id="lleg3" angle="-17.077887237370813"/>
        <move id="rleg3" angle="47.31509690706133"/>
        <move id="lleg4" angle="-31.645044903302654"/>
        <move id="rleg4" angle="-31.931680894930928"/>
        <move id="lleg5" angle="68.91850671266317"/>
        <move id="rleg5" angle="21.185073476961307"/>
        <move id="lleg6" angle="-1.6617001914838383"/>
        <move id="rleg6" angle="11.664189878336236"/>
        <move id="larm1" angle="-29.974684478695167"/>
        <move id="rarm1" angle="-91.76945162805698"/>
        <move id="larm2" angle="48.00318035793846"/>
        <move id="rarm2" angle="-35.88855248723038"/>
        <move id="larm3" angle="-92.37477228156716"/>
        <move id="rarm3" angle="63.06532345351454"/>
        <move id="larm4" angle="-82.4178510875022"/>
        <move id="rarm4" angle="42.50524502439336"/>
    </slot>
</behavior>
