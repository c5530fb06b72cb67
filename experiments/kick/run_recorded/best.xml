<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.09314323564663467">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-3.1149031874635043"/>
        <move id="rleg1" angle="-7.270502779740099"/>
        <move id="lleg2" angle="4.016907645367443"/>
        <move id="rleg2" angle="-1.0567936515953207"/>
        <move id="lleg3" angle="43.11163952485819"/>
        <move id="rleg3" angle="49.19347056795212"/>
        <move id="lleg4" angle="-33.537043624511384"/>
        <move id="rleg4" angle="-128.5848357808684"/>
        <move id="lleg5" angle="60.91335546963143"/>
        <move id="rleg5" angle="-0.13898681792134937"/>
        <move id="lleg6" angle="19.126005912062823"/>
        <move id="rleg6" angle="-1.4982672520241174"/>
        <move id="larm1" angle="-85.2324409200832"/>
        <move id="rarm1" angle="-86.87601614438559"/>
        <move id="larm2" angle="2.1667908236621862"/>
        <move id="rarm2" angle="-7.956174377101533"/>
        <move id="larm3" angle="-82.00637036555277"/>
        <move id="rarm3" angle="92.11828272405927"/>
        <move id="larm4" angle="0.4559623770841128"/>
        <move id="rarm4" angle="0.22497677432366547"/>
    </slot>
    <slot delta="0.17114257832082957">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-2.2518545493644666"/>
        <move id="rleg1" angle="-44.17833538460476"/>
        <move id="lleg2" angle="34.63464038121992"/>
        <move id="rleg2" angle="-13.837316363193686"/>
        <move id="lleg3" angle="-24.99942487887773"/>
        <move id="rleg3" angle="89.65432843977112"/>
        <move id="lleg4" angle="-3.4358947159805098"/>
        <move id="rleg4" angle="-7.69157562667133"/>
        <move id="lleg5" angle="45.038371498439915"/>
        <move id="rleg5" angle="-6.2478115329331025"/>
        <move id="lleg6" angle="9.457060507870828"/>
        <move id="rleg6" angle="-3.9731650767084545"/>
        <move id="larm1" angle="-74.93486298820774"/>
        <move id="rarm1" angle="-105.35826632440332"/>
        <move id="larm2" angle="7.3667319092359485"/>
        <move id="rarm2" angle="-11.10648392614884"/>
        <move id="larm3" angle="-103.87690057341143"/>
        <move id="rarm3" angle="60.20700704172324"/>
        <move id="larm4" angle="-0.1772906522310862"/>
        <move id="rarm4" angle="3.5381282326321397"/>
    </slot>
    <slot delta="0.2399387915389315">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.9573480489362396"/>
        <move id="rleg1" angle="-1.0941764205677487"/>
        <move id="lleg2" angle="-7.610181792484958"/>
        <move id="rleg2" angle="-13.67207360674708"/>
        <move id="lleg3" angle="-24.921983512384056"/>
        <move id="rleg3" angle="79.66581978567143"/>
        <move id="lleg4" angle="-30.8809342763302"/>
        <move id="rleg4" angle="-5.0593643725387665"/>
        <move id="lleg5" angle="65.35398869972917"/>
        <move id="rleg5" angle="27.85966718594687"/>
        <move id="lleg6" angle="24.030766606168996"/>
        <move id="rleg6" angle="18.402274178887133"/>
        <move id="larm1" angle="-118.1694756738724"/>
        <move id="rarm1" angle="-86.29561878676526"/>
        <move id="larm2" angle="30.462259574115542"/>
        <move id="rarm2" angle="-8.316848305890765"/>
        <move id="larm3" angle="-77.55441315883948"/>
        <move id="rarm3" angle="85.67439966105813"/>
        <move id="larm4" angle="-0.28825591332291367"/>
        <move id="rarm4" angle="9.788726238586667"/>
    </slot>
</behavior>
