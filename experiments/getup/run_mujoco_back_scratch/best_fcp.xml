<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.465828770588137">
        <move id="2" angle="-33.66589142192153"/>
        <move id="3" angle="-33.66589142192153"/>
        <move id="4" angle="-18.161043546245878"/>
        <move id="5" angle="-18.161043546245878"/>
        <move id="6" angle="90.24712389717594"/>
        <move id="7" angle="90.24712389717594"/>
        <move id="8" angle="0.6012423979247785"/>
        <move id="9" angle="0.6012423979247785"/>
        <move id="10" angle="38.85297572100403"/>
        <move id="11" angle="38.85297572100403"/>
        <move id="12" angle="24.94457744913673"/>
        <move id="13" angle="24.94457744913673"/>
        <move id="14" angle="91.1417527751647"/>
        <move id="15" angle="91.1417527751647"/>
        <move id="16" angle="21.380969308738944"/>
        <move id="17" angle="21.380969308738944"/>
        <move id="18" angle="-65.05510600047576"/>
        <move id="19" angle="-65.05510600047576"/>
        <move id="20" angle="-0.1884360123878679"/>
        <move id="21" angle="-0.1884360123878679"/>
    </slot>
    <slot delta="0.48675438628797524">
        <move id="2" angle="-54.07174979946073"/>
        <move id="3" angle="-54.07174979946073"/>
        <move id="4" angle="-11.52032702662424"/>
        <move id="5" angle="-11.52032702662424"/>
        <move id="6" angle="80.7667473347857"/>
        <move id="7" angle="80.7667473347857"/>
        <move id="8" angle="-84.32846037442967"/>
        <move id="9" angle="-84.32846037442967"/>
        <move id="10" angle="74.65601256063208"/>
        <move id="11" angle="74.65601256063208"/>
        <move id="12" angle="24.667595169156897"/>
        <move id="13" angle="24.667595169156897"/>
        <move id="14" angle="119.93043706705252"/>
        <move id="15" angle="119.93043706705252"/>
        <move id="16" angle="94.48309434076066"/>
        <move id="17" angle="94.48309434076066"/>
        <move id="18" angle="-105.18201753701491"/>
        <move id="19" angle="-105.18201753701491"/>
        <move id="20" angle="-0.6257363279078021"/>
        <move id="21" angle="-0.6257363279078021"/>
    </slot>
    <slot delta="0.49659868593898826">
        <move id="2" angle="-59.303715900439514"/>
        <move id="3" angle="-59.303715900439514"/>
        <move id="4" angle="-15.817106240562966"/>
        <move id="5" angle="-15.817106240562966"/>
        <move id="6" angle="43.30353628665087"/>
        <move id="7" angle="43.30353628665087"/>
        <move id="8" angle="-4.141578497998225"/>
        <move id="9" angle="-4.141578497998225"/>
        <move id="10" angle="74.69855103762076"/>
        <move id="11" angle="74.69855103762076"/>
        <move id="12" angle="-33.23529481731422"/>
        <move id="13" angle="-33.23529481731422"/>
        <move id="14" angle="92.90936949620853"/>
        <move id="15" angle="92.90936949620853"/>
        <move id="16" angle="42.113557239395355"/>
        <move id="17" angle="42.113557239395355"/>
        <move id="18" angle="-4.26467809217506"/>
        <move id="19" angle="-4.26467809217506"/>
        <move id="20" angle="18.01186510260092"/>
        <move id="21" angle="18.01186510260092"/>
    </slot>
    <slot delta="0.4828583608855157">
        <move id="2" angle="-87.50517648594702"/>
        <move id="3" angle="-87.50517648594702"/>
        <move id="4" angle="-22.389176241519277"/>
        <move id="5" angle="-22.389176241519277"/>
        <move id="6" angle="35.79336141810179"/>
        <move id="7" angle="35.79336141810179"/>
        <move id="8" angle="-29.757943051914935"/>
        <move id="9" angle="-29.757943051914935"/>
        <move id="10" angle="45.671769033781416"/>
        <move id="11" angle="45.671769033781416"/>
        <move id="12" angle="-23.57245859427705"/>
        <move id="13" angle="-23.57245859427705"/>
        <move id="14" angle="-76.69513161336137"/>
        <move id="15" angle="-76.69513161336137"/>
        <move id="16" angle="52.1338107001214"/>
        <move id="17" angle="52.1338107001214"/>
        <move id="18" angle="115.53382593597073"/>
        <move id="19" angle="115.53382593597073"/>
        <move id="20" angle="9.180624000963917"/>
        <move id="21" angle="9.180624000963917"/>
    </slot>
    <slot delta="0.49742524794676524">
        <move id="2" angle="-44.32170480394361"/>
        <move id="3" angle="-44.32170480394361"/>
        <move id="4" angle="-13.97952430652886"/>
        <move id="5" angle="-13.97952430652886"/>
        <move id="6" angle="88.20192087614197"/>
        <move id="7" angle="88.20192087614197"/>
        <move id="8" angle="-91.93386466414472"/>
        <move id="9" angle="-91.93386466414472"/>
        <move id="10" angle="55.18657191107785"/>
        <move id="11" angle="55.18657191107785"/>
        <move id="12" angle="-2.0097860743931903"/>
        <move id="13" angle="-2.0097860743931903"/>
        <move id="14" angle="-85.05501212924938"/>
        <move id="15" angle="-85.05501212924938"/>
        <move id="16" angle="52.434982163916146"/>
        <move id="17" angle="52.434982163916146"/>
        <move id="18" angle="99.00411798369582"/>
        <move id="19" angle="99.00411798369582"/>
        <move id="20" angle="27.17047152098312"/>
        <move id="21" angle="27.17047152098312"/>
    </slot>
</behavior>
