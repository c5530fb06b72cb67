<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49978578680422875">
        <move id="2" angle="-11.99340243779444"/>
        <move id="3" angle="-11.99340243779444"/>
        <move id="4" angle="10.564901135348617"/>
        <move id="5" angle="10.564901135348617"/>
        <move id="6" angle="62.262563002585956"/>
        <move id="7" angle="62.262563002585956"/>
        <move id="8" angle="-4.2045181246525605"/>
        <move id="9" angle="-4.2045181246525605"/>
        <move id="10" angle="74.43231907527559"/>
        <move id="11" angle="74.43231907527559"/>
        <move id="12" angle="-25.52573119550733"/>
        <move id="13" angle="-25.52573119550733"/>
        <move id="14" angle="39.23637138168237"/>
        <move id="15" angle="39.23637138168237"/>
        <move id="16" angle="87.71061350334774"/>
        <move id="17" angle="87.71061350334774"/>
        <move id="18" angle="-11.992528053091151"/>
        <move id="19" angle="-11.992528053091151"/>
        <move id="20" angle="19.81455638420898"/>
        <move id="21" angle="19.81455638420898"/>
    </slot>
    <slot delta="0.21104889150431624">
        <move id="2" angle="-65.01630372435191"/>
        <move id="3" angle="-65.01630372435191"/>
        <move id="4" angle="44.999856383770975"/>
        <move id="5" angle="44.999856383770975"/>
        <move id="6" angle="59.884524855538906"/>
        <move id="7" angle="59.884524855538906"/>
        <move id="8" angle="-24.06198664813695"/>
        <move id="9" angle="-24.06198664813695"/>
        <move id="10" angle="-12.951964370587259"/>
        <move id="11" angle="-12.951964370587259"/>
        <move id="12" angle="-5.912858241506635"/>
        <move id="13" angle="-5.912858241506635"/>
        <move id="14" angle="-14.72956788359122"/>
        <move id="15" angle="-14.72956788359122"/>
        <move id="16" angle="43.951946446980934"/>
        <move id="17" angle="43.951946446980934"/>
        <move id="18" angle="39.685566394253115"/>
        <move id="19" angle="39.685566394253115"/>
        <move id="20" angle="88.46427623057323"/>
        <move id="21" angle="88.46427623057323"/>
    </slot>
    <slot delta="0.15048705412717883">
        <move id="2" angle="-83.38171876878701"/>
        <move id="3" angle="-83.38171876878701"/>
        <move id="4" angle="43.921325496746576"/>
        <move id="5" angle="43.921325496746576"/>
        <move id="6" angle="85.82795083723401"/>
        <move id="7" angle="85.82795083723401"/>
        <move id="8" angle="-129.53859605797885"/>
        <move id="9" angle="-129.53859605797885"/>
        <move id="10" angle="7.290349888417525"/>
        <move id="11" angle="7.290349888417525"/>
        <move id="12" angle="-2.558906184104311"/>
        <move id="13" angle="-2.558906184104311"/>
        <move id="14" angle="77.18183931421711"/>
        <move id="15" angle="77.18183931421711"/>
        <move id="16" angle="0.3033053511191668"/>
        <move id="17" angle="0.3033053511191668"/>
        <move id="18" angle="4.348690341445256"/>
        <move id="19" angle="4.348690341445256"/>
        <move id="20" angle="7.75347789546335"/>
        <move id="21" angle="7.75347789546335"/>
    </slot>
    <slot delta="0.06009676602195689">
        <move id="2" angle="-73.00266894126885"/>
        <move id="3" angle="-73.00266894126885"/>
        <move id="4" angle="44.98415206853781"/>
        <move id="5" angle="44.98415206853781"/>
        <move id="6" angle="40.02746601202321"/>
        <move id="7" angle="40.02746601202321"/>
        <move id="8" angle="-72.1802233058279"/>
        <move id="9" angle="-72.1802233058279"/>
        <move id="10" angle="-21.629855390422257"/>
        <move id="11" angle="-21.629855390422257"/>
        <move id="12" angle="-41.69225951887119"/>
        <move id="13" angle="-41.69225951887119"/>
        <move id="14" angle="117.56504934600075"/>
        <move id="15" angle="117.56504934600075"/>
        <move id="16" angle="55.86040115254281"/>
        <move id="17" angle="55.86040115254281"/>
        <move id="18" angle="-106.16102175006031"/>
        <move id="19" angle="-106.16102175006031"/>
        <move id="20" angle="10.892254603375926"/>
        <move id="21" angle="10.892254603375926"/>
    </slot>
    <slot delta="0.13677467447637">
        <move id="2" angle="-22.613374113118425"/>
        <move id="3" angle="-22.613374113118425"/>
        <move id="4" angle="16.237685897006106"/>
        <move id="5" angle="16.237685897006106"/>
        <move id="6" angle="13.013704391621332"/>
        <move id="7" angle="13.013704391621332"/>
        <move id="8" angle="-20.665994523372476"/>
        <move id="9" angle="-20.665994523372476"/>
        <move id="10" angle="-7.5709041018567875"/>
        <move id="11" angle="-7.5709041018567875"/>
        <move id="12" angle="-43.80179066579032"/>
        <move id="13" angle="-43.80179066579032"/>
        <move id="14" angle="9.883349461155241"/>
        <move id="15" angle="9.883349461155241"/>
        <move id="16" angle="63.449776597472024"/>
        <move id="17" angle="63.449776597472024"/>
        <move id="18" angle="-8.267821359178143"/>
        <move id="19" angle="-8.267821359178143"/>
        <move id="20" angle="80.59286712805897"/>
        <move id="21" angle="80.59286712805897"/>
    </slot>
</behavior>
