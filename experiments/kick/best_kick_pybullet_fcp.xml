<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.1769620446735168">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-21.680319712338182"/>
        <move id="3" angle="-6.751836228100405"/>
        <move id="4" angle="40.51374911519886"/>
        <move id="5" angle="-19.748468347100477"/>
        <move id="6" angle="7.875419009086141"/>
        <move id="7" angle="75.20999605281482"/>
        <move id="8" angle="-26.60788759083605"/>
        <move id="9" angle="-99.4410010263837"/>
        <move id="10" angle="54.96924989535307"/>
        <move id="11" angle="12.139879404459435"/>
        <move id="12" angle="8.276279765176469"/>
        <move id="13" angle="-14.493007406916094"/>
        <move id="14" angle="-91.236501684493"/>
        <move id="15" angle="-76.05617040239866"/>
        <move id="16" angle="23.10121216196442"/>
        <move id="17" angle="39.42284738922765"/>
        <move id="18" angle="55.39234302132561"/>
        <move id="19" angle="42.79997753621893"/>
        <move id="20" angle="29.18602853554905"/>
        <move id="21" angle="30.57238458784543"/>
    </slot>
    <slot delta="0.04106176292592291">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-18.91717453835211"/>
        <move id="3" angle="-27.191956354762212"/>
        <move id="4" angle="-13.294669833601342"/>
        <move id="5" angle="28.31371853113439"/>
        <move id="6" angle="6.602661607770692"/>
        <move id="7" angle="71.4816161242457"/>
        <move id="8" angle="-25.752450544285068"/>
        <move id="9" angle="-49.23487586458017"/>
        <move id="10" angle="21.1528281655322"/>
        <move id="11" angle="-21.250020056921365"/>
        <move id="12" angle="-28.15953855112716"/>
        <move id="13" angle="-43.0982511499614"/>
        <move id="14" angle="-59.71458360593893"/>
        <move id="15" angle="-114.87087252334604"/>
        <move id="16" angle="30.086428777935946"/>
        <move id="17" angle="1.6283489215654932"/>
        <move id="18" angle="65.87602582913033"/>
        <move id="19" angle="55.59156652064272"/>
        <move id="20" angle="11.090570033567163"/>
        <move id="21" angle="4.743940061385215"/>
    </slot>
    <slot delta="0.12948667928883856">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-29.68064480474029"/>
        <move id="3" angle="-13.91122612447105"/>
        <move id="4" angle="-23.753917690662163"/>
        <move id="5" angle="23.182319789501264"/>
        <move id="6" angle="-9.499792320932233"/>
        <move id="7" angle="54.45557513409092"/>
        <move id="8" angle="0.05211920956714167"/>
        <move id="9" angle="-31.616069138115286"/>
        <move id="10" angle="-14.416010544522088"/>
        <move id="11" angle="-34.328422288443875"/>
        <move id="12" angle="12.350992828732153"/>
        <move id="13" angle="-21.817816171635187"/>
        <move id="14" angle="-46.295588866857344"/>
        <move id="15" angle="-99.18512676161609"/>
        <move id="16" angle="10.341182105108828"/>
        <move id="17" angle="33.9388793621927"/>
        <move id="18" angle="93.28726230133044"/>
        <move id="19" angle="96.79957586743454"/>
        <move id="20" angle="14.513529285205657"/>
        <move id="21" angle="35.322321572047514"/>
    </slot>
</behavior>
