<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.11279116555395546">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-7.304245175338835"/>
        <move id="3" angle="-2.3528788355132946"/>
        <move id="4" angle="17.029279797425005"/>
        <move id="5" angle="-4.972131864742053"/>
        <move id="6" angle="41.53146344062094"/>
        <move id="7" angle="93.24129346144707"/>
        <move id="8" angle="-60.694864908319516"/>
        <move id="9" angle="-129.99969353157746"/>
        <move id="10" angle="53.750000991313506"/>
        <move id="11" angle="5.888428525667443"/>
        <move id="12" angle="10.916466498572476"/>
        <move id="13" angle="-22.94092891115305"/>
        <move id="14" angle="-88.85086102633277"/>
        <move id="15" angle="-106.78060830402212"/>
        <move id="16" angle="12.836826649527067"/>
        <move id="17" angle="6.476168118740944"/>
        <move id="18" angle="106.72545399536503"/>
        <move id="19" angle="88.16825236602969"/>
        <move id="20" angle="10.18681670133072"/>
        <move id="21" angle="9.727196541330615"/>
    </slot>
    <slot delta="0.04411368154012974">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.9899091633086741"/>
        <move id="3" angle="-61.78787690830052"/>
        <move id="4" angle="-0.3167269348700792"/>
        <move id="5" angle="-14.367490449037177"/>
        <move id="6" angle="-24.751295072026224"/>
        <move id="7" angle="81.61125866407686"/>
        <move id="8" angle="-4.416984087388585"/>
        <move id="9" angle="-4.565956939416736"/>
        <move id="10" angle="31.740578356529724"/>
        <move id="11" angle="6.983364392524557"/>
        <move id="12" angle="-3.8884396264998955"/>
        <move id="13" angle="-0.0025966039307832034"/>
        <move id="14" angle="-92.51210211232615"/>
        <move id="15" angle="-79.85493783461877"/>
        <move id="16" angle="4.561535189555819"/>
        <move id="17" angle="1.107846078749823"/>
        <move id="18" angle="89.88168912473236"/>
        <move id="19" angle="98.29223747194604"/>
        <move id="20" angle="10.536896177061934"/>
        <move id="21" angle="1.511730615590384"/>
    </slot>
</behavior>
