<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.4804937234193979">
        <move id="lleg1" angle="-21.2995151817683"/>
        <move id="rleg1" angle="-21.2995151817683"/>
        <move id="lleg2" angle="18.936477592668414"/>
        <move id="rleg2" angle="-18.936477592668414"/>
        <move id="lleg3" angle="62.85325490289836"/>
        <move id="rleg3" angle="62.85325490289836"/>
        <move id="lleg4" angle="0.21104078961928963"/>
        <move id="rleg4" angle="0.21104078961928963"/>
        <move id="lleg5" angle="50.49122518773153"/>
        <move id="rleg5" angle="50.49122518773153"/>
        <move id="lleg6" angle="-16.181443592677596"/>
        <move id="rleg6" angle="16.181443592677596"/>
        <move id="larm1" angle="96.87657963823591"/>
        <move id="rarm1" angle="96.87657963823591"/>
        <move id="larm2" angle="50.825500522971566"/>
        <move id="rarm2" angle="-50.825500522971566"/>
        <move id="larm3" angle="43.16133549139565"/>
        <move id="rarm3" angle="-43.16133549139565"/>
        <move id="larm4" angle="-89.99108147747728"/>
        <move id="rarm4" angle="89.99108147747728"/>
    </slot>
    <slot delta="0.17604085016808668">
        <move id="lleg1" angle="-83.33675587423306"/>
        <move id="rleg1" angle="-83.33675587423306"/>
        <move id="lleg2" angle="37.67648881540674"/>
        <move id="rleg2" angle="-37.67648881540674"/>
        <move id="lleg3" angle="51.24724777205884"/>
        <move id="rleg3" angle="51.24724777205884"/>
        <move id="lleg4" angle="0.3305599311555625"/>
        <move id="rleg4" angle="0.3305599311555625"/>
        <move id="lleg5" angle="0.48754874813750604"/>
        <move id="rleg5" angle="0.48754874813750604"/>
        <move id="lleg6" angle="-0.3758000579819303"/>
        <move id="rleg6" angle="0.3758000579819303"/>
        <move id="larm1" angle="-17.1712778687417"/>
        <move id="rarm1" angle="-17.1712778687417"/>
        <move id="larm2" angle="32.80641293334671"/>
        <move id="rarm2" angle="-32.80641293334671"/>
        <move id="larm3" angle="24.321454051249816"/>
        <move id="rarm3" angle="-24.321454051249816"/>
        <move id="larm4" angle="-59.65840945080521"/>
        <move id="rarm4" angle="59.65840945080521"/>
    </slot>
    <slot delta="0.10148251421432267">
        <move id="lleg1" angle="-82.25336984107606"/>
        <move id="rleg1" angle="-82.25336984107606"/>
        <move id="lleg2" angle="31.155160362906358"/>
        <move id="rleg2" angle="-31.155160362906358"/>
        <move id="lleg3" angle="62.01046656041418"/>
        <move id="rleg3" angle="62.01046656041418"/>
        <move id="lleg4" angle="-101.88167122517666"/>
        <move id="rleg4" angle="-101.88167122517666"/>
        <move id="lleg5" angle="-28.770523076202167"/>
        <move id="rleg5" angle="-28.770523076202167"/>
        <move id="lleg6" angle="7.6902655200810734"/>
        <move id="rleg6" angle="-7.6902655200810734"/>
        <move id="larm1" angle="30.109571956987814"/>
        <move id="rarm1" angle="30.109571956987814"/>
        <move id="larm2" angle="18.473948785497214"/>
        <move id="rarm2" angle="-18.473948785497214"/>
        <move id="larm3" angle="-6.897979601549938"/>
        <move id="rarm3" angle="6.897979601549938"/>
        <move id="larm4" angle="-40.968185806542024"/>
        <move id="rarm4" angle="40.968185806542024"/>
    </slot>
    <slot delta="0.3156213568645608">
        <move id="lleg1" angle="-78.90601583841571"/>
        <move id="rleg1" angle="-78.90601583841571"/>
        <move id="lleg2" angle="37.14557721222171"/>
        <move id="rleg2" angle="-37.14557721222171"/>
        <move id="lleg3" angle="45.16983519269118"/>
        <move id="rleg3" angle="45.16983519269118"/>
        <move id="lleg4" angle="-55.43345402681171"/>
        <move id="rleg4" angle="-55.43345402681171"/>
        <move id="lleg5" angle="-28.36052892384405"/>
        <move id="rleg5" angle="-28.36052892384405"/>
        <move id="lleg6" angle="-13.271620624670458"/>
        <move id="rleg6" angle="13.271620624670458"/>
        <move id="larm1" angle="107.98980379309472"/>
        <move id="rarm1" angle="107.98980379309472"/>
        <move id="larm2" angle="32.664953138454756"/>
        <move id="rarm2" angle="-32.664953138454756"/>
        <move id="larm3" angle="33.09792595958296"/>
        <move id="rarm3" angle="-33.09792595958296"/>
        <move id="larm4" angle="-54.241214158425095"/>
        <move id="rarm4" angle="54.241214158425095"/>
    </slot>
    <slot delta="0.23935938006413615">
        <move id="lleg1" angle="-1.282056290432454"/>
        <move id="rleg1" angle="-1.282056290432454"/>
        <move id="lleg2" angle="17.76203814127887"/>
        <move id="rleg2" angle="-17.76203814127887"/>
        <move id="lleg3" angle="26.4483487007981"/>
        <move id="rleg3" angle="26.4483487007981"/>
        <move id="lleg4" angle="-61.17090722292885"/>
        <move id="rleg4" angle="-61.17090722292885"/>
        <move id="lleg5" angle="26.696926505376307"/>
        <move id="rleg5" angle="26.696926505376307"/>
        <move id="lleg6" angle="-23.40508195141873"/>
        <move id="rleg6" angle="23.40508195141873"/>
        <move id="larm1" angle="-7.291741510265858"/>
        <move id="rarm1" angle="-7.291741510265858"/>
        <move id="larm2" angle="60.90304622703638"/>
        <move id="rarm2" angle="-60.90304622703638"/>
        <move id="larm3" angle="76.90629028802779"/>
        <move id="rarm3" angle="-76.90629028802779"/>
        <move id="larm4" angle="-48.88700059291155"/>
        <move id="rarm4" angle="48.88700059291155"/>
    </slot>
</behavior>
