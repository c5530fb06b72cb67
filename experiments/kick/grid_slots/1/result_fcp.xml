<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.16038375915175807">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-4.765079887498928"/>
        <move id="3" angle="-2.167567485841495"/>
        <move id="4" angle="6.016861901832655"/>
        <move id="5" angle="1.0824139311256573"/>
        <move id="6" angle="55.89139613272082"/>
        <move id="7" angle="90.49163379639447"/>
        <move id="8" angle="-62.997572646251385"/>
        <move id="9" angle="-127.00503722516905"/>
        <move id="10" angle="55.36549155403073"/>
        <move id="11" angle="21.654512397149027"/>
        <move id="12" angle="12.788804906164387"/>
        <move id="13" angle="-11.679284999302233"/>
        <move id="14" angle="-92.06866482949204"/>
        <move id="15" angle="-109.38979017675521"/>
        <move id="16" angle="12.819885315909742"/>
        <move id="17" angle="-0.2207971161286224"/>
        <move id="18" angle="119.97811139271882"/>
        <move id="19" angle="96.32941614956454"/>
        <move id="20" angle="14.224299969997439"/>
        <move id="21" angle="7.667200170271331"/>
    </slot>
    <slot delta="0.05678801318373272">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.7799950095971511"/>
        <move id="3" angle="-63.42751225037101"/>
        <move id="4" angle="15.333491628063939"/>
        <move id="5" angle="-3.512172357088815"/>
        <move id="6" angle="-23.892131004910276"/>
        <move id="7" angle="77.29265931816624"/>
        <move id="8" angle="-6.3391533516322625"/>
        <move id="9" angle="-4.427300687591298"/>
        <move id="10" angle="25.397677290892773"/>
        <move id="11" angle="31.776304773723467"/>
        <move id="12" angle="-0.3715457318514481"/>
        <move id="13" angle="-13.511608541745566"/>
        <move id="14" angle="-79.64395632673836"/>
        <move id="15" angle="-82.9858377558393"/>
        <move id="16" angle="8.347989638027803"/>
        <move id="17" angle="16.348554117151526"/>
        <move id="18" angle="79.14453936754597"/>
        <move id="19" angle="105.99970238840558"/>
        <move id="20" angle="-0.6344497940419274"/>
        <move id="21" angle="10.380025555910839"/>
    </slot>
</behavior>
