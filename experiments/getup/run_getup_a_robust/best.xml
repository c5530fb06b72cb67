<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4466978603140655">
        <move id="lleg1" angle="-12.02727874133197"/>
        <move id="rleg1" angle="-12.02727874133197"/>
        <move id="lleg2" angle="6.8143405702368725"/>
        <move id="rleg2" angle="-6.8143405702368725"/>
        <move id="lleg3" angle="62.5191954160071"/>
        <move id="rleg3" angle="62.5191954160071"/>
        <move id="lleg4" angle="-4.06175897659651"/>
        <move id="rleg4" angle="-4.06175897659651"/>
        <move id="lleg5" angle="73.34181491812663"/>
        <move id="rleg5" angle="73.34181491812663"/>
        <move id="lleg6" angle="-30.204356888964107"/>
        <move id="rleg6" angle="30.204356888964107"/>
        <move id="larm1" angle="45.22616812837802"/>
        <move id="rarm1" angle="45.22616812837802"/>
        <move id="larm2" angle="85.82546822870461"/>
        <move id="rarm2" angle="-85.82546822870461"/>
        <move id="larm3" angle="10.263971084140824"/>
        <move id="rarm3" angle="-10.263971084140824"/>
        <move id="larm4" angle="-28.776935234898723"/>
        <move id="rarm4" angle="28.776935234898723"/>
    </slot>
    <slot delta="0.08083390336984385">
        <move id="lleg1" angle="-59.24840437623905"/>
        <move id="rleg1" angle="-59.24840437623905"/>
        <move id="lleg2" angle="44.912052667231855"/>
        <move id="rleg2" angle="-44.912052667231855"/>
        <move id="lleg3" angle="52.65766589410106"/>
        <move id="rleg3" angle="52.65766589410106"/>
        <move id="lleg4" angle="-20.614939171893226"/>
        <move id="rleg4" angle="-20.614939171893226"/>
        <move id="lleg5" angle="-6.418712771638376"/>
        <move id="rleg5" angle="-6.418712771638376"/>
        <move id="lleg6" angle="-9.494908383499308"/>
        <move id="rleg6" angle="9.494908383499308"/>
        <move id="larm1" angle="-14.298853681901388"/>
        <move id="rarm1" angle="-14.298853681901388"/>
        <move id="larm2" angle="41.73173550397697"/>
        <move id="rarm2" angle="-41.73173550397697"/>
        <move id="larm3" angle="-47.177435639269454"/>
        <move id="rarm3" angle="47.177435639269454"/>
        <move id="larm4" angle="-89.31172772088075"/>
        <move id="rarm4" angle="89.31172772088075"/>
    </slot>
    <slot delta="0.13315610315933696">
        <move id="lleg1" angle="-89.86759434199146"/>
        <move id="rleg1" angle="-89.86759434199146"/>
        <move id="lleg2" angle="43.72089530350505"/>
        <move id="rleg2" angle="-43.72089530350505"/>
        <move id="lleg3" angle="79.88327836256934"/>
        <move id="rleg3" angle="79.88327836256934"/>
        <move id="lleg4" angle="-129.67414557461734"/>
        <move id="rleg4" angle="-129.67414557461734"/>
        <move id="lleg5" angle="11.715682687350867"/>
        <move id="rleg5" angle="11.715682687350867"/>
        <move id="lleg6" angle="2.5793830911916515"/>
        <move id="rleg6" angle="-2.5793830911916515"/>
        <move id="larm1" angle="78.52663324530997"/>
        <move id="rarm1" angle="78.52663324530997"/>
        <move id="larm2" angle="2.803992179827876"/>
        <move id="rarm2" angle="-2.803992179827876"/>
        <move id="larm3" angle="-5.791906959346136"/>
        <move id="rarm3" angle="5.791906959346136"/>
        <move id="larm4" angle="-3.075866852964049"/>
        <move id="rarm4" angle="3.075866852964049"/>
    </slot>
    <slot delta="0.061533767586294995">
        <move id="lleg1" angle="-70.54812635603967"/>
        <move id="rleg1" angle="-70.54812635603967"/>
        <move id="lleg2" angle="41.6890602477003"/>
        <move id="rleg2" angle="-41.6890602477003"/>
        <move id="lleg3" angle="33.4243672153743"/>
        <move id="rleg3" angle="33.4243672153743"/>
        <move id="lleg4" angle="-74.97024470777762"/>
        <move id="rleg4" angle="-74.97024470777762"/>
        <move id="lleg5" angle="-24.169892984112327"/>
        <move id="rleg5" angle="-24.169892984112327"/>
        <move id="lleg6" angle="-44.9620707861535"/>
        <move id="rleg6" angle="44.9620707861535"/>
        <move id="larm1" angle="119.74787837324911"/>
        <move id="rarm1" angle="119.74787837324911"/>
        <move id="larm2" angle="66.22640076085139"/>
        <move id="rarm2" angle="-66.22640076085139"/>
        <move id="larm3" angle="105.15734389042503"/>
        <move id="rarm3" angle="-105.15734389042503"/>
        <move id="larm4" angle="-15.701563062190349"/>
        <move id="rarm4" angle="15.701563062190349"/>
    </slot>
    <slot delta="0.23692010489970503">
        <move id="lleg1" angle="-30.732495494812138"/>
        <move id="rleg1" angle="-30.732495494812138"/>
        <move id="lleg2" angle="17.639567590870662"/>
        <move id="rleg2" angle="-17.639567590870662"/>
        <move id="lleg3" angle="17.424854284959267"/>
        <move id="rleg3" angle="17.424854284959267"/>
        <move id="lleg4" angle="-22.792259922119264"/>
        <move id="rleg4" angle="-22.792259922119264"/>
        <move id="lleg5" angle="-1.427149988145441"/>
        <move id="rleg5" angle="-1.427149988145441"/>
        <move id="lleg6" angle="-32.431262593651674"/>
        <move id="rleg6" angle="32.431262593651674"/>
        <move id="larm1" angle="12.897441649255141"/>
        <move id="rarm1" angle="12.897441649255141"/>
        <move id="larm2" angle="50.97607584517556"/>
        <move id="rarm2" angle="-50.97607584517556"/>
        <move id="larm3" angle="-0.9094764345551312"/>
        <move id="rarm3" angle="0.9094764345551312"/>
        <move id="larm4" angle="-71.20274606406835"/>
        <move id="rarm4" angle="71.20274606406835"/>
    </slot>
</behavior>
