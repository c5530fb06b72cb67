<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.11134137130060634">
        <move id="lleg1" angle="-16.49826239336375"/>
        <move id="rleg1" angle="-16.49826239336375"/>
        <move id="lleg2" angle="39.98818701919112"/>
        <move id="rleg2" angle="-39.98818701919112"/>
        <move id="lleg3" angle="11.662176654828162"/>
        <move id="rleg3" angle="11.662176654828162"/>
        <move id="lleg4" angle="-23.08199155093037"/>
        <move id="rleg4" angle="-23.08199155093037"/>
        <move id="lleg5" angle="-28.35061081035103"/>
        <move id="rleg5" angle="-28.35061081035103"/>
        <move id="lleg6" angle="-24.728668148099853"/>
        <move id="rleg6" angle="24.728668148099853"/>
        <move id="larm1" angle="-112.59329350649166"/>
        <move id="rarm1" angle="-112.59329350649166"/>
        <move id="larm2" angle="89.82144773988787"/>
        <move id="rarm2" angle="-89.82144773988787"/>
        <move id="larm3" angle="-30.006909419252437"/>
        <move id="rarm3" angle="30.006909419252437"/>
        <move id="larm4" angle="-35.26826036676442"/>
        <move id="rarm4" angle="35.26826036676442"/>
    </slot>
    <slot delta="0.06169730522414795">
        <move id="lleg1" angle="-57.93228708285705"/>
        <move id="rleg1" angle="-57.93228708285705"/>
        <move id="lleg2" angle="29.80269305489685"/>
        <move id="rleg2" angle="-29.80269305489685"/>
        <move id="lleg3" angle="92.79278876098975"/>
        <move id="rleg3" angle="92.79278876098975"/>
        <move id="lleg4" angle="-52.52967647695171"/>
        <move id="rleg4" angle="-52.52967647695171"/>
        <move id="lleg5" angle="67.90917803020638"/>
        <move id="rleg5" angle="67.90917803020638"/>
        <move id="lleg6" angle="-26.292043149328038"/>
        <move id="rleg6" angle="26.292043149328038"/>
        <move id="larm1" angle="41.76194983388393"/>
        <move id="rarm1" angle="41.76194983388393"/>
        <move id="larm2" angle="94.75680935757597"/>
        <move id="rarm2" angle="-94.75680935757597"/>
        <move id="larm3" angle="51.69422971446956"/>
        <move id="rarm3" angle="-51.69422971446956"/>
        <move id="larm4" angle="-39.35183618210718"/>
        <move id="rarm4" angle="39.35183618210718"/>
    </slot>
    <slot delta="0.060034179118501126">
        <move id="lleg1" angle="-40.379991993649206"/>
        <move id="rleg1" angle="-40.379991993649206"/>
        <move id="lleg2" angle="43.91144395386674"/>
        <move id="rleg2" angle="-43.91144395386674"/>
        <move id="lleg3" angle="24.455208289664554"/>
        <move id="rleg3" angle="24.455208289664554"/>
        <move id="lleg4" angle="-78.33556106437672"/>
        <move id="rleg4" angle="-78.33556106437672"/>
        <move id="lleg5" angle="67.05412980007966"/>
        <move id="rleg5" angle="67.05412980007966"/>
        <move id="lleg6" angle="12.931648779270361"/>
        <move id="rleg6" angle="-12.931648779270361"/>
        <move id="larm1" angle="-27.54935242753315"/>
        <move id="rarm1" angle="-27.54935242753315"/>
        <move id="larm2" angle="34.574296831381155"/>
        <move id="rarm2" angle="-34.574296831381155"/>
        <move id="larm3" angle="-81.92764783570405"/>
        <move id="rarm3" angle="81.92764783570405"/>
        <move id="larm4" angle="-82.31557936849117"/>
        <move id="rarm4" angle="82.31557936849117"/>
    </slot>
    <slot delta="0.3095585847632236">
        <move id="lleg1" angle="-59.171692013397454"/>
        <move id="rleg1" angle="-59.171692013397454"/>
        <move id="lleg2" angle="-22.788068660463534"/>
        <move id="rleg2" angle="22.788068660463534"/>
        <move id="lleg3" angle="88.70085257617848"/>
        <move id="rleg3" angle="88.70085257617848"/>
        <move id="lleg4" angle="-8.413674043993499"/>
        <move id="rleg4" angle="-8.413674043993499"/>
        <move id="lleg5" angle="-12.098190667294723"/>
        <move id="rleg5" angle="-12.098190667294723"/>
        <move id="lleg6" angle="-36.58385022690901"/>
        <move id="rleg6" angle="36.58385022690901"/>
        <move id="larm1" angle="62.740512441124636"/>
        <move id="rarm1" angle="62.740512441124636"/>
        <move id="larm2" angle="72.24966449249268"/>
        <move id="rarm2" angle="-72.24966449249268"/>
        <move id="larm3" angle="-2.4338081190708607"/>
        <move id="rarm3" angle="2.4338081190708607"/>
        <move id="larm4" angle="-2.7372037864486884"/>
        <move id="rarm4" angle="2.7372037864486884"/>
    </slot>
    <slot delta="0.15793946852001917">
        <move id="lleg1" angle="-52.76878916094957"/>
        <move id="rleg1" angle="-52.76878916094957"/>
        <move id="lleg2" angle="43.850247504035536"/>
        <move id="rleg2" angle="-43.850247504035536"/>
        <move id="lleg3" angle="55.69254441864955"/>
        <move id="rleg3" angle="55.69254441864955"/>
        <move id="lleg4" angle="-129.2917496668598"/>
        <move id="rleg4" angle="-129.2917496668598"/>
        <move id="lleg5" angle="3.737040240337304"/>
        <move id="rleg5" angle="3.737040240337304"/>
        <move id="lleg6" angle="-38.736149465690836"/>
        <move id="rleg6" angle="38.736149465690836"/>
        <move id="larm1" angle="-80.49246239892128"/>
        <move id="rarm1" angle="-80.49246239892128"/>
        <move id="larm2" angle="92.00576182403539"/>
        <move id="rarm2" angle="-92.00576182403539"/>
        <move id="larm3" angle="-45.05846489664053"/>
        <move id="rarm3" angle="45.05846489664053"/>
        <move id="larm4" angle="-0.7004517263735721"/>
        <move id="rarm4" angle="0.7004517263735721"/>
    </slot>
</behavior>
