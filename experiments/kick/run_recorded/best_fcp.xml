<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.09314323564663467">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-3.1149031874635043"/>
        <move id="3" angle="-7.270502779740099"/>
        <move id="4" angle="4.016907645367443"/>
        <move id="5" angle="1.0567936515953207"/>
        <move id="6" angle="43.11163952485819"/>
        <move id="7" angle="49.19347056795212"/>
        <move id="8" angle="-33.537043624511384"/>
        <move id="9" angle="-128.5848357808684"/>
        <move id="10" angle="60.91335546963143"/>
        <move id="11" angle="-0.13898681792134937"/>
        <move id="12" angle="19.126005912062823"/>
        <move id="13" angle="1.4982672520241174"/>
        <move id="14" angle="-85.2324409200832"/>
        <move id="15" angle="-86.87601614438559"/>
        <move id="16" angle="2.1667908236621862"/>
        <move id="17" angle="7.956174377101533"/>
        <move id="18" angle="82.00637036555277"/>
        <move id="19" angle="92.11828272405927"/>
        <move id="20" angle="-0.4559623770841128"/>
        <move id="21" angle="0.22497677432366547"/>
    </slot>
    <slot delta="0.17114257832082957">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-2.2518545493644666"/>
        <move id="3" angle="-44.17833538460476"/>
        <move id="4" angle="34.63464038121992"/>
        <move id="5" angle="13.837316363193686"/>
        <move id="6" angle="-24.99942487887773"/>
        <move id="7" angle="89.65432843977112"/>
        <move id="8" angle="-3.4358947159805098"/>
        <move id="9" angle="-7.69157562667133"/>
        <move id="10" angle="45.038371498439915"/>
        <move id="11" angle="-6.2478115329331025"/>
        <move id="12" angle="9.457060507870828"/>
        <move id="13" angle="3.9731650767084545"/>
        <move id="14" angle="-74.93486298820774"/>
        <move id="15" angle="-105.35826632440332"/>
        <move id="16" angle="7.3667319092359485"/>
        <move id="17" angle="11.10648392614884"/>
        <move id="18" angle="103.87690057341143"/>
        <move id="19" angle="60.20700704172324"/>
        <move id="20" angle="0.1772906522310862"/>
        <move id="21" angle="3.5381282326321397"/>
    </slot>
    <slot delta="0.2399387915389315">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.9573480489362396"/>
        <move id="3" angle="-1.0941764205677487"/>
        <move id="4" angle="-7.610181792484958"/>
        <move id="5" angle="13.67207360674708"/>
        <move id="6" angle="-24.921983512384056"/>
        <move id="7" angle="79.66581978567143"/>
        <move id="8" angle="-30.8809342763302"/>
        <move id="9" angle="-5.0593643725387665"/>
        <move id="10" angle="65.35398869972917"/>
        <move id="11" angle="27.85966718594687"/>
        <move id="12" angle="24.030766606168996"/>
        <move id="13" angle="-18.402274178887133"/>
        <move id="14" angle="-118.1694756738724"/>
        <move id="15" angle="-86.29561878676526"/>
        <move id="16" angle="30.462259574115542"/>
        <move id="17" angle="8.316848305890765"/>
        <move id="18" angle="77.55441315883948"/>
        <move id="19" angle="85.67439966105813"/>
        <move id="20" angle="0.28825591332291367"/>
        <move id="21" angle="9.788726238586667"/>
    </slot>
</behavior>
