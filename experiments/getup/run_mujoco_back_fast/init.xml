<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49080114760672083">
        <move id="lleg1" angle="-31.016969841988576"/>
        <move id="rleg1" angle="-31.016969841988576"/>
        <move id="lleg2" angle="23.45190261752958"/>
        <move id="rleg2" angle="-23.45190261752958"/>
        <move id="lleg3" angle="65.21372874706933"/>
        <move id="rleg3" angle="65.21372874706933"/>
        <move id="lleg4" angle="-5.212475594670503"/>
        <move id="rleg4" angle="-5.212475594670503"/>
        <move id="lleg5" angle="39.88294095450983"/>
        <move id="rleg5" angle="39.88294095450983"/>
        <move id="lleg6" angle="-14.618015484947506"/>
        <move id="rleg6" angle="14.618015484947506"/>
        <move id="larm1" angle="101.64677866707655"/>
        <move id="rarm1" angle="101.64677866707655"/>
        <move id="larm2" angle="29.00635787017605"/>
        <move id="rarm2" angle="-29.00635787017605"/>
        <move id="larm3" angle="78.1469232225986"/>
        <move id="rarm3" angle="-78.1469232225986"/>
        <move id="larm4" angle="-83.97379807589964"/>
        <move id="rarm4" angle="83.97379807589964"/>
    </slot>
    <slot delta="0.06281355237786079">
        <move id="lleg1" angle="-80.93393741313795"/>
        <move id="rleg1" angle="-80.93393741313795"/>
        <move id="lleg2" angle="25.320547541056765"/>
        <move id="rleg2" angle="-25.320547541056765"/>
        <move id="lleg3" angle="58.737904497335464"/>
        <move id="rleg3" angle="58.737904497335464"/>
        <move id="lleg4" angle="0.5646413632166585"/>
        <move id="rleg4" angle="0.5646413632166585"/>
        <move id="lleg5" angle="3.8165048100033516"/>
        <move id="rleg5" angle="3.8165048100033516"/>
        <move id="lleg6" angle="-17.165234148401865"/>
        <move id="rleg6" angle="17.165234148401865"/>
        <move id="larm1" angle="-38.07906123053398"/>
        <move id="rarm1" angle="-38.07906123053398"/>
        <move id="larm2" angle="41.04117630063335"/>
        <move id="rarm2" angle="-41.04117630063335"/>
        <move id="larm3" angle="15.064441520203172"/>
        <move id="rarm3" angle="-15.064441520203172"/>
        <move id="larm4" angle="-53.66056130845591"/>
        <move id="rarm4" angle="53.66056130845591"/>
    </slot>
    <slot delta="0.06124645162348133">
        <move id="lleg1" angle="-89.48152251849665"/>
        <move id="rleg1" angle="-89.48152251849665"/>
        <move id="lleg2" angle="10.926893091474756"/>
        <move id="rleg2" angle="-10.926893091474756"/>
        <move id="lleg3" angle="67.307618738202"/>
        <move id="rleg3" angle="67.307618738202"/>
        <move id="lleg4" angle="-113.44383518298605"/>
        <move id="rleg4" angle="-113.44383518298605"/>
        <move id="lleg5" angle="-42.145667154577865"/>
        <move id="rleg5" angle="-42.145667154577865"/>
        <move id="lleg6" angle="12.196591022899028"/>
        <move id="rleg6" angle="-12.196591022899028"/>
        <move id="larm1" angle="64.14187316427987"/>
        <move id="rarm1" angle="64.14187316427987"/>
        <move id="larm2" angle="8.647839418072222"/>
        <move id="rarm2" angle="-8.647839418072222"/>
        <move id="larm3" angle="2.262123653410047"/>
        <move id="rarm3" angle="-2.262123653410047"/>
        <move id="larm4" angle="-62.813368212643105"/>
        <move id="rarm4" angle="62.813368212643105"/>
    </slot>
    <slot delta="0.2570091135178112">
        <move id="lleg1" angle="-76.38975746506827"/>
        <move id="rleg1" angle="-76.38975746506827"/>
        <move id="lleg2" angle="27.698566325592395"/>
        <move id="rleg2" angle="-27.698566325592395"/>
        <move id="lleg3" angle="28.33937801563618"/>
        <move id="rleg3" angle="28.33937801563618"/>
        <move id="lleg4" angle="-51.26237725812926"/>
        <move id="rleg4" angle="-51.26237725812926"/>
        <move id="lleg5" angle="-29.175542972696608"/>
        <move id="rleg5" angle="-29.175542972696608"/>
        <move id="lleg6" angle="-11.440820126489488"/>
        <move id="rleg6" angle="11.440820126489488"/>
        <move id="larm1" angle="117.80143896007431"/>
        <move id="rarm1" angle="117.80143896007431"/>
        <move id="larm2" angle="23.57981407674959"/>
        <move id="rarm2" angle="-23.57981407674959"/>
        <move id="larm3" angle="49.135771087884414"/>
        <move id="rarm3" angle="-49.135771087884414"/>
        <move id="larm4" angle="-78.19691370397499"/>
        <move id="rarm4" angle="78.19691370397499"/>
    </slot>
    <slot delta="0.20035984286597605">
        <move id="lleg1" angle="0.5967222378826449"/>
        <move id="rleg1" angle="0.5967222378826449"/>
        <move id="lleg2" angle="-16.61154485499337"/>
        <move id="rleg2" angle="16.61154485499337"/>
        <move id="lleg3" angle="10.037828551306028"/>
        <move id="rleg3" angle="10.037828551306028"/>
        <move id="lleg4" angle="-31.338174090963822"/>
        <move id="rleg4" angle="-31.338174090963822"/>
        <move id="lleg5" angle="9.781700929266089"/>
        <move id="rleg5" angle="9.781700929266089"/>
        <move id="lleg6" angle="-30.333461160240066"/>
        <move id="rleg6" angle="30.333461160240066"/>
        <move id="larm1" angle="-19.140649859917918"/>
        <move id="rarm1" angle="-19.140649859917918"/>
        <move id="larm2" angle="55.64534405896768"/>
        <move id="rarm2" angle="-55.64534405896768"/>
        <move id="larm3" angle="66.20788589568298"/>
        <move id="rarm3" angle="-66.20788589568298"/>
        <move id="larm4" angle="-59.41819416134191"/>
        <move id="rarm4" angle="59.41819416134191"/>
    </slot>
</behavior>
