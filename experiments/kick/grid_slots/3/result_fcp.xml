<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.17579418687342444">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.682731737198715"/>
        <move id="3" angle="-7.746036116188776"/>
        <move id="4" angle="6.857122377972235"/>
        <move id="5" angle="-2.329982201332946"/>
        <move id="6" angle="39.14037515016226"/>
        <move id="7" angle="54.10120957438765"/>
        <move id="8" angle="-76.70082713795331"/>
        <move id="9" angle="-104.76005122131173"/>
        <move id="10" angle="65.65351211278283"/>
        <move id="11" angle="23.972505307305518"/>
        <move id="12" angle="-7.417523912203933"/>
        <move id="13" angle="-11.584647544301504"/>
        <move id="14" angle="-71.72061161645208"/>
        <move id="15" angle="-103.8949569329603"/>
        <move id="16" angle="4.041926539046674"/>
        <move id="17" angle="3.0265923526789678"/>
        <move id="18" angle="100.548368815077"/>
        <move id="19" angle="106.81892391945844"/>
        <move id="20" angle="1.4084362327876434"/>
        <move id="21" angle="3.4455945613467733"/>
    </slot>
    <slot delta="0.044661565568588885">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.8115367592768123"/>
        <move id="3" angle="-63.79962025288372"/>
        <move id="4" angle="-11.61229485903697"/>
        <move id="5" angle="-0.028961573540676966"/>
        <move id="6" angle="-16.31961385458726"/>
        <move id="7" angle="69.88439760197059"/>
        <move id="8" angle="0.49001684463305395"/>
        <move id="9" angle="-2.1138786220152426"/>
        <move id="10" angle="21.53724013056027"/>
        <move id="11" angle="0.40460923353386846"/>
        <move id="12" angle="19.207140865936154"/>
        <move id="13" angle="17.44177357242133"/>
        <move id="14" angle="-89.57599710375328"/>
        <move id="15" angle="-82.98761485446619"/>
        <move id="16" angle="2.957634797094478"/>
        <move id="17" angle="0.12665270105660653"/>
        <move id="18" angle="107.98982928946705"/>
        <move id="19" angle="86.1597531305724"/>
        <move id="20" angle="3.629548530393187"/>
        <move id="21" angle="6.196489867502668"/>
    </slot>
    <slot delta="0.26018555379443864">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-0.22138672828047845"/>
        <move id="3" angle="-23.2038895347699"/>
        <move id="4" angle="-7.45891958234812"/>
        <move id="5" angle="-0.6466985637259057"/>
        <move id="6" angle="-20.129740025987555"/>
        <move id="7" angle="88.66570207051561"/>
        <move id="8" angle="-1.3940544863673665"/>
        <move id="9" angle="-3.9040746304610394"/>
        <move id="10" angle="21.135086325663465"/>
        <move id="11" angle="13.470632672146685"/>
        <move id="12" angle="-11.359615757969408"/>
        <move id="13" angle="-18.067140769994907"/>
        <move id="14" angle="-86.42049196470256"/>
        <move id="15" angle="-70.92966666162485"/>
        <move id="16" angle="7.966458079048348"/>
        <move id="17" angle="1.6647163216283047"/>
        <move id="18" angle="78.74253354985721"/>
        <move id="19" angle="75.65108864385736"/>
        <move id="20" angle="11.440873610177192"/>
        <move id="21" angle="11.52344532249652"/>
    </slot>
</behavior>
