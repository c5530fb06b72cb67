<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.3597855478281585">
        <move id="lleg1" angle="-23.88194009155064"/>
        <move id="rleg1" angle="-23.88194009155064"/>
        <move id="lleg2" angle="19.56288819895535"/>
        <move id="rleg2" angle="-19.56288819895535"/>
        <move id="lleg3" angle="67.94372180412915"/>
        <move id="rleg3" angle="67.94372180412915"/>
        <move id="lleg4" angle="-5.417702589247593"/>
        <move id="rleg4" angle="-5.417702589247593"/>
        <move id="lleg5" angle="47.06697112457445"/>
        <move id="rleg5" angle="47.06697112457445"/>
        <move id="lleg6" angle="-14.99871792394773"/>
        <move id="rleg6" angle="14.99871792394773"/>
        <move id="larm1" angle="105.53594870958729"/>
        <move id="rarm1" angle="105.53594870958729"/>
        <move id="larm2" angle="18.78599609271852"/>
        <move id="rarm2" angle="-18.78599609271852"/>
        <move id="larm3" angle="59.180387874316935"/>
        <move id="rarm3" angle="-59.180387874316935"/>
        <move id="larm4" angle="-86.43169314342313"/>
        <move id="rarm4" angle="86.43169314342313"/>
    </slot>
    <slot delta="0.15112535709238914">
        <move id="lleg1" angle="-83.76177913548052"/>
        <move id="rleg1" angle="-83.76177913548052"/>
        <move id="lleg2" angle="28.526754064413897"/>
        <move id="rleg2" angle="-28.526754064413897"/>
        <move id="lleg3" angle="67.18251681310134"/>
        <move id="rleg3" angle="67.18251681310134"/>
        <move id="lleg4" angle="-16.338835044581927"/>
        <move id="rleg4" angle="-16.338835044581927"/>
        <move id="lleg5" angle="2.598230476609647"/>
        <move id="rleg5" angle="2.598230476609647"/>
        <move id="lleg6" angle="-12.800464327963933"/>
        <move id="rleg6" angle="12.800464327963933"/>
        <move id="larm1" angle="-46.40753929484967"/>
        <move id="rarm1" angle="-46.40753929484967"/>
        <move id="larm2" angle="42.17009086667788"/>
        <move id="rarm2" angle="-42.17009086667788"/>
        <move id="larm3" angle="22.496074657606545"/>
        <move id="rarm3" angle="-22.496074657606545"/>
        <move id="larm4" angle="-65.23665743593214"/>
        <move id="rarm4" angle="65.23665743593214"/>
    </slot>
    <slot delta="0.0641667535918771">
        <move id="lleg1" angle="-89.98351192258538"/>
        <move id="rleg1" angle="-89.98351192258538"/>
        <move id="lleg2" angle="22.948706564888138"/>
        <move id="rleg2" angle="-22.948706564888138"/>
        <move id="lleg3" angle="72.6904243881259"/>
        <move id="rleg3" angle="72.6904243881259"/>
        <move id="lleg4" angle="-123.93652430381827"/>
        <move id="rleg4" angle="-123.93652430381827"/>
        <move id="lleg5" angle="-37.101488955099214"/>
        <move id="rleg5" angle="-37.101488955099214"/>
        <move id="lleg6" angle="17.43422222968076"/>
        <move id="rleg6" angle="-17.43422222968076"/>
        <move id="larm1" angle="66.22667979705065"/>
        <move id="rarm1" angle="66.22667979705065"/>
        <move id="larm2" angle="10.25448526507678"/>
        <move id="rarm2" angle="-10.25448526507678"/>
        <move id="larm3" angle="24.15846053079708"/>
        <move id="rarm3" angle="-24.15846053079708"/>
        <move id="larm4" angle="-67.23243006832408"/>
        <move id="rarm4" angle="67.23243006832408"/>
    </slot>
    <slot delta="0.06467188343446265">
        <move id="lleg1" angle="-77.81642887367161"/>
        <move id="rleg1" angle="-77.81642887367161"/>
        <move id="lleg2" angle="34.27850569005753"/>
        <move id="rleg2" angle="-34.27850569005753"/>
        <move id="lleg3" angle="52.173551530232416"/>
        <move id="rleg3" angle="52.173551530232416"/>
        <move id="lleg4" angle="-59.891820389671885"/>
        <move id="rleg4" angle="-59.891820389671885"/>
        <move id="lleg5" angle="-35.36902320033683"/>
        <move id="rleg5" angle="-35.36902320033683"/>
        <move id="lleg6" angle="-22.752252190079446"/>
        <move id="rleg6" angle="22.752252190079446"/>
        <move id="larm1" angle="118.77012867763615"/>
        <move id="rarm1" angle="118.77012867763615"/>
        <move id="larm2" angle="24.520514363147498"/>
        <move id="rarm2" angle="-24.520514363147498"/>
        <move id="larm3" angle="42.27281704503582"/>
        <move id="rarm3" angle="-42.27281704503582"/>
        <move id="larm4" angle="-80.93281200777591"/>
        <move id="rarm4" angle="80.93281200777591"/>
    </slot>
    <slot delta="0.08910315980875798">
        <move id="lleg1" angle="0.9943738421366284"/>
        <move id="rleg1" angle="0.9943738421366284"/>
        <move id="lleg2" angle="-7.587832596596531"/>
        <move id="rleg2" angle="7.587832596596531"/>
        <move id="lleg3" angle="19.06615433179697"/>
        <move id="rleg3" angle="19.06615433179697"/>
        <move id="lleg4" angle="-32.668370689867416"/>
        <move id="rleg4" angle="-32.668370689867416"/>
        <move id="lleg5" angle="19.911486913842097"/>
        <move id="rleg5" angle="19.911486913842097"/>
        <move id="lleg6" angle="-36.173036901807876"/>
        <move id="rleg6" angle="36.173036901807876"/>
        <move id="larm1" angle="-13.501735334658495"/>
        <move id="rarm1" angle="-13.501735334658495"/>
        <move id="larm2" angle="59.61258827266368"/>
        <move id="rarm2" angle="-59.61258827266368"/>
        <move id="larm3" angle="77.64126743849101"/>
        <move id="rarm3" angle="-77.64126743849101"/>
        <move id="larm4" angle="-76.51257021613729"/>
        <move id="rarm4" angle="76.51257021613729"/>
    </slot>
</behavior>
