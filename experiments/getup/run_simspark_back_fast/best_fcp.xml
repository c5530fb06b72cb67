<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.3597855478281585">
        <move id="2" angle="-23.88194009155064"/>
        <move id="3" angle="-23.88194009155064"/>
        <move id="4" angle="19.56288819895535"/>
        <move id="5" angle="19.56288819895535"/>
        <move id="6" angle="67.94372180412915"/>
        <move id="7" angle="67.94372180412915"/>
        <move id="8" angle="-5.417702589247593"/>
        <move id="9" angle="-5.417702589247593"/>
        <move id="10" angle="47.06697112457445"/>
        <move id="11" angle="47.06697112457445"/>
        <move id="12" angle="-14.99871792394773"/>
        <move id="13" angle="-14.99871792394773"/>
        <move id="14" angle="105.53594870958729"/>
        <move id="15" angle="105.53594870958729"/>
        <move id="16" angle="18.78599609271852"/>
        <move id="17" angle="18.78599609271852"/>
        <move id="18" angle="-59.180387874316935"/>
        <move id="19" angle="-59.180387874316935"/>
        <move id="20" angle="86.43169314342313"/>
        <move id="21" angle="86.43169314342313"/>
    </slot>
    <slot delta="0.15112535709238914">
        <move id="2" angle="-83.76177913548052"/>
        <move id="3" angle="-83.76177913548052"/>
        <move id="4" angle="28.526754064413897"/>
        <move id="5" angle="28.526754064413897"/>
        <move id="6" angle="67.18251681310134"/>
        <move id="7" angle="67.18251681310134"/>
        <move id="8" angle="-16.338835044581927"/>
        <move id="9" angle="-16.338835044581927"/>
        <move id="10" angle="2.598230476609647"/>
        <move id="11" angle="2.598230476609647"/>
        <move id="12" angle="-12.800464327963933"/>
        <move id="13" angle="-12.800464327963933"/>
        <move id="14" angle="-46.40753929484967"/>
        <move id="15" angle="-46.40753929484967"/>
        <move id="16" angle="42.17009086667788"/>
        <move id="17" angle="42.17009086667788"/>
        <move id="18" angle="-22.496074657606545"/>
        <move id="19" angle="-22.496074657606545"/>
        <move id="20" angle="65.23665743593214"/>
        <move id="21" angle="65.23665743593214"/>
    </slot>
    <slot delta="0.0641667535918771">
        <move id="2" angle="-89.98351192258538"/>
        <move id="3" angle="-89.98351192258538"/>
        <move id="4" angle="22.948706564888138"/>
        <move id="5" angle="22.948706564888138"/>
        <move id="6" angle="72.6904243881259"/>
        <move id="7" angle="72.6904243881259"/>
        <move id="8" angle="-123.93652430381827"/>
        <move id="9" angle="-123.93652430381827"/>
        <move id="10" angle="-37.101488955099214"/>
        <move id="11" angle="-37.101488955099214"/>
        <move id="12" angle="17.43422222968076"/>
        <move id="13" angle="17.43422222968076"/>
        <move id="14" angle="66.22667979705065"/>
        <move id="15" angle="66.22667979705065"/>
        <move id="16" angle="10.25448526507678"/>
        <move id="17" angle="10.25448526507678"/>
        <move id="18" angle="-24.15846053079708"/>
        <move id="19" angle="-24.15846053079708"/>
        <move id="20" angle="67.23243006832408"/>
        <move id="21" angle="67.23243006832408"/>
    </slot>
    <slot delta="0.06467188343446265">
        <move id="2" angle="-77.81642887367161"/>
        <move id="3" angle="-77.81642887367161"/>
        <move id="4" angle="34.27850569005753"/>
        <move id="5" angle="34.27850569005753"/>
        <move id="6" angle="52.173551530232416"/>
        <move id="7" angle="52.173551530232416"/>
        <move id="8" angle="-59.891820389671885"/>
        <move id="9" angle="-59.891820389671885"/>
        <move id="10" angle="-35.36902320033683"/>
        <move id="11" angle="-35.36902320033683"/>
        <move id="12" angle="-22.752252190079446"/>
        <move id="13" angle="-22.752252190079446"/>
        <move id="14" angle="118.77012867763615"/>
        <move id="15" angle="118.77012867763615"/>
        <move id="16" angle="24.520514363147498"/>
        <move id="17" angle="24.520514363147498"/>
        <move id="18" angle="-42.27281704503582"/>
        <move id="19" angle="-42.27281704503582"/>
        <move id="20" angle="80.93281200777591"/>
        <move id="21" angle="80.93281200777591"/>
    </slot>
    <slot delta="0.08910315980875798">
        <move id="2" angle="0.9943738421366284"/>
        <move id="3" angle="0.9943738421366284"/>
        <move id="4" angle="-7.587832596596531"/>
        <move id="5" angle="-7.587832596596531"/>
        <move id="6" angle="19.06615433179697"/>
        <move id="7" angle="19.06615433179697"/>
        <move id="8" angle="-32.668370689867416"/>
        <move id="9" angle="-32.668370689867416"/>
        <move id="10" angle="19.911486913842097"/>
        <move id="11" angle="19.911486913842097"/>
        <move id="12" angle="-36.173036901807876"/>
        <move id="13" angle="-36.173036901807876"/>
        <move id="14" angle="-13.501735334658495"/>
        <move id="15" angle="-13.501735334658495"/>
        <move id="16" angle="59.61258827266368"/>
        <move id="17" angle="59.61258827266368"/>
        <move id="18" angle="-77.64126743849101"/>
        <move id="19" angle="-77.64126743849101"/>
        <move id="20" angle="76.51257021613729"/>
        <move id="21" angle="76.51257021613729"/>
    </slot>
</behavior>
