<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.16651438544551897">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-5.007078328235089"/>
        <move id="rleg1" angle="-11.484998124851451"/>
        <move id="lleg2" angle="33.84940972010917"/>
        <move id="rleg2" angle="19.10644788876933"/>
        <move id="lleg3" angle="56.78582301740936"/>
        <move id="rleg3" angle="40.801920114599646"/>
        <move id="lleg4" angle="-75.72131490689192"/>
        <move id="rleg4" angle="-113.1158763517735"/>
        <move id="lleg5" angle="48.00988993032584"/>
        <move id="rleg5" angle="34.145784210429994"/>
        <move id="lleg6" angle="10.997844286235178"/>
        <move id="rleg6" angle="11.924269765942448"/>
        <move id="larm1" angle="-85.59091880393603"/>
        <move id="rarm1" angle="-61.58662909199349"/>
        <move id="larm2" angle="14.010009035125597"/>
        <move id="rarm2" angle="-0.5794180612379876"/>
        <move id="larm3" angle="-81.35498978162104"/>
        <move id="rarm3" angle="68.46906008047429"/>
        <move id="larm4" angle="-6.7110810603193585"/>
        <move id="rarm4" angle="1.5137393435929"/>
    </slot>
    <slot delta="0.06159668867673659">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="0.6116091779269368"/>
        <move id="rleg1" angle="-45.511625532866084"/>
        <move id="lleg2" angle="26.093886724630103"/>
        <move id="rleg2" angle="-4.9790029958887665"/>
        <move id="lleg3" angle="-15.239767070236057"/>
        <move id="rleg3" angle="72.31109743284567"/>
        <move id="lleg4" angle="-7.092972480572868"/>
        <move id="rleg4" angle="-0.5164096360484436"/>
        <move id="lleg5" angle="60.51488138835023"/>
        <move id="rleg5" angle="-25.216632011617797"/>
        <move id="lleg6" angle="7.125251838672803"/>
        <move id="rleg6" angle="-3.1779370353080907"/>
        <move id="larm1" angle="-114.81560349130518"/>
        <move id="rarm1" angle="-69.18252101229828"/>
        <move id="larm2" angle="2.7543396141401364"/>
        <move id="rarm2" angle="-1.3019898632205482"/>
        <move id="larm3" angle="-91.18132693650155"/>
        <move id="rarm3" angle="91.48858352770594"/>
        <move id="larm4" angle="0.9182295595072887"/>
        <move id="rarm4" angle="8.548384567578195"/>
    </slot>
    <slot delta="0.22906206240704613">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-4.255456165689964"/>
        <move id="rleg1" angle="-64.13135611213316"/>
        <move id="lleg2" angle="15.410702331382808"/>
        <move id="rleg2" angle="-10.370792615704737"/>
        <move id="lleg3" angle="-19.572686114153043"/>
        <move id="rleg3" angle="94.00035941418705"/>
        <move id="lleg4" angle="-6.563215681777102"/>
        <move id="rleg4" angle="-15.601869176112253"/>
        <move id="lleg5" angle="49.78489835997"/>
        <move id="rleg5" angle="-23.388898016483687"/>
        <move id="lleg6" angle="-8.664050404487405"/>
        <move id="rleg6" angle="18.486954376574914"/>
        <move id="larm1" angle="-84.33351474322446"/>
        <move id="rarm1" angle="-84.8610168443478"/>
        <move id="larm2" angle="9.682275666883783"/>
        <move id="rarm2" angle="0.9692872566632929"/>
        <move id="larm3" angle="-92.32191049164754"/>
        <move id="rarm3" angle="68.42234452876608"/>
        <move id="larm4" angle="-2.0540433378981504"/>
        <move id="rarm4" angle="4.017645659028445"/>
    </slot>
</behavior>
