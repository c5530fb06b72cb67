<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="simspark" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" task.approach="walk" task.approach_gait="experiments/walk/best_gait.xml" task.approach_distance="[1.0, 2.0]" task.switch_distance="0.02679718440750604" task.switch_phase="0.2463660819880618" task.switch_slow="1.131678585589565" task.switch_pace="0.15165188234008847" behaviour.profile="linear">
    <slot delta="0.0429227202515563">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-30.478890904681386"/>
        <move id="3" angle="-1.3643350321366654"/>
        <move id="4" angle="19.88024060944838"/>
        <move id="5" angle="-15.519041090884663"/>
        <move id="6" angle="25.91781073266015"/>
        <move id="7" angle="36.9592467227981"/>
        <move id="8" angle="-37.191482988633155"/>
        <move id="9" angle="-125.61494164090053"/>
        <move id="10" angle="58.62634374887928"/>
        <move id="11" angle="46.76811962184229"/>
        <move id="12" angle="10.29426787765344"/>
        <move id="13" angle="8.470207367308571"/>
        <move id="14" angle="-85.03859542581793"/>
        <move id="15" angle="-38.436892281038894"/>
        <move id="16" angle="42.28413213690814"/>
        <move id="17" angle="8.422617162559298"/>
        <move id="18" angle="33.070300943336505"/>
        <move id="19" angle="36.61120476661441"/>
        <move id="20" angle="58.055719243013506"/>
        <move id="21" angle="87.64892680707226"/>
    </slot>
    <slot delta="0.04000964766754304">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-1.0064563604783245"/>
        <move id="3" angle="0.9783091316008097"/>
        <move id="4" angle="14.896337036873149"/>
        <move id="5" angle="7.453328757752978"/>
        <move id="6" angle="6.8288656637711505"/>
        <move id="7" angle="96.07766289004644"/>
        <move id="8" angle="-2.9840094113168405"/>
        <move id="9" angle="-0.3481095671397867"/>
        <move id="10" angle="43.308367657769054"/>
        <move id="11" angle="36.47726248986181"/>
        <move id="12" angle="3.6830912171554218"/>
        <move id="13" angle="-29.663428666137584"/>
        <move id="14" angle="-92.4443506082017"/>
        <move id="15" angle="-98.35280925036471"/>
        <move id="16" angle="29.524088005812672"/>
        <move id="17" angle="63.54823960448165"/>
        <move id="18" angle="30.376443759121102"/>
        <move id="19" angle="-6.630359759395191"/>
        <move id="20" angle="42.33450446118969"/>
        <move id="21" angle="74.5190316898838"/>
    </slot>
    <slot delta="0.05661260894282463">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-14.781781568777575"/>
        <move id="3" angle="-24.75367653627513"/>
        <move id="4" angle="18.894707278855265"/>
        <move id="5" angle="34.19297975712129"/>
        <move id="6" angle="-12.872794627145293"/>
        <move id="7" angle="39.948726465124636"/>
        <move id="8" angle="-23.843708038313984"/>
        <move id="9" angle="-31.90138162105756"/>
        <move id="10" angle="73.97126093236584"/>
        <move id="11" angle="15.761055112762207"/>
        <move id="12" angle="7.091149563945635"/>
        <move id="13" angle="-10.965195447299848"/>
        <move id="14" angle="-33.22917761053835"/>
        <move id="15" angle="-102.0356764032618"/>
        <move id="16" angle="51.94204319381054"/>
        <move id="17" angle="50.25726243994914"/>
        <move id="18" angle="101.60403504683352"/>
        <move id="19" angle="71.98376470693964"/>
        <move id="20" angle="79.91843868370475"/>
        <move id="21" angle="45.31341924707055"/>
    </slot>
</behavior>
