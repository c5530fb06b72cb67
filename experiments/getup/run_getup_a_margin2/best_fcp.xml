<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49618570357979214">
        <move id="2" angle="-24.55528535105369"/>
        <move id="3" angle="-24.55528535105369"/>
        <move id="4" angle="6.55164210533729"/>
        <move id="5" angle="6.55164210533729"/>
        <move id="6" angle="47.88146568536372"/>
        <move id="7" angle="47.88146568536372"/>
        <move id="8" angle="0.5569993502925765"/>
        <move id="9" angle="0.5569993502925765"/>
        <move id="10" angle="73.57079105561643"/>
        <move id="11" angle="73.57079105561643"/>
        <move id="12" angle="-26.539558438395517"/>
        <move id="13" angle="-26.539558438395517"/>
        <move id="14" angle="43.19460007867605"/>
        <move id="15" angle="43.19460007867605"/>
        <move id="16" angle="86.4772972579716"/>
        <move id="17" angle="86.4772972579716"/>
        <move id="18" angle="-26.602959940984032"/>
        <move id="19" angle="-26.602959940984032"/>
        <move id="20" angle="39.00325702381042"/>
        <move id="21" angle="39.00325702381042"/>
    </slot>
    <slot delta="0.49199380103302953">
        <move id="2" angle="-63.140708031799946"/>
        <move id="3" angle="-63.140708031799946"/>
        <move id="4" angle="39.28491505325448"/>
        <move id="5" angle="39.28491505325448"/>
        <move id="6" angle="63.19443503019248"/>
        <move id="7" angle="63.19443503019248"/>
        <move id="8" angle="-28.053066388134454"/>
        <move id="9" angle="-28.053066388134454"/>
        <move id="10" angle="-1.478068038447752"/>
        <move id="11" angle="-1.478068038447752"/>
        <move id="12" angle="-4.899450623914392"/>
        <move id="13" angle="-4.899450623914392"/>
        <move id="14" angle="7.079691075601966"/>
        <move id="15" angle="7.079691075601966"/>
        <move id="16" angle="21.225422088356783"/>
        <move id="17" angle="21.225422088356783"/>
        <move id="18" angle="37.64447088418159"/>
        <move id="19" angle="37.64447088418159"/>
        <move id="20" angle="82.22311223731029"/>
        <move id="21" angle="82.22311223731029"/>
    </slot>
    <slot delta="0.13192976130530762">
        <move id="2" angle="-89.41339545059952"/>
        <move id="3" angle="-89.41339545059952"/>
        <move id="4" angle="44.542680975340616"/>
        <move id="5" angle="44.542680975340616"/>
        <move id="6" angle="83.80571149672973"/>
        <move id="7" angle="83.80571149672973"/>
        <move id="8" angle="-127.79058315858323"/>
        <move id="9" angle="-127.79058315858323"/>
        <move id="10" angle="7.894047306770071"/>
        <move id="11" angle="7.894047306770071"/>
        <move id="12" angle="-7.858315445666793"/>
        <move id="13" angle="-7.858315445666793"/>
        <move id="14" angle="56.06078975651774"/>
        <move id="15" angle="56.06078975651774"/>
        <move id="16" angle="2.6760722166568756"/>
        <move id="17" angle="2.6760722166568756"/>
        <move id="18" angle="2.620242678652371"/>
        <move id="19" angle="2.620242678652371"/>
        <move id="20" angle="-0.2621539331595777"/>
        <move id="21" angle="-0.2621539331595777"/>
    </slot>
    <slot delta="0.06165187447286081">
        <move id="2" angle="-71.31298785146046"/>
        <move id="3" angle="-71.31298785146046"/>
        <move id="4" angle="44.67413681799272"/>
        <move id="5" angle="44.67413681799272"/>
        <move id="6" angle="51.102797630917024"/>
        <move id="7" angle="51.102797630917024"/>
        <move id="8" angle="-92.58536175115216"/>
        <move id="9" angle="-92.58536175115216"/>
        <move id="10" angle="-16.600759577124194"/>
        <move id="11" angle="-16.600759577124194"/>
        <move id="12" angle="-44.32062388048657"/>
        <move id="13" angle="-44.32062388048657"/>
        <move id="14" angle="119.96712530105773"/>
        <move id="15" angle="119.96712530105773"/>
        <move id="16" angle="65.34337685411836"/>
        <move id="17" angle="65.34337685411836"/>
        <move id="18" angle="-90.89299589734486"/>
        <move id="19" angle="-90.89299589734486"/>
        <move id="20" angle="11.915380456404563"/>
        <move id="21" angle="11.915380456404563"/>
    </slot>
    <slot delta="0.1084316904236561">
        <move id="2" angle="-30.747749511163"/>
        <move id="3" angle="-30.747749511163"/>
        <move id="4" angle="25.07446100408889"/>
        <move id="5" angle="25.07446100408889"/>
        <move id="6" angle="3.782155451459718"/>
        <move id="7" angle="3.782155451459718"/>
        <move id="8" angle="-37.1318473280415"/>
        <move id="9" angle="-37.1318473280415"/>
        <move id="10" angle="-5.258183325760582"/>
        <move id="11" angle="-5.258183325760582"/>
        <move id="12" angle="-44.8850357311192"/>
        <move id="13" angle="-44.8850357311192"/>
        <move id="14" angle="14.766532507868039"/>
        <move id="15" angle="14.766532507868039"/>
        <move id="16" angle="49.47620274098123"/>
        <move id="17" angle="49.47620274098123"/>
        <move id="18" angle="-23.626828055098166"/>
        <move id="19" angle="-23.626828055098166"/>
        <move id="20" angle="81.77562655064858"/>
        <move id="21" angle="81.77562655064858"/>
    </slot>
</behavior>
