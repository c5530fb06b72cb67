<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4466978603140655">
        <move id="2" angle="-12.02727874133197"/>
        <move id="3" angle="-12.02727874133197"/>
        <move id="4" angle="6.8143405702368725"/>
        <move id="5" angle="6.8143405702368725"/>
        <move id="6" angle="62.5191954160071"/>
        <move id="7" angle="62.5191954160071"/>
        <move id="8" angle="-4.06175897659651"/>
        <move id="9" angle="-4.06175897659651"/>
        <move id="10" angle="73.34181491812663"/>
        <move id="11" angle="73.34181491812663"/>
        <move id="12" angle="-30.204356888964107"/>
        <move id="13" angle="-30.204356888964107"/>
        <move id="14" angle="45.22616812837802"/>
        <move id="15" angle="45.22616812837802"/>
        <move id="16" angle="85.82546822870461"/>
        <move id="17" angle="85.82546822870461"/>
        <move id="18" angle="-10.263971084140824"/>
        <move id="19" angle="-10.263971084140824"/>
        <move id="20" angle="28.776935234898723"/>
        <move id="21" angle="28.776935234898723"/>
    </slot>
    <slot delta="0.08083390336984385">
        <move id="2" angle="-59.24840437623905"/>
        <move id="3" angle="-59.24840437623905"/>
        <move id="4" angle="44.912052667231855"/>
        <move id="5" angle="44.912052667231855"/>
        <move id="6" angle="52.65766589410106"/>
        <move id="7" angle="52.65766589410106"/>
        <move id="8" angle="-20.614939171893226"/>
        <move id="9" angle="-20.614939171893226"/>
        <move id="10" angle="-6.418712771638376"/>
        <move id="11" angle="-6.418712771638376"/>
        <move id="12" angle="-9.494908383499308"/>
        <move id="13" angle="-9.494908383499308"/>
        <move id="14" angle="-14.298853681901388"/>
        <move id="15" angle="-14.298853681901388"/>
        <move id="16" angle="41.73173550397697"/>
        <move id="17" angle="41.73173550397697"/>
        <move id="18" angle="47.177435639269454"/>
        <move id="19" angle="47.177435639269454"/>
        <move id="20" angle="89.31172772088075"/>
        <move id="21" angle="89.31172772088075"/>
    </slot>
    <slot delta="0.13315610315933696">
        <move id="2" angle="-89.86759434199146"/>
        <move id="3" angle="-89.86759434199146"/>
        <move id="4" angle="43.72089530350505"/>
        <move id="5" angle="43.72089530350505"/>
        <move id="6" angle="79.88327836256934"/>
        <move id="7" angle="79.88327836256934"/>
        <move id="8" angle="-129.67414557461734"/>
        <move id="9" angle="-129.67414557461734"/>
        <move id="10" angle="11.715682687350867"/>
        <move id="11" angle="11.715682687350867"/>
        <move id="12" angle="2.5793830911916515"/>
        <move id="13" angle="2.5793830911916515"/>
        <move id="14" angle="78.52663324530997"/>
        <move id="15" angle="78.52663324530997"/>
        <move id="16" angle="2.803992179827876"/>
        <move id="17" angle="2.803992179827876"/>
        <move id="18" angle="5.791906959346136"/>
        <move id="19" angle="5.791906959346136"/>
        <move id="20" angle="3.075866852964049"/>
        <move id="21" angle="3.075866852964049"/>
    </slot>
    <slot delta="0.061533767586294995">
        <move id="2" angle="-70.54812635603967"/>
        <move id="3" angle="-70.54812635603967"/>
        <move id="4" angle="41.6890602477003"/>
        <move id="5" angle="41.6890602477003"/>
        <move id="6" angle="33.4243672153743"/>
        <move id="7" angle="33.4243672153743"/>
        <move id="8" angle="-74.97024470777762"/>
        <move id="9" angle="-74.97024470777762"/>
        <move id="10" angle="-24.169892984112327"/>
        <move id="11" angle="-24.169892984112327"/>
        <move id="12" angle="-44.9620707861535"/>
        <move id="13" angle="-44.9620707861535"/>
        <move id="14" angle="119.74787837324911"/>
        <move id="15" angle="119.74787837324911"/>
        <move id="16" angle="66.22640076085139"/>
        <move id="17" angle="66.22640076085139"/>
        <move id="18" angle="-105.15734389042503"/>
        <move id="19" angle="-105.15734389042503"/>
        <move id="20" angle="15.701563062190349"/>
        <move id="21" angle="15.701563062190349"/>
    </slot>
    <slot delta="0.23692010489970503">
        <move id="2" angle="-30.732495494812138"/>
        <move id="3" angle="-30.732495494812138"/>
        <move id="4" angle="17.639567590870662"/>
        <move id="5" angle="17.639567590870662"/>
        <move id="6" angle="17.424854284959267"/>
        <move id="7" angle="17.424854284959267"/>
        <move id="8" angle="-22.792259922119264"/>
        <move id="9" angle="-22.792259922119264"/>
        <move id="10" angle="-1.427149988145441"/>
        <move id="11" angle="-1.427149988145441"/>
        <move id="12" angle="-32.431262593651674"/>
        <move id="13" angle="-32.431262593651674"/>
        <move id="14" angle="12.897441649255141"/>
        <move id="15" angle="12.897441649255141"/>
        <move id="16" angle="50.97607584517556"/>
        <move id="17" angle="50.97607584517556"/>
        <move id="18" angle="0.9094764345551312"/>
        <move id="19" angle="0.9094764345551312"/>
        <move id="20" angle="71.20274606406835"/>
        <move id="21" angle="71.20274606406835"/>
    </slot>
</behavior>
