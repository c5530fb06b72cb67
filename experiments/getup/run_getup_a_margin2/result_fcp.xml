<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4994590483077515">
        <move id="2" angle="-24.985253571289636"/>
        <move id="3" angle="-24.985253571289636"/>
        <move id="4" angle="6.771484920125138"/>
        <move id="5" angle="6.771484920125138"/>
        <move id="6" angle="47.16717411399577"/>
        <move id="7" angle="47.16717411399577"/>
        <move id="8" angle="0.4387114942137984"/>
        <move id="9" angle="0.4387114942137984"/>
        <move id="10" angle="74.2020936634327"/>
        <move id="11" angle="74.2020936634327"/>
        <move id="12" angle="-26.453752540363688"/>
        <move id="13" angle="-26.453752540363688"/>
        <move id="14" angle="43.02030874567197"/>
        <move id="15" angle="43.02030874567197"/>
        <move id="16" angle="86.6287058269398"/>
        <move id="17" angle="86.6287058269398"/>
        <move id="18" angle="-27.64432719011004"/>
        <move id="19" angle="-27.64432719011004"/>
        <move id="20" angle="38.663972970570725"/>
        <move id="21" angle="38.663972970570725"/>
    </slot>
    <slot delta="0.48097986990210895">
        <move id="2" angle="-63.026318647137686"/>
        <move id="3" angle="-63.026318647137686"/>
        <move id="4" angle="39.19030073215575"/>
        <move id="5" angle="39.19030073215575"/>
        <move id="6" angle="62.68526691808623"/>
        <move id="7" angle="62.68526691808623"/>
        <move id="8" angle="-28.018707310274298"/>
        <move id="9" angle="-28.018707310274298"/>
        <move id="10" angle="-1.6011323586547377"/>
        <move id="11" angle="-1.6011323586547377"/>
        <move id="12" angle="-5.145497757505558"/>
        <move id="13" angle="-5.145497757505558"/>
        <move id="14" angle="7.16046866433641"/>
        <move id="15" angle="7.16046866433641"/>
        <move id="16" angle="20.595910294646934"/>
        <move id="17" angle="20.595910294646934"/>
        <move id="18" angle="37.90441929771667"/>
        <move id="19" angle="37.90441929771667"/>
        <move id="20" angle="82.16759377267145"/>
        <move id="21" angle="82.16759377267145"/>
    </slot>
    <slot delta="0.1319789749212555">
        <move id="2" angle="-89.15308756691142"/>
        <move id="3" angle="-89.15308756691142"/>
        <move id="4" angle="44.359958682605864"/>
        <move id="5" angle="44.359958682605864"/>
        <move id="6" angle="84.85122133426063"/>
        <move id="7" angle="84.85122133426063"/>
        <move id="8" angle="-127.80005302163907"/>
        <move id="9" angle="-127.80005302163907"/>
        <move id="10" angle="7.719589576339093"/>
        <move id="11" angle="7.719589576339093"/>
        <move id="12" angle="-7.844343884350424"/>
        <move id="13" angle="-7.844343884350424"/>
        <move id="14" angle="55.6973163361626"/>
        <move id="15" angle="55.6973163361626"/>
        <move id="16" angle="3.0204820880792917"/>
        <move id="17" angle="3.0204820880792917"/>
        <move id="18" angle="2.3483037564815383"/>
        <move id="19" angle="2.3483037564815383"/>
        <move id="20" angle="-0.2926299561130339"/>
        <move id="21" angle="-0.2926299561130339"/>
    </slot>
    <slot delta="0.0602818103205402">
        <move id="2" angle="-71.28911151168788"/>
        <move id="3" angle="-71.28911151168788"/>
        <move id="4" angle="44.84344678798907"/>
        <move id="5" angle="44.84344678798907"/>
        <move id="6" angle="50.70643488624326"/>
        <move id="7" angle="50.70643488624326"/>
        <move id="8" angle="-92.32069127263318"/>
        <move id="9" angle="-92.32069127263318"/>
        <move id="10" angle="-16.354058852531843"/>
        <move id="11" angle="-16.354058852531843"/>
        <move id="12" angle="-43.860923507300434"/>
        <move id="13" angle="-43.860923507300434"/>
        <move id="14" angle="119.78835629072567"/>
        <move id="15" angle="119.78835629072567"/>
        <move id="16" angle="64.65543245481715"/>
        <move id="17" angle="64.65543245481715"/>
        <move id="18" angle="-91.05464236609265"/>
        <move id="19" angle="-91.05464236609265"/>
        <move id="20" angle="12.353867035412897"/>
        <move id="21" angle="12.353867035412897"/>
    </slot>
    <slot delta="0.10844829839517056">
        <move id="2" angle="-30.448156817992924"/>
        <move id="3" angle="-30.448156817992924"/>
        <move id="4" angle="24.724444561669234"/>
        <move id="5" angle="24.724444561669234"/>
        <move id="6" angle="3.420813835763094"/>
        <move id="7" angle="3.420813835763094"/>
        <move id="8" angle="-37.13132394880276"/>
        <move id="9" angle="-37.13132394880276"/>
        <move id="10" angle="-4.158307859442893"/>
        <move id="11" angle="-4.158307859442893"/>
        <move id="12" angle="-44.880373829521915"/>
        <move id="13" angle="-44.880373829521915"/>
        <move id="14" angle="14.699737844732091"/>
        <move id="15" angle="14.699737844732091"/>
        <move id="16" angle="50.03718572087548"/>
        <move id="17" angle="50.03718572087548"/>
        <move id="18" angle="-24.402679918045262"/>
        <move id="19" angle="-24.402679918045262"/>
        <move id="20" angle="81.62409190786711"/>
        <move id="21" angle="81.62409190786711"/>
    </slot>
</behavior>
