<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.2076256126240421">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.7574507618731232"/>
        <move id="rleg1" angle="-7.01392925560441"/>
        <move id="lleg2" angle="12.177777688634258"/>
        <move id="rleg2" angle="-0.7292743031927102"/>
        <move id="lleg3" angle="38.22136176014627"/>
        <move id="rleg3" angle="61.574351815854406"/>
        <move id="lleg4" angle="-59.312707142571625"/>
        <move id="rleg4" angle="-127.14165546448379"/>
        <move id="lleg5" angle="74.72753020584312"/>
        <move id="rleg5" angle="3.544271854144405"/>
        <move id="lleg6" angle="-1.4333177929673155"/>
        <move id="rleg6" angle="0.0071412014429554915"/>
        <move id="larm1" angle="-72.21554976831345"/>
        <move id="rarm1" angle="-101.91541399137976"/>
        <move id="larm2" angle="13.025029622034861"/>
        <move id="rarm2" angle="0.08645944043594511"/>
        <move id="larm3" angle="-94.46163273545992"/>
        <move id="rarm3" angle="82.09653496315305"/>
        <move id="larm4" angle="-1.528431220518975"/>
        <move id="rarm4" angle="0.7286415820275733"/>
    </slot>
    <slot delta="0.05600601117068418">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.9879590783093732"/>
        <move id="rleg1" angle="-55.88014324127646"/>
        <move id="lleg2" angle="12.422259174751474"/>
        <move id="rleg2" angle="-5.369405057907901"/>
        <move id="lleg3" angle="-23.197731725569053"/>
        <move id="rleg3" angle="85.32182648992102"/>
        <move id="lleg4" angle="-1.594695999855574"/>
        <move id="rleg4" angle="-5.028537598561954"/>
        <move id="lleg5" angle="23.10876658914507"/>
        <move id="rleg5" angle="-13.820490291371463"/>
        <move id="lleg6" angle="17.031304340794918"/>
        <move id="rleg6" angle="-9.065506340785074"/>
        <move id="larm1" angle="-84.09794673765184"/>
        <move id="rarm1" angle="-88.86972228024337"/>
        <move id="larm2" angle="7.022521795163087"/>
        <move id="rarm2" angle="-1.7034880474834893"/>
        <move id="larm3" angle="-98.95357143725951"/>
        <move id="rarm3" angle="83.04318096977116"/>
        <move id="larm4" angle="-1.7526134444927308"/>
        <move id="rarm4" angle="6.420582738792396"/>
    </slot>
    <slot delta="0.2838761377465976">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.026434068669622945"/>
        <move id="rleg1" angle="-22.057398731468354"/>
        <move id="lleg2" angle="4.229516981227199"/>
        <move id="rleg2" angle="-5.481799333913997"/>
        <move id="lleg3" angle="-23.48462241327837"/>
        <move id="rleg3" angle="79.53317963164616"/>
        <move id="lleg4" angle="-10.949967695706441"/>
        <move id="rleg4" angle="-5.428249334660364"/>
        <move id="lleg5" angle="28.442340231370565"/>
        <move id="rleg5" angle="12.081454990719138"/>
        <move id="lleg6" angle="0.6135498606228893"/>
        <move id="rleg6" angle="28.020709965851992"/>
        <move id="larm1" angle="-100.18721951706775"/>
        <move id="rarm1" angle="-86.89920645073585"/>
        <move id="larm2" angle="20.035760464787106"/>
        <move id="rarm2" angle="0.6986273474322502"/>
        <move id="larm3" angle="-89.51885663739564"/>
        <move id="rarm3" angle="83.9885485640925"/>
        <move id="larm4" angle="-7.915138494329817"/>
        <move id="rarm4" angle="9.865849408649053"/>
    </slot>
</behavior>
