<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="simspark" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.027381845122367802" task.switch_phase="0.23328083941134287" task.switch_slow="1.081463122820629" task.switch_pace="0.14482499826556616" behaviour.profile="linear">
    <slot delta="0.04002910911417606">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-32.557582138062266"/>
        <move id="rleg1" angle="-2.3240506097787588"/>
        <move id="lleg2" angle="19.637536681305924"/>
        <move id="rleg2" angle="15.622307963038416"/>
        <move id="lleg3" angle="22.30756837887813"/>
        <move id="rleg3" angle="36.38497302559433"/>
        <move id="lleg4" angle="-30.471469472245964"/>
        <move id="rleg4" angle="-127.80470902744585"/>
        <move id="lleg5" angle="57.0155896361347"/>
        <move id="rleg5" angle="46.007927618691916"/>
        <move id="lleg6" angle="10.755487151474604"/>
        <move id="rleg6" angle="-8.692506100782904"/>
        <move id="larm1" angle="-86.76646205053675"/>
        <move id="rarm1" angle="-40.67710492427976"/>
        <move id="larm2" angle="46.0310261806106"/>
        <move id="rarm2" angle="-10.426379519124481"/>
        <move id="larm3" angle="-29.086064656644993"/>
        <move id="rarm3" angle="41.03971022431422"/>
        <move id="larm4" angle="-60.34828169483952"/>
        <move id="rarm4" angle="87.57395274081401"/>
    </slot>
    <slot delta="0.040001363966859084">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.015552059342560653"/>
        <move id="rleg1" angle="0.5277685835233115"/>
        <move id="lleg2" angle="15.232979782621435"/>
        <move id="rleg2" angle="-4.736612530645409"/>
        <move id="lleg3" angle="5.576666357189623"/>
        <move id="rleg3" angle="96.22960220912961"/>
        <move id="lleg4" angle="-2.4548864324687543"/>
        <move id="rleg4" angle="0.8889655007644492"/>
        <move id="lleg5" angle="41.13388422829615"/>
        <move id="rleg5" angle="36.77957016626647"/>
        <move id="lleg6" angle="1.081358751472301"/>
        <move id="rleg6" angle="29.817641704237175"/>
        <move id="larm1" angle="-92.0297462607916"/>
        <move id="rarm1" angle="-95.02906678505875"/>
        <move id="larm2" angle="29.55661172869342"/>
        <move id="rarm2" angle="-60.27650046960961"/>
        <move id="larm3" angle="-26.25093018714061"/>
        <move id="rarm3" angle="-5.111232832565236"/>
        <move id="larm4" angle="-40.23515481183689"/>
        <move id="rarm4" angle="73.17944714036875"/>
    </slot>
    <slot delta="0.045319230269637044">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-14.394071923483445"/>
        <move id="rleg1" angle="-27.272371619739786"/>
        <move id="lleg2" angle="16.00677347673112"/>
        <move id="rleg2" angle="-36.23816181977746"/>
        <move id="lleg3" angle="-10.342572347985525"/>
        <move id="rleg3" angle="42.49794452375789"/>
        <move id="lleg4" angle="-24.48780632166615"/>
        <move id="rleg4" angle="-36.088029282681816"/>
        <move id="lleg5" angle="73.38431538996748"/>
        <move id="rleg5" angle="18.397371106910988"/>
        <move id="lleg6" angle="4.310909010298779"/>
        <move id="rleg6" angle="11.690071973708527"/>
        <move id="larm1" angle="-31.052876188994965"/>
        <move id="rarm1" angle="-101.07200150809587"/>
        <move id="larm2" angle="51.460473688289404"/>
        <move id="rarm2" angle="-52.927960018646196"/>
        <move id="larm3" angle="-102.90056035970267"/>
        <move id="rarm3" angle="71.53638729462631"/>
        <move id="larm4" angle="-79.64572767840495"/>
        <move id="rarm4" angle="44.04368479630263"/>
    </slot>
</behavior>
