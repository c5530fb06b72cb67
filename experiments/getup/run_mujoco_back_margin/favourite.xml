<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4977410127893231">
        <move id="lleg1" angle="-48.247999992118395"/>
        <move id="rleg1" angle="-48.247999992118395"/>
        <move id="lleg2" angle="15.99955432012303"/>
        <move id="rleg2" angle="-15.99955432012303"/>
        <move id="lleg3" angle="62.36934860162699"/>
        <move id="rleg3" angle="62.36934860162699"/>
        <move id="lleg4" angle="-1.8617963601246217"/>
        <move id="rleg4" angle="-1.8617963601246217"/>
        <move id="lleg5" angle="38.39089386953107"/>
        <move id="rleg5" angle="38.39089386953107"/>
        <move id="lleg6" angle="-6.820490280388956"/>
        <move id="rleg6" angle="6.820490280388956"/>
        <move id="larm1" angle="89.45430402332141"/>
        <move id="rarm1" angle="89.45430402332141"/>
        <move id="larm2" angle="42.6988561628627"/>
        <move id="rarm2" angle="-42.6988561628627"/>
        <move id="larm3" angle="51.14714905092358"/>
        <move id="rarm3" angle="-51.14714905092358"/>
        <move id="larm4" angle="-78.6928650755658"/>
        <move id="rarm4" angle="78.6928650755658"/>
    </slot>
    <slot delta="0.17863782077454882">
        <move id="lleg1" angle="-89.6108854369442"/>
        <move id="rleg1" angle="-89.6108854369442"/>
        <move id="lleg2" angle="26.96646146599589"/>
        <move id="rleg2" angle="-26.96646146599589"/>
        <move id="lleg3" angle="50.386493812693075"/>
        <move id="rleg3" angle="50.386493812693075"/>
        <move id="lleg4" angle="0.5040827713100313"/>
        <move id="rleg4" angle="0.5040827713100313"/>
        <move id="lleg5" angle="-6.930269096878362"/>
        <move id="rleg5" angle="-6.930269096878362"/>
        <move id="lleg6" angle="6.088627449020429"/>
        <move id="rleg6" angle="-6.088627449020429"/>
        <move id="larm1" angle="-28.443736964466332"/>
        <move id="rarm1" angle="-28.443736964466332"/>
        <move id="larm2" angle="30.305955532107955"/>
        <move id="rarm2" angle="-30.305955532107955"/>
        <move id="larm3" angle="13.258443112186718"/>
        <move id="rarm3" angle="-13.258443112186718"/>
        <move id="larm4" angle="-57.41111191718835"/>
        <move id="rarm4" angle="57.41111191718835"/>
    </slot>
    <slot delta="0.19779515179332885">
        <move id="lleg1" angle="-84.61315893296528"/>
        <move id="rleg1" angle="-84.61315893296528"/>
        <move id="lleg2" angle="13.623236540265033"/>
        <move id="rleg2" angle="-13.623236540265033"/>
        <move id="lleg3" angle="71.13672579052235"/>
        <move id="rleg3" angle="71.13672579052235"/>
        <move id="lleg4" angle="-124.82876081566567"/>
        <move id="rleg4" angle="-124.82876081566567"/>
        <move id="lleg5" angle="-33.27641996011901"/>
        <move id="rleg5" angle="-33.27641996011901"/>
        <move id="lleg6" angle="13.37937680060283"/>
        <move id="rleg6" angle="-13.37937680060283"/>
        <move id="larm1" angle="35.503093856268386"/>
        <move id="rarm1" angle="35.503093856268386"/>
        <move id="larm2" angle="18.05230563463302"/>
        <move id="rarm2" angle="-18.05230563463302"/>
        <move id="larm3" angle="-2.375150623703078"/>
        <move id="rarm3" angle="2.375150623703078"/>
        <move id="larm4" angle="-45.77353993832754"/>
        <move id="rarm4" angle="45.77353993832754"/>
    </slot>
    <slot delta="0.1205450876618684">
        <move id="lleg1" angle="-77.71977684155962"/>
        <move id="rleg1" angle="-77.71977684155962"/>
        <move id="lleg2" angle="32.86556860167281"/>
        <move id="rleg2" angle="-32.86556860167281"/>
        <move id="lleg3" angle="29.880714435482588"/>
        <move id="rleg3" angle="29.880714435482588"/>
        <move id="lleg4" angle="-63.1853828205322"/>
        <move id="rleg4" angle="-63.1853828205322"/>
        <move id="lleg5" angle="-24.261699061655058"/>
        <move id="rleg5" angle="-24.261699061655058"/>
        <move id="lleg6" angle="-12.375933825861281"/>
        <move id="rleg6" angle="12.375933825861281"/>
        <move id="larm1" angle="119.99636450032912"/>
        <move id="rarm1" angle="119.99636450032912"/>
        <move id="larm2" angle="23.30151243549618"/>
        <move id="rarm2" angle="-23.30151243549618"/>
        <move id="larm3" angle="43.543623290221326"/>
        <move id="rarm3" angle="-43.543623290221326"/>
        <move id="larm4" angle="-58.53899209113261"/>
        <move id="rarm4" angle="58.53899209113261"/>
    </slot>
    <slot delta="0.24098891384740542">
        <move id="lleg1" angle="-0.3556385608086359"/>
        <move id="rleg1" angle="-0.3556385608086359"/>
        <move id="lleg2" angle="-1.5207395412690694"/>
        <move id="rleg2" angle="1.5207395412690694"/>
        <move id="lleg3" angle="17.288201398762034"/>
        <move id="rleg3" angle="17.288201398762034"/>
        <move id="lleg4" angle="-35.83506971183944"/>
        <move id="rleg4" angle="-35.83506971183944"/>
        <move id="lleg5" angle="9.662229060842426"/>
        <move id="rleg5" angle="9.662229060842426"/>
        <move id="lleg6" angle="-23.79222255798716"/>
        <move id="rleg6" angle="23.79222255798716"/>
        <move id="larm1" angle="2.860695287608113"/>
        <move id="rarm1" angle="2.860695287608113"/>
        <move id="larm2" angle="61.1712324404544"/>
        <move id="rarm2" angle="-61.1712324404544"/>
        <move id="larm3" angle="65.56862085499172"/>
        <move id="rarm3" angle="-65.56862085499172"/>
        <move id="larm4" angle="-52.31570646596675"/>
        <move id="rarm4" angle="52.31570646596675"/>
    </slot>
</behavior>
