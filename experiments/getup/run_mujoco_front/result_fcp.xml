<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (best)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4333877643625712">
        <move id="2" angle="-11.669410097962569"/>
        <move id="3" angle="-11.669410097962569"/>
        <move id="4" angle="43.75616987383266"/>
        <move id="5" angle="43.75616987383266"/>
        <move id="6" angle="19.757658380526294"/>
        <move id="7" angle="19.757658380526294"/>
        <move id="8" angle="-7.456890306887132"/>
        <move id="9" angle="-7.456890306887132"/>
        <move id="10" angle="-44.99224435354465"/>
        <move id="11" angle="-44.99224435354465"/>
        <move id="12" angle="7.024947652390239"/>
        <move id="13" angle="7.024947652390239"/>
        <move id="14" angle="-115.81146714622284"/>
        <move id="15" angle="-115.81146714622284"/>
        <move id="16" angle="94.90728958707417"/>
        <move id="17" angle="94.90728958707417"/>
        <move id="18" angle="29.08777422190434"/>
        <move id="19" angle="29.08777422190434"/>
        <move id="20" angle="29.933210579818642"/>
        <move id="21" angle="29.933210579818642"/>
    </slot>
    <slot delta="0.46365452014971065">
        <move id="2" angle="-58.42286103002737"/>
        <move id="3" angle="-58.42286103002737"/>
        <move id="4" angle="26.68384931643088"/>
        <move id="5" angle="26.68384931643088"/>
        <move id="6" angle="72.03322529119262"/>
        <move id="7" angle="72.03322529119262"/>
        <move id="8" angle="-55.09101952027784"/>
        <move id="9" angle="-55.09101952027784"/>
        <move id="10" angle="56.74998865061643"/>
        <move id="11" angle="56.74998865061643"/>
        <move id="12" angle="-30.082592830129713"/>
        <move id="13" angle="-30.082592830129713"/>
        <move id="14" angle="46.732994282101984"/>
        <move id="15" angle="46.732994282101984"/>
        <move id="16" angle="86.18603494867605"/>
        <move id="17" angle="86.18603494867605"/>
        <move id="18" angle="-5.945952092321448"/>
        <move id="19" angle="-5.945952092321448"/>
        <move id="20" angle="-0.7712284119315314"/>
        <move id="21" angle="-0.7712284119315314"/>
    </slot>
    <slot delta="0.4173351242419554">
        <move id="2" angle="-27.69853584565014"/>
        <move id="3" angle="-27.69853584565014"/>
        <move id="4" angle="43.222354699776375"/>
        <move id="5" angle="43.222354699776375"/>
        <move id="6" angle="-14.088314499429682"/>
        <move id="7" angle="-14.088314499429682"/>
        <move id="8" angle="-67.81095066122607"/>
        <move id="9" angle="-67.81095066122607"/>
        <move id="10" angle="74.95201759422207"/>
        <move id="11" angle="74.95201759422207"/>
        <move id="12" angle="4.441724724291497"/>
        <move id="13" angle="4.441724724291497"/>
        <move id="14" angle="-31.48252640544945"/>
        <move id="15" angle="-31.48252640544945"/>
        <move id="16" angle="16.138305253016952"/>
        <move id="17" angle="16.138305253016952"/>
        <move id="18" angle="52.8865713965579"/>
        <move id="19" angle="52.8865713965579"/>
        <move id="20" angle="75.9116468099748"/>
        <move id="21" angle="75.9116468099748"/>
    </slot>
    <slot delta="0.4455930197697712">
        <move id="2" angle="-62.37529867782021"/>
        <move id="3" angle="-62.37529867782021"/>
        <move id="4" angle="-24.53631225940343"/>
        <move id="5" angle="-24.53631225940343"/>
        <move id="6" angle="82.5033453445055"/>
        <move id="7" angle="82.5033453445055"/>
        <move id="8" angle="-7.467494683805668"/>
        <move id="9" angle="-7.467494683805668"/>
        <move id="10" angle="-9.799162262748979"/>
        <move id="11" angle="-9.799162262748979"/>
        <move id="12" angle="-32.99444294491829"/>
        <move id="13" angle="-32.99444294491829"/>
        <move id="14" angle="77.9239473152658"/>
        <move id="15" angle="77.9239473152658"/>
        <move id="16" angle="87.0501669503865"/>
        <move id="17" angle="87.0501669503865"/>
        <move id="18" angle="-33.43653000769429"/>
        <move id="19" angle="-33.43653000769429"/>
        <move id="20" angle="-0.8599482512152719"/>
        <move id="21" angle="-0.8599482512152719"/>
    </slot>
    <slot delta="0.21705147851515708">
        <move id="2" angle="-23.27162283666503"/>
        <move id="3" angle="-23.27162283666503"/>
        <move id="4" angle="44.904082510682485"/>
        <move id="5" angle="44.904082510682485"/>
        <move id="6" angle="25.668008837381286"/>
        <move id="7" angle="25.668008837381286"/>
        <move id="8" angle="-128.44253070950765"/>
        <move id="9" angle="-128.44253070950765"/>
        <move id="10" angle="27.107901934443518"/>
        <move id="11" angle="27.107901934443518"/>
        <move id="12" angle="-31.971387103646386"/>
        <move id="13" angle="-31.971387103646386"/>
        <move id="14" angle="-63.93024866243913"/>
        <move id="15" angle="-63.93024866243913"/>
        <move id="16" angle="94.14239918497591"/>
        <move id="17" angle="94.14239918497591"/>
        <move id="18" angle="49.24497805052093"/>
        <move id="19" angle="49.24497805052093"/>
        <move id="20" angle="-0.8415434757125695"/>
        <move id="21" angle="-0.8415434757125695"/>
    </slot>
</behavior>
