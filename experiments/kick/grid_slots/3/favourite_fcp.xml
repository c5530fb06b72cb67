<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: pycma's mean" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.2076256126240421">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.7574507618731232"/>
        <move id="3" angle="-7.01392925560441"/>
        <move id="4" angle="12.177777688634258"/>
        <move id="5" angle="0.7292743031927102"/>
        <move id="6" angle="38.22136176014627"/>
        <move id="7" angle="61.574351815854406"/>
        <move id="8" angle="-59.312707142571625"/>
        <move id="9" angle="-127.14165546448379"/>
        <move id="10" angle="74.72753020584312"/>
        <move id="11" angle="3.544271854144405"/>
        <move id="12" angle="-1.4333177929673155"/>
        <move id="13" angle="-0.0071412014429554915"/>
        <move id="14" angle="-72.21554976831345"/>
        <move id="15" angle="-101.91541399137976"/>
        <move id="16" angle="13.025029622034861"/>
        <move id="17" angle="-0.08645944043594511"/>
        <move id="18" angle="94.46163273545992"/>
        <move id="19" angle="82.09653496315305"/>
        <move id="20" angle="1.528431220518975"/>
        <move id="21" angle="0.7286415820275733"/>
    </slot>
    <slot delta="0.05600601117068418">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.9879590783093732"/>
        <move id="3" angle="-55.88014324127646"/>
        <move id="4" angle="12.422259174751474"/>
        <move id="5" angle="5.369405057907901"/>
        <move id="6" angle="-23.197731725569053"/>
        <move id="7" angle="85.32182648992102"/>
        <move id="8" angle="-1.594695999855574"/>
        <move id="9" angle="-5.028537598561954"/>
        <move id="10" angle="23.10876658914507"/>
        <move id="11" angle="-13.820490291371463"/>
        <move id="12" angle="17.031304340794918"/>
        <move id="13" angle="9.065506340785074"/>
        <move id="14" angle="-84.09794673765184"/>
        <move id="15" angle="-88.86972228024337"/>
        <move id="16" angle="7.022521795163087"/>
        <move id="17" angle="1.7034880474834893"/>
        <move id="18" angle="98.95357143725951"/>
        <move id="19" angle="83.04318096977116"/>
        <move id="20" angle="1.7526134444927308"/>
        <move id="21" angle="6.420582738792396"/>
    </slot>
    <slot delta="0.2838761377465976">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.026434068669622945"/>
        <move id="3" angle="-22.057398731468354"/>
        <move id="4" angle="4.229516981227199"/>
        <move id="5" angle="5.481799333913997"/>
        <move id="6" angle="-23.48462241327837"/>
        <move id="7" angle="79.53317963164616"/>
        <move id="8" angle="-10.949967695706441"/>
        <move id="9" angle="-5.428249334660364"/>
        <move id="10" angle="28.442340231370565"/>
        <move id="11" angle="12.081454990719138"/>
        <move id="12" angle="0.6135498606228893"/>
        <move id="13" angle="-28.020709965851992"/>
        <move id="14" angle="-100.18721951706775"/>
        <move id="15" angle="-86.89920645073585"/>
        <move id="16" angle="20.035760464787106"/>
        <move id="17" angle="-0.6986273474322502"/>
        <move id="18" angle="89.51885663739564"/>
        <move id="19" angle="83.9885485640925"/>
        <move id="20" angle="7.915138494329817"/>
        <move id="21" angle="9.865849408649053"/>
    </slot>
</behavior>
