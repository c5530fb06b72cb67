<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="simspark" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.024471468696049003" task.switch_phase="0.23807742243334842" task.switch_slow="1.126079569686291" task.switch_pace="0.16052038192689114" behaviour.profile="linear">
    <slot delta="0.0441390412779969">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-31.135878538249457"/>
        <move id="rleg1" angle="-1.646506402142876"/>
        <move id="lleg2" angle="19.601453023934326"/>
        <move id="rleg2" angle="14.830783470462997"/>
        <move id="lleg3" angle="26.43154706955012"/>
        <move id="rleg3" angle="36.31805300587559"/>
        <move id="lleg4" angle="-36.31720367031997"/>
        <move id="rleg4" angle="-125.66512060677502"/>
        <move id="lleg5" angle="57.92686137802174"/>
        <move id="rleg5" angle="47.200748586830834"/>
        <move id="lleg6" angle="9.95682547202523"/>
        <move id="rleg6" angle="-7.824520729177408"/>
        <move id="larm1" angle="-84.92919026988469"/>
        <move id="rarm1" angle="-39.60538999882096"/>
        <move id="larm2" angle="42.108190382430244"/>
        <move id="rarm2" angle="-8.264650745207483"/>
        <move id="larm3" angle="-32.36346545702963"/>
        <move id="rarm3" angle="36.988762365432656"/>
        <move id="larm4" angle="-57.51740976010179"/>
        <move id="rarm4" angle="86.54586454558492"/>
    </slot>
    <slot delta="0.04027870702734871">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.0385187863251701"/>
        <move id="rleg1" angle="0.9970905961007261"/>
        <move id="lleg2" angle="13.360722421849708"/>
        <move id="rleg2" angle="-7.668272069829676"/>
        <move id="lleg3" angle="6.11043345343619"/>
        <move id="rleg3" angle="96.04414543304259"/>
        <move id="lleg4" angle="-3.476924799410341"/>
        <move id="rleg4" angle="0.09355284192147195"/>
        <move id="lleg5" angle="43.675036033455505"/>
        <move id="rleg5" angle="35.36125731289488"/>
        <move id="lleg6" angle="4.0048708062215965"/>
        <move id="rleg6" angle="28.85371977891939"/>
        <move id="larm1" angle="-92.21296569517042"/>
        <move id="rarm1" angle="-97.75253044227631"/>
        <move id="larm2" angle="28.932515478035423"/>
        <move id="rarm2" angle="-61.82105120101296"/>
        <move id="larm3" angle="-30.59979803384244"/>
        <move id="rarm3" angle="-7.589473811046076"/>
        <move id="larm4" angle="-41.55914735171328"/>
        <move id="rarm4" angle="73.03169363419133"/>
    </slot>
    <slot delta="0.05648608937828555">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-15.60591283268537"/>
        <move id="rleg1" angle="-24.897449510520424"/>
        <move id="lleg2" angle="19.382916138895368"/>
        <move id="rleg2" angle="-33.41859397040693"/>
        <move id="lleg3" angle="-12.570271324864294"/>
        <move id="rleg3" angle="40.71061890442709"/>
        <move id="lleg4" angle="-22.583880967028463"/>
        <move id="rleg4" angle="-32.694938210467875"/>
        <move id="lleg5" angle="73.71847416707578"/>
        <move id="rleg5" angle="14.698130449969554"/>
        <move id="lleg6" angle="6.031665975938893"/>
        <move id="rleg6" angle="11.525313498626005"/>
        <move id="larm1" angle="-35.508473997501774"/>
        <move id="rarm1" angle="-102.54662756694256"/>
        <move id="larm2" angle="52.300921406731696"/>
        <move id="rarm2" angle="-49.97300442121465"/>
        <move id="larm3" angle="-102.39239166033343"/>
        <move id="rarm3" angle="72.53279283260966"/>
        <move id="larm4" angle="-78.82811668950468"/>
        <move id="rarm4" angle="44.36765032189803"/>
    </slot>
</behavior>
