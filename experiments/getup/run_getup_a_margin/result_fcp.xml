<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4844938678707484">
        <move id="2" angle="-22.755219301408616"/>
        <move id="3" angle="-22.755219301408616"/>
        <move id="4" angle="6.594413259699984"/>
        <move id="5" angle="6.594413259699984"/>
        <move id="6" angle="47.02267199179559"/>
        <move id="7" angle="47.02267199179559"/>
        <move id="8" angle="0.34638296396544277"/>
        <move id="9" angle="0.34638296396544277"/>
        <move id="10" angle="71.94945364732618"/>
        <move id="11" angle="71.94945364732618"/>
        <move id="12" angle="-25.215363113899436"/>
        <move id="13" angle="-25.215363113899436"/>
        <move id="14" angle="40.21174694847688"/>
        <move id="15" angle="40.21174694847688"/>
        <move id="16" angle="86.66541568633544"/>
        <move id="17" angle="86.66541568633544"/>
        <move id="18" angle="-24.68128156763793"/>
        <move id="19" angle="-24.68128156763793"/>
        <move id="20" angle="41.425421562027296"/>
        <move id="21" angle="41.425421562027296"/>
    </slot>
    <slot delta="0.4778492711891846">
        <move id="2" angle="-64.25154816294048"/>
        <move id="3" angle="-64.25154816294048"/>
        <move id="4" angle="39.51927504007051"/>
        <move id="5" angle="39.51927504007051"/>
        <move id="6" angle="63.792469537435686"/>
        <move id="7" angle="63.792469537435686"/>
        <move id="8" angle="-27.39013576742894"/>
        <move id="9" angle="-27.39013576742894"/>
        <move id="10" angle="0.5809044922965434"/>
        <move id="11" angle="0.5809044922965434"/>
        <move id="12" angle="-2.8631659290885736"/>
        <move id="13" angle="-2.8631659290885736"/>
        <move id="14" angle="3.5196698778777957"/>
        <move id="15" angle="3.5196698778777957"/>
        <move id="16" angle="24.880019058646266"/>
        <move id="17" angle="24.880019058646266"/>
        <move id="18" angle="37.08790326674345"/>
        <move id="19" angle="37.08790326674345"/>
        <move id="20" angle="86.33779802721641"/>
        <move id="21" angle="86.33779802721641"/>
    </slot>
    <slot delta="0.15203312233523297">
        <move id="2" angle="-89.99141415572748"/>
        <move id="3" angle="-89.99141415572748"/>
        <move id="4" angle="44.08514420002521"/>
        <move id="5" angle="44.08514420002521"/>
        <move id="6" angle="85.01537770038705"/>
        <move id="7" angle="85.01537770038705"/>
        <move id="8" angle="-127.22494894361434"/>
        <move id="9" angle="-127.22494894361434"/>
        <move id="10" angle="7.228887291521541"/>
        <move id="11" angle="7.228887291521541"/>
        <move id="12" angle="-5.809844425097403"/>
        <move id="13" angle="-5.809844425097403"/>
        <move id="14" angle="53.73449320308638"/>
        <move id="15" angle="53.73449320308638"/>
        <move id="16" angle="3.5553972112071675"/>
        <move id="17" angle="3.5553972112071675"/>
        <move id="18" angle="5.336179452501298"/>
        <move id="19" angle="5.336179452501298"/>
        <move id="20" angle="1.199366043071013"/>
        <move id="21" angle="1.199366043071013"/>
    </slot>
    <slot delta="0.06083111664317266">
        <move id="2" angle="-71.35613383556756"/>
        <move id="3" angle="-71.35613383556756"/>
        <move id="4" angle="43.743411111859146"/>
        <move id="5" angle="43.743411111859146"/>
        <move id="6" angle="52.44237470104418"/>
        <move id="7" angle="52.44237470104418"/>
        <move id="8" angle="-91.38499298789128"/>
        <move id="9" angle="-91.38499298789128"/>
        <move id="10" angle="-15.761640814504155"/>
        <move id="11" angle="-15.761640814504155"/>
        <move id="12" angle="-44.85500376210051"/>
        <move id="13" angle="-44.85500376210051"/>
        <move id="14" angle="119.88273083408725"/>
        <move id="15" angle="119.88273083408725"/>
        <move id="16" angle="64.5043200371642"/>
        <move id="17" angle="64.5043200371642"/>
        <move id="18" angle="-90.80248637398611"/>
        <move id="19" angle="-90.80248637398611"/>
        <move id="20" angle="11.89911286024531"/>
        <move id="21" angle="11.89911286024531"/>
    </slot>
    <slot delta="0.10704157326853775">
        <move id="2" angle="-28.985630723555715"/>
        <move id="3" angle="-28.985630723555715"/>
        <move id="4" angle="21.317294428473527"/>
        <move id="5" angle="21.317294428473527"/>
        <move id="6" angle="9.50826234349512"/>
        <move id="7" angle="9.50826234349512"/>
        <move id="8" angle="-37.013368321451644"/>
        <move id="9" angle="-37.013368321451644"/>
        <move id="10" angle="-5.263139887089224"/>
        <move id="11" angle="-5.263139887089224"/>
        <move id="12" angle="-44.965593208572436"/>
        <move id="13" angle="-44.965593208572436"/>
        <move id="14" angle="14.312998445817456"/>
        <move id="15" angle="14.312998445817456"/>
        <move id="16" angle="50.56165600775142"/>
        <move id="17" angle="50.56165600775142"/>
        <move id="18" angle="-21.613767195813956"/>
        <move id="19" angle="-21.613767195813956"/>
        <move id="20" angle="76.85084022164547"/>
        <move id="21" angle="76.85084022164547"/>
    </slot>
</behavior>
