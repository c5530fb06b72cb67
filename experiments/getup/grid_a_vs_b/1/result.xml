<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4930526804519804">
        <move id="lleg1" angle="-52.72990521252123"/>
        <move id="rleg1" angle="-52.72990521252123"/>
        <move id="lleg2" angle="2.6672028547186777"/>
        <move id="rleg2" angle="-2.6672028547186777"/>
        <move id="lleg3" angle="47.8538145280329"/>
        <move id="rleg3" angle="47.8538145280329"/>
        <move id="lleg4" angle="-5.467064473696638"/>
        <move id="rleg4" angle="-5.467064473696638"/>
        <move id="lleg5" angle="43.812582766034694"/>
        <move id="rleg5" angle="43.812582766034694"/>
        <move id="lleg6" angle="3.9322687042102373"/>
        <move id="rleg6" angle="-3.9322687042102373"/>
        <move id="larm1" angle="80.41264106890547"/>
        <move id="rarm1" angle="80.41264106890547"/>
        <move id="larm2" angle="94.88398430580418"/>
        <move id="rarm2" angle="-94.88398430580418"/>
        <move id="larm3" angle="-75.73670045434159"/>
        <move id="rarm3" angle="75.73670045434159"/>
        <move id="larm4" angle="-11.113075702109327"/>
        <move id="rarm4" angle="11.113075702109327"/>
    </slot>
    <slot delta="0.442395867939968">
        <move id="lleg1" angle="-87.20621809213083"/>
        <move id="rleg1" angle="-87.20621809213083"/>
        <move id="lleg2" angle="-21.274070965747562"/>
        <move id="rleg2" angle="21.274070965747562"/>
        <move id="lleg3" angle="82.94190774058895"/>
        <move id="rleg3" angle="82.94190774058895"/>
        <move id="lleg4" angle="-89.93876786161677"/>
        <move id="rleg4" angle="-89.93876786161677"/>
        <move id="lleg5" angle="-31.29930440236363"/>
        <move id="rleg5" angle="-31.29930440236363"/>
        <move id="lleg6" angle="17.3878631062385"/>
        <move id="rleg6" angle="-17.3878631062385"/>
        <move id="larm1" angle="30.261036752986158"/>
        <move id="rarm1" angle="30.261036752986158"/>
        <move id="larm2" angle="32.28590377124999"/>
        <move id="rarm2" angle="-32.28590377124999"/>
        <move id="larm3" angle="87.13175165563818"/>
        <move id="rarm3" angle="-87.13175165563818"/>
        <move id="larm4" angle="-86.18815442615417"/>
        <move id="rarm4" angle="86.18815442615417"/>
    </slot>
    <slot delta="0.17904337634142808">
        <move id="lleg1" angle="-87.94389435730558"/>
        <move id="rleg1" angle="-87.94389435730558"/>
        <move id="lleg2" angle="41.7250834614982"/>
        <move id="rleg2" angle="-41.7250834614982"/>
        <move id="lleg3" angle="-20.66399465936693"/>
        <move id="rleg3" angle="-20.66399465936693"/>
        <move id="lleg4" angle="-66.98219213160746"/>
        <move id="rleg4" angle="-66.98219213160746"/>
        <move id="lleg5" angle="37.44055738147203"/>
        <move id="rleg5" angle="37.44055738147203"/>
        <move id="lleg6" angle="8.892863893357976"/>
        <move id="rleg6" angle="-8.892863893357976"/>
        <move id="larm1" angle="30.252355211655427"/>
        <move id="rarm1" angle="30.252355211655427"/>
        <move id="larm2" angle="0.15164312181468498"/>
        <move id="rarm2" angle="-0.15164312181468498"/>
        <move id="larm3" angle="-3.430090349948543"/>
        <move id="rarm3" angle="3.430090349948543"/>
        <move id="larm4" angle="0.9198441807063347"/>
        <move id="rarm4" angle="-0.9198441807063347"/>
    </slot>
    <slot delta="0.06833952635186069">
        <move id="lleg1" angle="-4.2365568941416"/>
        <move id="rleg1" angle="-4.2365568941416"/>
        <move id="lleg2" angle="44.94935426934941"/>
        <move id="rleg2" angle="-44.94935426934941"/>
        <move id="lleg3" angle="-11.945648230079266"/>
        <move id="rleg3" angle="-11.945648230079266"/>
        <move id="lleg4" angle="-44.96139045700936"/>
        <move id="rleg4" angle="-44.96139045700936"/>
        <move id="lleg5" angle="60.64938612022806"/>
        <move id="rleg5" angle="60.64938612022806"/>
        <move id="lleg6" angle="17.95697436694546"/>
        <move id="rleg6" angle="-17.95697436694546"/>
        <move id="larm1" angle="-58.213838860580985"/>
        <move id="rarm1" angle="-58.213838860580985"/>
        <move id="larm2" angle="3.512348219429632"/>
        <move id="rarm2" angle="-3.512348219429632"/>
        <move id="larm3" angle="-91.4596829267465"/>
        <move id="rarm3" angle="91.4596829267465"/>
        <move id="larm4" angle="-8.126563914167718"/>
        <move id="rarm4" angle="8.126563914167718"/>
    </slot>
    <slot delta="0.07220727342347484">
        <move id="lleg1" angle="-7.880664914959141"/>
        <move id="rleg1" angle="-7.880664914959141"/>
        <move id="lleg2" angle="43.34478911105616"/>
        <move id="rleg2" angle="-43.34478911105616"/>
        <move id="lleg3" angle="5.804137652302771"/>
        <move id="rleg3" angle="5.804137652302771"/>
        <move id="lleg4" angle="-43.75992265766996"/>
        <move id="rleg4" angle="-43.75992265766996"/>
        <move id="lleg5" angle="-42.39802840312248"/>
        <move id="rleg5" angle="-42.39802840312248"/>
        <move id="lleg6" angle="-33.58018277116114"/>
        <move id="rleg6" angle="33.58018277116114"/>
        <move id="larm1" angle="88.13710712769539"/>
        <move id="rarm1" angle="88.13710712769539"/>
        <move id="larm2" angle="15.07245582766173"/>
        <move id="rarm2" angle="-15.07245582766173"/>
        <move id="larm3" angle="-81.12238708716595"/>
        <move id="rarm3" angle="81.12238708716595"/>
        <move id="larm4" angle="-11.180251170662487"/>
        <move id="rarm4" angle="11.180251170662487"/>
    </slot>
</behavior>
