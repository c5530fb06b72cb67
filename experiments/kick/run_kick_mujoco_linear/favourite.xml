<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.1972177059365652">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-3.8713970968133182"/>
        <move id="rleg1" angle="-8.495825783936933"/>
        <move id="lleg2" angle="26.476980744261795"/>
        <move id="rleg2" angle="20.46846237307176"/>
        <move id="lleg3" angle="34.56579278683432"/>
        <move id="rleg3" angle="52.74013914626438"/>
        <move id="lleg4" angle="-10.155408911449314"/>
        <move id="rleg4" angle="-65.67938675656774"/>
        <move id="lleg5" angle="43.04458130524226"/>
        <move id="rleg5" angle="28.5717814920514"/>
        <move id="lleg6" angle="-13.068987778497483"/>
        <move id="rleg6" angle="30.719214564942376"/>
        <move id="larm1" angle="-104.66809289360714"/>
        <move id="rarm1" angle="-56.18934146262144"/>
        <move id="larm2" angle="54.34421975958447"/>
        <move id="rarm2" angle="-56.732746127497094"/>
        <move id="larm3" angle="-38.3472510336844"/>
        <move id="rarm3" angle="51.6365382068629"/>
        <move id="larm4" angle="-14.078731787471192"/>
        <move id="rarm4" angle="45.48012291279664"/>
    </slot>
    <slot delta="0.04175493817497808">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-46.098922826640404"/>
        <move id="rleg1" angle="-4.425762453265058"/>
        <move id="lleg2" angle="6.802441531046409"/>
        <move id="rleg2" angle="-22.094149500544855"/>
        <move id="lleg3" angle="32.90240068009538"/>
        <move id="rleg3" angle="87.28102665952238"/>
        <move id="lleg4" angle="-46.52650824982314"/>
        <move id="rleg4" angle="-25.286908374437196"/>
        <move id="lleg5" angle="33.13633820048027"/>
        <move id="rleg5" angle="-34.46187860600906"/>
        <move id="lleg6" angle="-42.18836924149216"/>
        <move id="rleg6" angle="39.42812869145312"/>
        <move id="larm1" angle="-82.52972872031852"/>
        <move id="rarm1" angle="-117.6825290746944"/>
        <move id="larm2" angle="46.25017935767987"/>
        <move id="rarm2" angle="-41.55831757542422"/>
        <move id="larm3" angle="-42.79636220002921"/>
        <move id="rarm3" angle="60.30477914908092"/>
        <move id="larm4" angle="-20.00775899725116"/>
        <move id="rarm4" angle="13.932781467611635"/>
    </slot>
    <slot delta="0.13285324436941587">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-10.574692546924638"/>
        <move id="rleg1" angle="0.4139306600376713"/>
        <move id="lleg2" angle="-7.573849239245369"/>
        <move id="rleg2" angle="-9.449372763775699"/>
        <move id="lleg3" angle="13.651210883445152"/>
        <move id="rleg3" angle="46.1120128796331"/>
        <move id="lleg4" angle="-17.59692278999234"/>
        <move id="rleg4" angle="-23.307256653576808"/>
        <move id="lleg5" angle="14.210307176329351"/>
        <move id="rleg5" angle="-6.759838161194871"/>
        <move id="lleg6" angle="10.486653114122973"/>
        <move id="rleg6" angle="17.004471772781613"/>
        <move id="larm1" angle="-75.98728668434832"/>
        <move id="rarm1" angle="-69.13695936798177"/>
        <move id="larm2" angle="47.291506815965455"/>
        <move id="rarm2" angle="-44.586185729287074"/>
        <move id="larm3" angle="-119.71546200479257"/>
        <move id="rarm3" angle="81.9352092276074"/>
        <move id="larm4" angle="-17.735192989411626"/>
        <move id="rarm4" angle="54.70768419319302"/>
    </slot>
</behavior>
