<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.13626967635356935">
        <move id="lleg1" angle="-13.602699540385574"/>
        <move id="rleg1" angle="-13.602699540385574"/>
        <move id="lleg2" angle="35.98084879636101"/>
        <move id="rleg2" angle="-35.98084879636101"/>
        <move id="lleg3" angle="5.015139541437119"/>
        <move id="rleg3" angle="5.015139541437119"/>
        <move id="lleg4" angle="-23.053989755296172"/>
        <move id="rleg4" angle="-23.053989755296172"/>
        <move id="lleg5" angle="-36.179727808328394"/>
        <move id="rleg5" angle="-36.179727808328394"/>
        <move id="lleg6" angle="-22.961379109696495"/>
        <move id="rleg6" angle="22.961379109696495"/>
        <move id="larm1" angle="-116.03021730940308"/>
        <move id="rarm1" angle="-116.03021730940308"/>
        <move id="larm2" angle="84.89915418982534"/>
        <move id="rarm2" angle="-84.89915418982534"/>
        <move id="larm3" angle="-39.93111768813441"/>
        <move id="rarm3" angle="39.93111768813441"/>
        <move id="larm4" angle="-38.659981232997694"/>
        <move id="rarm4" angle="38.659981232997694"/>
    </slot>
    <slot delta="0.09468675136020455">
        <move id="lleg1" angle="-58.791649972693094"/>
        <move id="rleg1" angle="-58.791649972693094"/>
        <move id="lleg2" angle="12.10977817377429"/>
        <move id="rleg2" angle="-12.10977817377429"/>
        <move id="lleg3" angle="79.17795783431053"/>
        <move id="rleg3" angle="79.17795783431053"/>
        <move id="lleg4" angle="-48.274097616489975"/>
        <move id="rleg4" angle="-48.274097616489975"/>
        <move id="lleg5" angle="70.1816686849632"/>
        <move id="rleg5" angle="70.1816686849632"/>
        <move id="lleg6" angle="-24.664325279984574"/>
        <move id="rleg6" angle="24.664325279984574"/>
        <move id="larm1" angle="60.104921246002704"/>
        <move id="rarm1" angle="60.104921246002704"/>
        <move id="larm2" angle="93.62198263355315"/>
        <move id="rarm2" angle="-93.62198263355315"/>
        <move id="larm3" angle="45.22172143085226"/>
        <move id="rarm3" angle="-45.22172143085226"/>
        <move id="larm4" angle="-30.933328161585308"/>
        <move id="rarm4" angle="30.933328161585308"/>
    </slot>
    <slot delta="0.24254061800756013">
        <move id="lleg1" angle="-51.546656225473384"/>
        <move id="rleg1" angle="-51.546656225473384"/>
        <move id="lleg2" angle="43.38733716769069"/>
        <move id="rleg2" angle="-43.38733716769069"/>
        <move id="lleg3" angle="16.099362875179704"/>
        <move id="rleg3" angle="16.099362875179704"/>
        <move id="lleg4" angle="-65.75622265620697"/>
        <move id="rleg4" angle="-65.75622265620697"/>
        <move id="lleg5" angle="73.73191771045053"/>
        <move id="rleg5" angle="73.73191771045053"/>
        <move id="lleg6" angle="20.35754451853298"/>
        <move id="rleg6" angle="-20.35754451853298"/>
        <move id="larm1" angle="-37.721037993314155"/>
        <move id="rarm1" angle="-37.721037993314155"/>
        <move id="larm2" angle="16.485750147104856"/>
        <move id="rarm2" angle="-16.485750147104856"/>
        <move id="larm3" angle="-65.35291703666006"/>
        <move id="rarm3" angle="65.35291703666006"/>
        <move id="larm4" angle="-89.15080942329169"/>
        <move id="rarm4" angle="89.15080942329169"/>
    </slot>
    <slot delta="0.40594226630214525">
        <move id="lleg1" angle="-50.675248135005646"/>
        <move id="rleg1" angle="-50.675248135005646"/>
        <move id="lleg2" angle="-19.453053216788103"/>
        <move id="rleg2" angle="19.453053216788103"/>
        <move id="lleg3" angle="95.13584048141388"/>
        <move id="rleg3" angle="95.13584048141388"/>
        <move id="lleg4" angle="-6.181898558334002"/>
        <move id="rleg4" angle="-6.181898558334002"/>
        <move id="lleg5" angle="-8.546188148743042"/>
        <move id="rleg5" angle="-8.546188148743042"/>
        <move id="lleg6" angle="-32.966625759213386"/>
        <move id="rleg6" angle="32.966625759213386"/>
        <move id="larm1" angle="77.21467565226031"/>
        <move id="rarm1" angle="77.21467565226031"/>
        <move id="larm2" angle="71.35306741174703"/>
        <move id="rarm2" angle="-71.35306741174703"/>
        <move id="larm3" angle="1.498660231894051"/>
        <move id="rarm3" angle="-1.498660231894051"/>
        <move id="larm4" angle="-0.8791734233072717"/>
        <move id="rarm4" angle="0.8791734233072717"/>
    </slot>
    <slot delta="0.19328845596803354">
        <move id="lleg1" angle="-35.72438876711534"/>
        <move id="rleg1" angle="-35.72438876711534"/>
        <move id="lleg2" angle="44.984035307546606"/>
        <move id="rleg2" angle="-44.984035307546606"/>
        <move id="lleg3" angle="48.58617764131406"/>
        <move id="rleg3" angle="48.58617764131406"/>
        <move id="lleg4" angle="-127.75128562313755"/>
        <move id="rleg4" angle="-127.75128562313755"/>
        <move id="lleg5" angle="13.727776027366573"/>
        <move id="rleg5" angle="13.727776027366573"/>
        <move id="lleg6" angle="-42.440615685019964"/>
        <move id="rleg6" angle="42.440615685019964"/>
        <move id="larm1" angle="-62.006355145451344"/>
        <move id="rarm1" angle="-62.006355145451344"/>
        <move id="larm2" angle="85.83748292259408"/>
        <move id="rarm2" angle="-85.83748292259408"/>
        <move id="larm3" angle="-55.83516262449584"/>
        <move id="rarm3" angle="55.83516262449584"/>
        <move id="larm4" angle="-0.23384034269180276"/>
        <move id="rarm4" angle="0.23384034269180276"/>
    </slot>
</behavior>
