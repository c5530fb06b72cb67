<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.1769620446735168">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-21.680319712338182"/>
        <move id="rleg1" angle="-6.751836228100405"/>
        <move id="lleg2" angle="40.51374911519886"/>
        <move id="rleg2" angle="19.748468347100477"/>
        <move id="lleg3" angle="7.875419009086141"/>
        <move id="rleg3" angle="75.20999605281482"/>
        <move id="lleg4" angle="-26.60788759083605"/>
        <move id="rleg4" angle="-99.4410010263837"/>
        <move id="lleg5" angle="54.96924989535307"/>
        <move id="rleg5" angle="12.139879404459435"/>
        <move id="lleg6" angle="8.276279765176469"/>
        <move id="rleg6" angle="14.493007406916094"/>
        <move id="larm1" angle="-91.236501684493"/>
        <move id="rarm1" angle="-76.05617040239866"/>
        <move id="larm2" angle="23.10121216196442"/>
        <move id="rarm2" angle="-39.42284738922765"/>
        <move id="larm3" angle="-55.39234302132561"/>
        <move id="rarm3" angle="42.79997753621893"/>
        <move id="larm4" angle="-29.18602853554905"/>
        <move id="rarm4" angle="30.57238458784543"/>
    </slot>
    <slot delta="0.04106176292592291">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-18.91717453835211"/>
        <move id="rleg1" angle="-27.191956354762212"/>
        <move id="lleg2" angle="-13.294669833601342"/>
        <move id="rleg2" angle="-28.31371853113439"/>
        <move id="lleg3" angle="6.602661607770692"/>
        <move id="rleg3" angle="71.4816161242457"/>
        <move id="lleg4" angle="-25.752450544285068"/>
        <move id="rleg4" angle="-49.23487586458017"/>
        <move id="lleg5" angle="21.1528281655322"/>
        <move id="rleg5" angle="-21.250020056921365"/>
        <move id="lleg6" angle="-28.15953855112716"/>
        <move id="rleg6" angle="43.0982511499614"/>
        <move id="larm1" angle="-59.71458360593893"/>
        <move id="rarm1" angle="-114.87087252334604"/>
        <move id="larm2" angle="30.086428777935946"/>
        <move id="rarm2" angle="-1.6283489215654932"/>
        <move id="larm3" angle="-65.87602582913033"/>
        <move id="rarm3" angle="55.59156652064272"/>
        <move id="larm4" angle="-11.090570033567163"/>
        <move id="rarm4" angle="4.743940061385215"/>
    </slot>
    <slot delta="0.12948667928883856">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-29.68064480474029"/>
        <move id="rleg1" angle="-13.91122612447105"/>
        <move id="lleg2" angle="-23.753917690662163"/>
        <move id="rleg2" angle="-23.182319789501264"/>
        <move id="lleg3" angle="-9.499792320932233"/>
        <move id="rleg3" angle="54.45557513409092"/>
        <move id="lleg4" angle="0.05211920956714167"/>
        <move id="rleg4" angle="-31.616069138115286"/>
        <move id="lleg5" angle="-14.416010544522088"/>
        <move id="rleg5" angle="-34.328422288443875"/>
        <move id="lleg6" angle="12.350992828732153"/>
        <move id="rleg6" angle="21.817816171635187"/>
        <move id="larm1" angle="-46.295588866857344"/>
        <move id="rarm1" angle="-99.18512676161609"/>
        <move id="larm2" angle="10.341182105108828"/>
        <move id="rarm2" angle="-33.9388793621927"/>
        <move id="larm3" angle="-93.28726230133044"/>
        <move id="rarm3" angle="96.79957586743454"/>
        <move id="larm4" angle="-14.513529285205657"/>
        <move id="rarm4" angle="35.322321572047514"/>
    </slot>
</behavior>
