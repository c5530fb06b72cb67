<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.1972624370107032">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.12832687026268275"/>
        <move id="3" angle="0.4466958279706503"/>
        <move id="4" angle="10.594166081787584"/>
        <move id="5" angle="1.0382572286729328"/>
        <move id="6" angle="11.340626096611153"/>
        <move id="7" angle="56.709756290078985"/>
        <move id="8" angle="-53.16161392791148"/>
        <move id="9" angle="-124.48973670028897"/>
        <move id="10" angle="47.58372235538515"/>
        <move id="11" angle="22.20369964981853"/>
        <move id="12" angle="-3.7414450328447515"/>
        <move id="13" angle="2.9559269419156102"/>
        <move id="14" angle="-72.260133363244"/>
        <move id="15" angle="-69.739781962155"/>
        <move id="16" angle="16.57627075048738"/>
        <move id="17" angle="-0.7555530178975687"/>
        <move id="18" angle="62.8455319083033"/>
        <move id="19" angle="93.02073384952098"/>
        <move id="20" angle="-0.7344262700149642"/>
        <move id="21" angle="11.578877480031577"/>
    </slot>
    <slot delta="0.17041607705420767">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-2.4178898602569205"/>
        <move id="3" angle="-59.440986379253"/>
        <move id="4" angle="1.6885023681520686"/>
        <move id="5" angle="-12.13031973919604"/>
        <move id="6" angle="-24.133420361016828"/>
        <move id="7" angle="59.76675978211978"/>
        <move id="8" angle="-17.727026832751744"/>
        <move id="9" angle="-9.105992757685549"/>
        <move id="10" angle="29.33408254156536"/>
        <move id="11" angle="22.55204884187188"/>
        <move id="12" angle="-1.3946504320272908"/>
        <move id="13" angle="-12.017776861134998"/>
        <move id="14" angle="-87.93446783665738"/>
        <move id="15" angle="-98.62420701097552"/>
        <move id="16" angle="11.210960820611792"/>
        <move id="17" angle="-0.7026116600646262"/>
        <move id="18" angle="91.48849505484705"/>
        <move id="19" angle="68.36389923429408"/>
        <move id="20" angle="9.26455357215913"/>
        <move id="21" angle="7.983156727382763"/>
    </slot>
</behavior>
