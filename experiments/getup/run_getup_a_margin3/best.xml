<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4998265770828717">
        <move id="lleg1" angle="-24.77738070713604"/>
        <move id="rleg1" angle="-24.77738070713604"/>
        <move id="lleg2" angle="8.349069625788863"/>
        <move id="rleg2" angle="-8.349069625788863"/>
        <move id="lleg3" angle="47.10364786694925"/>
        <move id="rleg3" angle="47.10364786694925"/>
        <move id="lleg4" angle="0.7548943018687844"/>
        <move id="rleg4" angle="0.7548943018687844"/>
        <move id="lleg5" angle="74.38573723881561"/>
        <move id="rleg5" angle="74.38573723881561"/>
        <move id="lleg6" angle="-26.60432788399264"/>
        <move id="rleg6" angle="26.60432788399264"/>
        <move id="larm1" angle="43.0552768839034"/>
        <move id="rarm1" angle="43.0552768839034"/>
        <move id="larm2" angle="85.96442469181987"/>
        <move id="rarm2" angle="-85.96442469181987"/>
        <move id="larm3" angle="28.478850064130775"/>
        <move id="rarm3" angle="-28.478850064130775"/>
        <move id="larm4" angle="-38.094895443384"/>
        <move id="rarm4" angle="38.094895443384"/>
    </slot>
    <slot delta="0.454737187135405">
        <move id="lleg1" angle="-63.56897933643893"/>
        <move id="rleg1" angle="-63.56897933643893"/>
        <move id="lleg2" angle="40.43619846804896"/>
        <move id="rleg2" angle="-40.43619846804896"/>
        <move id="lleg3" angle="63.08023800604807"/>
        <move id="rleg3" angle="63.08023800604807"/>
        <move id="lleg4" angle="-29.255791643886695"/>
        <move id="rleg4" angle="-29.255791643886695"/>
        <move id="lleg5" angle="-0.5824609163079124"/>
        <move id="rleg5" angle="-0.5824609163079124"/>
        <move id="lleg6" angle="-5.357911896582813"/>
        <move id="rleg6" angle="5.357911896582813"/>
        <move id="larm1" angle="7.315254267412733"/>
        <move id="rarm1" angle="7.315254267412733"/>
        <move id="larm2" angle="21.404364907899115"/>
        <move id="rarm2" angle="-21.404364907899115"/>
        <move id="larm3" angle="-37.602389599837444"/>
        <move id="rarm3" angle="37.602389599837444"/>
        <move id="larm4" angle="-81.82981934960169"/>
        <move id="rarm4" angle="81.82981934960169"/>
    </slot>
    <slot delta="0.12784897125369768">
        <move id="lleg1" angle="-89.50569033944771"/>
        <move id="rleg1" angle="-89.50569033944771"/>
        <move id="lleg2" angle="43.68466078963256"/>
        <move id="rleg2" angle="-43.68466078963256"/>
        <move id="lleg3" angle="83.94983374370213"/>
        <move id="rleg3" angle="83.94983374370213"/>
        <move id="lleg4" angle="-127.70048230993129"/>
        <move id="rleg4" angle="-127.70048230993129"/>
        <move id="lleg5" angle="7.010840830925154"/>
        <move id="rleg5" angle="7.010840830925154"/>
        <move id="lleg6" angle="-7.729707677116471"/>
        <move id="rleg6" angle="7.729707677116471"/>
        <move id="larm1" angle="56.371592186379004"/>
        <move id="rarm1" angle="56.371592186379004"/>
        <move id="larm2" angle="4.3210687606039135"/>
        <move id="rarm2" angle="-4.3210687606039135"/>
        <move id="larm3" angle="-3.203540432842786"/>
        <move id="rarm3" angle="3.203540432842786"/>
        <move id="larm4" angle="0.6069975083763719"/>
        <move id="rarm4" angle="-0.6069975083763719"/>
    </slot>
    <slot delta="0.06088433660398071">
        <move id="lleg1" angle="-70.25413602997688"/>
        <move id="rleg1" angle="-70.25413602997688"/>
        <move id="lleg2" angle="44.6926313905685"/>
        <move id="rleg2" angle="-44.6926313905685"/>
        <move id="lleg3" angle="50.811939139863206"/>
        <move id="rleg3" angle="50.811939139863206"/>
        <move id="lleg4" angle="-90.96710370642268"/>
        <move id="rleg4" angle="-90.96710370642268"/>
        <move id="lleg5" angle="-16.31150886749042"/>
        <move id="rleg5" angle="-16.31150886749042"/>
        <move id="lleg6" angle="-44.08388941980178"/>
        <move id="rleg6" angle="44.08388941980178"/>
        <move id="larm1" angle="119.85747732566333"/>
        <move id="rarm1" angle="119.85747732566333"/>
        <move id="larm2" angle="63.767535309278884"/>
        <move id="rarm2" angle="-63.767535309278884"/>
        <move id="larm3" angle="89.15769592755551"/>
        <move id="rarm3" angle="-89.15769592755551"/>
        <move id="larm4" angle="-12.288446320879505"/>
        <move id="rarm4" angle="12.288446320879505"/>
    </slot>
    <slot delta="0.11673147759987398">
        <move id="lleg1" angle="-29.833868337906374"/>
        <move id="rleg1" angle="-29.833868337906374"/>
        <move id="lleg2" angle="25.58615917150734"/>
        <move id="rleg2" angle="-25.58615917150734"/>
        <move id="lleg3" angle="3.702525195691055"/>
        <move id="rleg3" angle="3.702525195691055"/>
        <move id="lleg4" angle="-37.408934719817296"/>
        <move id="rleg4" angle="-37.408934719817296"/>
        <move id="lleg5" angle="-4.547627393050007"/>
        <move id="rleg5" angle="-4.547627393050007"/>
        <move id="lleg6" angle="-44.919498787890724"/>
        <move id="rleg6" angle="44.919498787890724"/>
        <move id="larm1" angle="15.310797861560038"/>
        <move id="rarm1" angle="15.310797861560038"/>
        <move id="larm2" angle="49.01637138607828"/>
        <move id="rarm2" angle="-49.01637138607828"/>
        <move id="larm3" angle="25.796269609728085"/>
        <move id="rarm3" angle="-25.796269609728085"/>
        <move id="larm4" angle="-80.5568619046818"/>
        <move id="rarm4" angle="80.5568619046818"/>
    </slot>
</behavior>
