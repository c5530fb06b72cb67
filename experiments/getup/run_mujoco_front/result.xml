<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4333877643625712">
        <move id="lleg1" angle="-11.669410097962569"/>
        <move id="rleg1" angle="-11.669410097962569"/>
        <move id="lleg2" angle="43.75616987383266"/>
        <move id="rleg2" angle="-43.75616987383266"/>
        <move id="lleg3" angle="19.757658380526294"/>
        <move id="rleg3" angle="19.757658380526294"/>
        <move id="lleg4" angle="-7.456890306887132"/>
        <move id="rleg4" angle="-7.456890306887132"/>
        <move id="lleg5" angle="-44.99224435354465"/>
        <move id="rleg5" angle="-44.99224435354465"/>
        <move id="lleg6" angle="7.024947652390239"/>
        <move id="rleg6" angle="-7.024947652390239"/>
        <move id="larm1" angle="-115.81146714622284"/>
        <move id="rarm1" angle="-115.81146714622284"/>
        <move id="larm2" angle="94.90728958707417"/>
        <move id="rarm2" angle="-94.90728958707417"/>
        <move id="larm3" angle="-29.08777422190434"/>
        <move id="rarm3" angle="29.08777422190434"/>
        <move id="larm4" angle="-29.933210579818642"/>
        <move id="rarm4" angle="29.933210579818642"/>
    </slot>
    <slot delta="0.46365452014971065">
        <move id="lleg1" angle="-58.42286103002737"/>
        <move id="rleg1" angle="-58.42286103002737"/>
        <move id="lleg2" angle="26.68384931643088"/>
        <move id="rleg2" angle="-26.68384931643088"/>
        <move id="lleg3" angle="72.03322529119262"/>
        <move id="rleg3" angle="72.03322529119262"/>
        <move id="lleg4" angle="-55.09101952027784"/>
        <move id="rleg4" angle="-55.09101952027784"/>
        <move id="lleg5" angle="56.74998865061643"/>
        <move id="rleg5" angle="56.74998865061643"/>
        <move id="lleg6" angle="-30.082592830129713"/>
        <move id="rleg6" angle="30.082592830129713"/>
        <move id="larm1" angle="46.732994282101984"/>
        <move id="rarm1" angle="46.732994282101984"/>
        <move id="larm2" angle="86.18603494867605"/>
        <move id="rarm2" angle="-86.18603494867605"/>
        <move id="larm3" angle="5.945952092321448"/>
        <move id="rarm3" angle="-5.945952092321448"/>
        <move id="larm4" angle="0.7712284119315314"/>
        <move id="rarm4" angle="-0.7712284119315314"/>
    </slot>
    <slot delta="0.4173351242419554">
        <move id="lleg1" angle="-27.69853584565014"/>
        <move id="rleg1" angle="-27.69853584565014"/>
        <move id="lleg2" angle="43.222354699776375"/>
        <move id="rleg2" angle="-43.222354699776375"/>
        <move id="lleg3" angle="-14.088314499429682"/>
        <move id="rleg3" angle="-14.088314499429682"/>
        <move id="lleg4" angle="-67.81095066122607"/>
        <move id="rleg4" angle="-67.81095066122607"/>
        <move id="lleg5" angle="74.95201759422207"/>
        <move id="rleg5" angle="74.95201759422207"/>
        <move id="lleg6" angle="4.441724724291497"/>
        <move id="rleg6" angle="-4.441724724291497"/>
        <move id="larm1" angle="-31.48252640544945"/>
        <move id="rarm1" angle="-31.48252640544945"/>
        <move id="larm2" angle="16.138305253016952"/>
        <move id="rarm2" angle="-16.138305253016952"/>
        <move id="larm3" angle="-52.8865713965579"/>
        <move id="rarm3" angle="52.8865713965579"/>
        <move id="larm4" angle="-75.9116468099748"/>
        <move id="rarm4" angle="75.9116468099748"/>
    </slot>
    <slot delta="0.4455930197697712">
        <move id="lleg1" angle="-62.37529867782021"/>
        <move id="rleg1" angle="-62.37529867782021"/>
        <move id="lleg2" angle="-24.53631225940343"/>
        <move id="rleg2" angle="24.53631225940343"/>
        <move id="lleg3" angle="82.5033453445055"/>
        <move id="rleg3" angle="82.5033453445055"/>
        <move id="lleg4" angle="-7.467494683805668"/>
        <move id="rleg4" angle="-7.467494683805668"/>
        <move id="lleg5" angle="-9.799162262748979"/>
        <move id="rleg5" angle="-9.799162262748979"/>
        <move id="lleg6" angle="-32.99444294491829"/>
        <move id="rleg6" angle="32.99444294491829"/>
        <move id="larm1" angle="77.9239473152658"/>
        <move id="rarm1" angle="77.9239473152658"/>
        <move id="larm2" angle="87.0501669503865"/>
        <move id="rarm2" angle="-87.0501669503865"/>
        <move id="larm3" angle="33.43653000769429"/>
        <move id="rarm3" angle="-33.43653000769429"/>
        <move id="larm4" angle="0.8599482512152719"/>
        <move id="rarm4" angle="-0.8599482512152719"/>
    </slot>
    <slot delta="0.21705147851515708">
        <move id="lleg1" angle="-23.27162283666503"/>
        <move id="rleg1" angle="-23.27162283666503"/>
        <move id="lleg2" angle="44.904082510682485"/>
        <move id="rleg2" angle="-44.904082510682485"/>
        <move id="lleg3" angle="25.668008837381286"/>
        <move id="rleg3" angle="25.668008837381286"/>
        <move id="lleg4" angle="-128.44253070950765"/>
        <move id="rleg4" angle="-128.44253070950765"/>
        <move id="lleg5" angle="27.107901934443518"/>
        <move id="rleg5" angle="27.107901934443518"/>
        <move id="lleg6" angle="-31.971387103646386"/>
        <move id="rleg6" angle="31.971387103646386"/>
        <move id="larm1" angle="-63.93024866243913"/>
        <move id="rarm1" angle="-63.93024866243913"/>
        <move id="larm2" angle="94.14239918497591"/>
        <move id="rarm2" angle="-94.14239918497591"/>
        <move id="larm3" angle="-49.24497805052093"/>
        <move id="rarm3" angle="49.24497805052093"/>
        <move id="larm4" angle="0.8415434757125695"/>
        <move id="rarm4" angle="-0.8415434757125695"/>
    </slot>
</behavior>
