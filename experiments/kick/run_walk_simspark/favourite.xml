<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="simspark" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.02867764087338386" task.switch_phase="0.2310510021617342" task.switch_slow="1.113519444984806" task.switch_pace="0.17510854742350407" behaviour.profile="linear">
    <slot delta="0.042558056274797466">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-32.57644180230561"/>
        <move id="rleg1" angle="-2.2762913279289805"/>
        <move id="lleg2" angle="18.03624918047575"/>
        <move id="rleg2" angle="15.006044059457523"/>
        <move id="lleg3" angle="24.661406780566942"/>
        <move id="rleg3" angle="36.618325336686844"/>
        <move id="lleg4" angle="-31.365316285516386"/>
        <move id="rleg4" angle="-127.14303134170183"/>
        <move id="lleg5" angle="59.599528491871354"/>
        <move id="rleg5" angle="46.90558703915235"/>
        <move id="lleg6" angle="9.240294417335114"/>
        <move id="rleg6" angle="-8.190815583351029"/>
        <move id="larm1" angle="-86.04607788029821"/>
        <move id="rarm1" angle="-40.34878339336772"/>
        <move id="larm2" angle="43.86722739883293"/>
        <move id="rarm2" angle="-10.518659253421319"/>
        <move id="larm3" angle="-29.22757665159655"/>
        <move id="rarm3" angle="36.68751208931464"/>
        <move id="larm4" angle="-59.084167030694076"/>
        <move id="rarm4" angle="87.75711403332818"/>
    </slot>
    <slot delta="0.040000000038368885">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-1.5156281351843148"/>
        <move id="rleg1" angle="0.9802725214502814"/>
        <move id="lleg2" angle="13.791201655956428"/>
        <move id="rleg2" angle="-4.948804633282904"/>
        <move id="lleg3" angle="5.841340783481382"/>
        <move id="rleg3" angle="96.88713232701491"/>
        <move id="lleg4" angle="-2.755374590647655"/>
        <move id="rleg4" angle="0.16026645930548966"/>
        <move id="lleg5" angle="41.02894925231786"/>
        <move id="rleg5" angle="37.308139076860876"/>
        <move id="lleg6" angle="1.834457520627872"/>
        <move id="rleg6" angle="28.45893316682507"/>
        <move id="larm1" angle="-89.17010019147179"/>
        <move id="rarm1" angle="-95.86000930788407"/>
        <move id="larm2" angle="30.963263844421785"/>
        <move id="rarm2" angle="-61.87520384208941"/>
        <move id="larm3" angle="-27.918707975769898"/>
        <move id="rarm3" angle="-7.15308136400629"/>
        <move id="larm4" angle="-40.60560158250273"/>
        <move id="rarm4" angle="70.5225678126898"/>
    </slot>
    <slot delta="0.046212498385968595">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-12.197957515865227"/>
        <move id="rleg1" angle="-27.729921525027954"/>
        <move id="lleg2" angle="18.945470249339387"/>
        <move id="rleg2" angle="-36.809770383951985"/>
        <move id="lleg3" angle="-11.86818367351114"/>
        <move id="rleg3" angle="42.40975217893017"/>
        <move id="lleg4" angle="-23.526175681075223"/>
        <move id="rleg4" angle="-35.66975480827917"/>
        <move id="lleg5" angle="73.54058918503564"/>
        <move id="rleg5" angle="19.38288334217016"/>
        <move id="lleg6" angle="3.0336193583213813"/>
        <move id="rleg6" angle="11.27906443258702"/>
        <move id="larm1" angle="-33.357755812488115"/>
        <move id="rarm1" angle="-102.98661614063793"/>
        <move id="larm2" angle="51.6464234784452"/>
        <move id="rarm2" angle="-52.74304816037432"/>
        <move id="larm3" angle="-101.48713968879896"/>
        <move id="rarm3" angle="71.85583123977877"/>
        <move id="larm4" angle="-79.3827596294694"/>
        <move id="rarm4" angle="43.219946931547184"/>
    </slot>
</behavior>
