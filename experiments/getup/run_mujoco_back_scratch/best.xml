<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.465828770588137">
        <move id="lleg1" angle="-33.66589142192153"/>
        <move id="rleg1" angle="-33.66589142192153"/>
        <move id="lleg2" angle="-18.161043546245878"/>
        <move id="rleg2" angle="18.161043546245878"/>
        <move id="lleg3" angle="90.24712389717594"/>
        <move id="rleg3" angle="90.24712389717594"/>
        <move id="lleg4" angle="0.6012423979247785"/>
        <move id="rleg4" angle="0.6012423979247785"/>
        <move id="lleg5" angle="38.85297572100403"/>
        <move id="rleg5" angle="38.85297572100403"/>
        <move id="lleg6" angle="24.94457744913673"/>
        <move id="rleg6" angle="-24.94457744913673"/>
        <move id="larm1" angle="91.1417527751647"/>
        <move id="rarm1" angle="91.1417527751647"/>
        <move id="larm2" angle="21.380969308738944"/>
        <move id="rarm2" angle="-21.380969308738944"/>
        <move id="larm3" angle="65.05510600047576"/>
        <move id="rarm3" angle="-65.05510600047576"/>
        <move id="larm4" angle="0.1884360123878679"/>
        <move id="rarm4" angle="-0.1884360123878679"/>
    </slot>
    <slot delta="0.48675438628797524">
        <move id="lleg1" angle="-54.07174979946073"/>
        <move id="rleg1" angle="-54.07174979946073"/>
        <move id="lleg2" angle="-11.52032702662424"/>
        <move id="rleg2" angle="11.52032702662424"/>
        <move id="lleg3" angle="80.7667473347857"/>
        <move id="rleg3" angle="80.7667473347857"/>
        <move id="lleg4" angle="-84.32846037442967"/>
        <move id="rleg4" angle="-84.32846037442967"/>
        <move id="lleg5" angle="74.65601256063208"/>
        <move id="rleg5" angle="74.65601256063208"/>
        <move id="lleg6" angle="24.667595169156897"/>
        <move id="rleg6" angle="-24.667595169156897"/>
        <move id="larm1" angle="119.93043706705252"/>
        <move id="rarm1" angle="119.93043706705252"/>
        <move id="larm2" angle="94.48309434076066"/>
        <move id="rarm2" angle="-94.48309434076066"/>
        <move id="larm3" angle="105.18201753701491"/>
        <move id="rarm3" angle="-105.18201753701491"/>
        <move id="larm4" angle="0.6257363279078021"/>
        <move id="rarm4" angle="-0.6257363279078021"/>
    </slot>
    <slot delta="0.49659868593898826">
        <move id="lleg1" angle="-59.303715900439514"/>
        <move id="rleg1" angle="-59.303715900439514"/>
        <move id="lleg2" angle="-15.817106240562966"/>
        <move id="rleg2" angle="15.817106240562966"/>
        <move id="lleg3" angle="43.30353628665087"/>
        <move id="rleg3" angle="43.30353628665087"/>
        <move id="lleg4" angle="-4.141578497998225"/>
        <move id="rleg4" angle="-4.141578497998225"/>
        <move id="lleg5" angle="74.69855103762076"/>
        <move id="rleg5" angle="74.69855103762076"/>
        <move id="lleg6" angle="-33.23529481731422"/>
        <move id="rleg6" angle="33.23529481731422"/>
        <move id="larm1" angle="92.90936949620853"/>
        <move id="rarm1" angle="92.90936949620853"/>
        <move id="larm2" angle="42.113557239395355"/>
        <move id="rarm2" angle="-42.113557239395355"/>
        <move id="larm3" angle="4.26467809217506"/>
        <move id="rarm3" angle="-4.26467809217506"/>
        <move id="larm4" angle="-18.01186510260092"/>
        <move id="rarm4" angle="18.01186510260092"/>
    </slot>
    <slot delta="0.4828583608855157">
        <move id="lleg1" angle="-87.50517648594702"/>
        <move id="rleg1" angle="-87.50517648594702"/>
        <move id="lleg2" angle="-22.389176241519277"/>
        <move id="rleg2" angle="22.389176241519277"/>
        <move id="lleg3" angle="35.79336141810179"/>
        <move id="rleg3" angle="35.79336141810179"/>
        <move id="lleg4" angle="-29.757943051914935"/>
        <move id="rleg4" angle="-29.757943051914935"/>
        <move id="lleg5" angle="45.671769033781416"/>
        <move id="rleg5" angle="45.671769033781416"/>
        <move id="lleg6" angle="-23.57245859427705"/>
        <move id="rleg6" angle="23.57245859427705"/>
        <move id="larm1" angle="-76.69513161336137"/>
        <move id="rarm1" angle="-76.69513161336137"/>
        <move id="larm2" angle="52.1338107001214"/>
        <move id="rarm2" angle="-52.1338107001214"/>
        <move id="larm3" angle="-115.53382593597073"/>
        <move id="rarm3" angle="115.53382593597073"/>
        <move id="larm4" angle="-9.180624000963917"/>
        <move id="rarm4" angle="9.180624000963917"/>
    </slot>
    <slot delta="0.49742524794676524">
        <move id="lleg1" angle="-44.32170480394361"/>
        <move id="rleg1" angle="-44.32170480394361"/>
        <move id="lleg2" angle="-13.97952430652886"/>
        <move id="rleg2" angle="13.97952430652886"/>
        <move id="lleg3" angle="88.20192087614197"/>
        <move id="rleg3" angle="88.20192087614197"/>
        <move id="lleg4" angle="-91.93386466414472"/>
        <move id="rleg4" angle="-91.93386466414472"/>
        <move id="lleg5" angle="55.18657191107785"/>
        <move id="rleg5" angle="55.18657191107785"/>
        <move id="lleg6" angle="-2.0097860743931903"/>
        <move id="rleg6" angle="2.0097860743931903"/>
        <move id="larm1" angle="-85.05501212924938"/>
        <move id="rarm1" angle="-85.05501212924938"/>
        <move id="larm2" angle="52.434982163916146"/>
        <move id="rarm2" angle="-52.434982163916146"/>
        <move id="larm3" angle="-99.00411798369582"/>
        <move id="rarm3" angle="99.00411798369582"/>
        <move id="larm4" angle="-27.17047152098312"/>
        <move id="rarm4" angle="27.17047152098312"/>
    </slot>
</behavior>
