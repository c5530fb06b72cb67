<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4994590483077515">
        <move id="lleg1" angle="-24.985253571289636"/>
        <move id="rleg1" angle="-24.985253571289636"/>
        <move id="lleg2" angle="6.771484920125138"/>
        <move id="rleg2" angle="-6.771484920125138"/>
        <move id="lleg3" angle="47.16717411399577"/>
        <move id="rleg3" angle="47.16717411399577"/>
        <move id="lleg4" angle="0.4387114942137984"/>
        <move id="rleg4" angle="0.4387114942137984"/>
        <move id="lleg5" angle="74.2020936634327"/>
        <move id="rleg5" angle="74.2020936634327"/>
        <move id="lleg6" angle="-26.453752540363688"/>
        <move id="rleg6" angle="26.453752540363688"/>
        <move id="larm1" angle="43.02030874567197"/>
        <move id="rarm1" angle="43.02030874567197"/>
        <move id="larm2" angle="86.6287058269398"/>
        <move id="rarm2" angle="-86.6287058269398"/>
        <move id="larm3" angle="27.64432719011004"/>
        <move id="rarm3" angle="-27.64432719011004"/>
        <move id="larm4" angle="-38.663972970570725"/>
        <move id="rarm4" angle="38.663972970570725"/>
    </slot>
    <slot delta="0.48097986990210895">
        <move id="lleg1" angle="-63.026318647137686"/>
        <move id="rleg1" angle="-63.026318647137686"/>
        <move id="lleg2" angle="39.19030073215575"/>
        <move id="rleg2" angle="-39.19030073215575"/>
        <move id="lleg3" angle="62.68526691808623"/>
        <move id="rleg3" angle="62.68526691808623"/>
        <move id="lleg4" angle="-28.018707310274298"/>
        <move id="rleg4" angle="-28.018707310274298"/>
        <move id="lleg5" angle="-1.6011323586547377"/>
        <move id="rleg5" angle="-1.6011323586547377"/>
        <move id="lleg6" angle="-5.145497757505558"/>
        <move id="rleg6" angle="5.145497757505558"/>
        <move id="larm1" angle="7.16046866433641"/>
        <move id="rarm1" angle="7.16046866433641"/>
        <move id="larm2" angle="20.595910294646934"/>
        <move id="rarm2" angle="-20.595910294646934"/>
        <move id="larm3" angle="-37.90441929771667"/>
        <move id="rarm3" angle="37.90441929771667"/>
        <move id="larm4" angle="-82.16759377267145"/>
        <move id="rarm4" angle="82.16759377267145"/>
    </slot>
    <slot delta="0.1319789749212555">
        <move id="lleg1" angle="-89.15308756691142"/>
        <move id="rleg1" angle="-89.15308756691142"/>
        <move id="lleg2" angle="44.359958682605864"/>
        <move id="rleg2" angle="-44.359958682605864"/>
        <move id="lleg3" angle="84.85122133426063"/>
        <move id="rleg3" angle="84.85122133426063"/>
        <move id="lleg4" angle="-127.80005302163907"/>
        <move id="rleg4" angle="-127.80005302163907"/>
        <move id="lleg5" angle="7.719589576339093"/>
        <move id="rleg5" angle="7.719589576339093"/>
        <move id="lleg6" angle="-7.844343884350424"/>
        <move id="rleg6" angle="7.844343884350424"/>
        <move id="larm1" angle="55.6973163361626"/>
        <move id="rarm1" angle="55.6973163361626"/>
        <move id="larm2" angle="3.0204820880792917"/>
        <move id="rarm2" angle="-3.0204820880792917"/>
        <move id="larm3" angle="-2.3483037564815383"/>
        <move id="rarm3" angle="2.3483037564815383"/>
        <move id="larm4" angle="0.2926299561130339"/>
        <move id="rarm4" angle="-0.2926299561130339"/>
    </slot>
    <slot delta="0.0602818103205402">
        <move id="lleg1" angle="-71.28911151168788"/>
        <move id="rleg1" angle="-71.28911151168788"/>
        <move id="lleg2" angle="44.84344678798907"/>
        <move id="rleg2" angle="-44.84344678798907"/>
        <move id="lleg3" angle="50.70643488624326"/>
        <move id="rleg3" angle="50.70643488624326"/>
        <move id="lleg4" angle="-92.32069127263318"/>
        <move id="rleg4" angle="-92.32069127263318"/>
        <move id="lleg5" angle="-16.354058852531843"/>
        <move id="rleg5" angle="-16.354058852531843"/>
        <move id="lleg6" angle="-43.860923507300434"/>
        <move id="rleg6" angle="43.860923507300434"/>
        <move id="larm1" angle="119.78835629072567"/>
        <move id="rarm1" angle="119.78835629072567"/>
        <move id="larm2" angle="64.65543245481715"/>
        <move id="rarm2" angle="-64.65543245481715"/>
        <move id="larm3" angle="91.05464236609265"/>
        <move id="rarm3" angle="-91.05464236609265"/>
        <move id="larm4" angle="-12.353867035412897"/>
        <move id="rarm4" angle="12.353867035412897"/>
    </slot>
    <slot delta="0.10844829839517056">
        <move id="lleg1" angle="-30.448156817992924"/>
        <move id="rleg1" angle="-30.448156817992924"/>
        <move id="lleg2" angle="24.724444561669234"/>
        <move id="rleg2" angle="-24.724444561669234"/>
        <move id="lleg3" angle="3.420813835763094"/>
        <move id="rleg3" angle="3.420813835763094"/>
        <move id="lleg4" angle="-37.13132394880276"/>
        <move id="rleg4" angle="-37.13132394880276"/>
        <move id="lleg5" angle="-4.158307859442893"/>
        <move id="rleg5" angle="-4.158307859442893"/>
        <move id="lleg6" angle="-44.880373829521915"/>
        <move id="rleg6" angle="44.880373829521915"/>
        <move id="larm1" angle="14.699737844732091"/>
        <move id="rarm1" angle="14.699737844732091"/>
        <move id="larm2" angle="50.03718572087548"/>
        <move id="rarm2" angle="-50.03718572087548"/>
        <move id="larm3" angle="24.402679918045262"/>
        <move id="rarm3" angle="-24.402679918045262"/>
        <move id="larm4" angle="-81.62409190786711"/>
        <move id="rarm4" angle="81.62409190786711"/>
    </slot>
</behavior>
