<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.17579418687342444">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.682731737198715"/>
        <move id="rleg1" angle="-7.746036116188776"/>
        <move id="lleg2" angle="6.857122377972235"/>
        <move id="rleg2" angle="2.329982201332946"/>
        <move id="lleg3" angle="39.14037515016226"/>
        <move id="rleg3" angle="54.10120957438765"/>
        <move id="lleg4" angle="-76.70082713795331"/>
        <move id="rleg4" angle="-104.76005122131173"/>
        <move id="lleg5" angle="65.65351211278283"/>
        <move id="rleg5" angle="23.972505307305518"/>
        <move id="lleg6" angle="-7.417523912203933"/>
        <move id="rleg6" angle="11.584647544301504"/>
        <move id="larm1" angle="-71.72061161645208"/>
        <move id="rarm1" angle="-103.8949569329603"/>
        <move id="larm2" angle="4.041926539046674"/>
        <move id="rarm2" angle="-3.0265923526789678"/>
        <move id="larm3" angle="-100.548368815077"/>
        <move id="rarm3" angle="106.81892391945844"/>
        <move id="larm4" angle="-1.4084362327876434"/>
        <move id="rarm4" angle="3.4455945613467733"/>
    </slot>
    <slot delta="0.044661565568588885">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.8115367592768123"/>
        <move id="rleg1" angle="-63.79962025288372"/>
        <move id="lleg2" angle="-11.61229485903697"/>
        <move id="rleg2" angle="0.028961573540676966"/>
        <move id="lleg3" angle="-16.31961385458726"/>
        <move id="rleg3" angle="69.88439760197059"/>
        <move id="lleg4" angle="0.49001684463305395"/>
        <move id="rleg4" angle="-2.1138786220152426"/>
        <move id="lleg5" angle="21.53724013056027"/>
        <move id="rleg5" angle="0.40460923353386846"/>
        <move id="lleg6" angle="19.207140865936154"/>
        <move id="rleg6" angle="-17.44177357242133"/>
        <move id="larm1" angle="-89.57599710375328"/>
        <move id="rarm1" angle="-82.98761485446619"/>
        <move id="larm2" angle="2.957634797094478"/>
        <move id="rarm2" angle="-0.12665270105660653"/>
        <move id="larm3" angle="-107.98982928946705"/>
        <move id="rarm3" angle="86.1597531305724"/>
        <move id="larm4" angle="-3.629548530393187"/>
        <move id="rarm4" angle="6.196489867502668"/>
    </slot>
    <slot delta="0.26018555379443864">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.22138672828047845"/>
        <move id="rleg1" angle="-23.2038895347699"/>
        <move id="lleg2" angle="-7.45891958234812"/>
        <move id="rleg2" angle="0.6466985637259057"/>
        <move id="lleg3" angle="-20.129740025987555"/>
        <move id="rleg3" angle="88.66570207051561"/>
        <move id="lleg4" angle="-1.3940544863673665"/>
        <move id="rleg4" angle="-3.9040746304610394"/>
        <move id="lleg5" angle="21.135086325663465"/>
        <move id="rleg5" angle="13.470632672146685"/>
        <move id="lleg6" angle="-11.359615757969408"/>
        <move id="rleg6" angle="18.067140769994907"/>
        <move id="larm1" angle="-86.42049196470256"/>
        <move id="rarm1" angle="-70.92966666162485"/>
        <move id="larm2" angle="7.966458079048348"/>
        <move id="rarm2" angle="-1.6647163216283047"/>
        <move id="larm3" angle="-78.74253354985721"/>
        <move id="rarm3" angle="75.65108864385736"/>
        <move id="larm4" angle="-11.440873610177192"/>
        <move id="rarm4" angle="11.52344532249652"/>
    </slot>
</behavior>
