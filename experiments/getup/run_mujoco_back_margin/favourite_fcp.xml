<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4977410127893231">
        <move id="2" angle="-48.247999992118395"/>
        <move id="3" angle="-48.247999992118395"/>
        <move id="4" angle="15.99955432012303"/>
        <move id="5" angle="15.99955432012303"/>
        <move id="6" angle="62.36934860162699"/>
        <move id="7" angle="62.36934860162699"/>
        <move id="8" angle="-1.8617963601246217"/>
        <move id="9" angle="-1.8617963601246217"/>
        <move id="10" angle="38.39089386953107"/>
        <move id="11" angle="38.39089386953107"/>
        <move id="12" angle="-6.820490280388956"/>
        <move id="13" angle="-6.820490280388956"/>
        <move id="14" angle="89.45430402332141"/>
        <move id="15" angle="89.45430402332141"/>
        <move id="16" angle="42.6988561628627"/>
        <move id="17" angle="42.6988561628627"/>
        <move id="18" angle="-51.14714905092358"/>
        <move id="19" angle="-51.14714905092358"/>
        <move id="20" angle="78.6928650755658"/>
        <move id="21" angle="78.6928650755658"/>
    </slot>
    <slot delta="0.17863782077454882">
        <move id="2" angle="-89.6108854369442"/>
        <move id="3" angle="-89.6108854369442"/>
        <move id="4" angle="26.96646146599589"/>
        <move id="5" angle="26.96646146599589"/>
        <move id="6" angle="50.386493812693075"/>
        <move id="7" angle="50.386493812693075"/>
        <move id="8" angle="0.5040827713100313"/>
        <move id="9" angle="0.5040827713100313"/>
        <move id="10" angle="-6.930269096878362"/>
        <move id="11" angle="-6.930269096878362"/>
        <move id="12" angle="6.088627449020429"/>
        <move id="13" angle="6.088627449020429"/>
        <move id="14" angle="-28.443736964466332"/>
        <move id="15" angle="-28.443736964466332"/>
        <move id="16" angle="30.305955532107955"/>
        <move id="17" angle="30.305955532107955"/>
        <move id="18" angle="-13.258443112186718"/>
        <move id="19" angle="-13.258443112186718"/>
        <move id="20" angle="57.41111191718835"/>
        <move id="21" angle="57.41111191718835"/>
    </slot>
    <slot delta="0.19779515179332885">
        <move id="2" angle="-84.61315893296528"/>
        <move id="3" angle="-84.61315893296528"/>
        <move id="4" angle="13.623236540265033"/>
        <move id="5" angle="13.623236540265033"/>
        <move id="6" angle="71.13672579052235"/>
        <move id="7" angle="71.13672579052235"/>
        <move id="8" angle="-124.82876081566567"/>
        <move id="9" angle="-124.82876081566567"/>
        <move id="10" angle="-33.27641996011901"/>
        <move id="11" angle="-33.27641996011901"/>
        <move id="12" angle="13.37937680060283"/>
        <move id="13" angle="13.37937680060283"/>
        <move id="14" angle="35.503093856268386"/>
        <move id="15" angle="35.503093856268386"/>
        <move id="16" angle="18.05230563463302"/>
        <move id="17" angle="18.05230563463302"/>
        <move id="18" angle="2.375150623703078"/>
        <move id="19" angle="2.375150623703078"/>
        <move id="20" angle="45.77353993832754"/>
        <move id="21" angle="45.77353993832754"/>
    </slot>
    <slot delta="0.1205450876618684">
        <move id="2" angle="-77.71977684155962"/>
        <move id="3" angle="-77.71977684155962"/>
        <move id="4" angle="32.86556860167281"/>
        <move id="5" angle="32.86556860167281"/>
        <move id="6" angle="29.880714435482588"/>
        <move id="7" angle="29.880714435482588"/>
        <move id="8" angle="-63.1853828205322"/>
        <move id="9" angle="-63.1853828205322"/>
        <move id="10" angle="-24.261699061655058"/>
        <move id="11" angle="-24.261699061655058"/>
        <move id="12" angle="-12.375933825861281"/>
        <move id="13" angle="-12.375933825861281"/>
        <move id="14" angle="119.99636450032912"/>
        <move id="15" angle="119.99636450032912"/>
        <move id="16" angle="23.30151243549618"/>
        <move id="17" angle="23.30151243549618"/>
        <move id="18" angle="-43.543623290221326"/>
        <move id="19" angle="-43.543623290221326"/>
        <move id="20" angle="58.53899209113261"/>
        <move id="21" angle="58.53899209113261"/>
    </slot>
    <slot delta="0.24098891384740542">
        <move id="2" angle="-0.3556385608086359"/>
        <move id="3" angle="-0.3556385608086359"/>
        <move id="4" angle="-1.5207395412690694"/>
        <move id="5" angle="-1.5207395412690694"/>
        <move id="6" angle="17.288201398762034"/>
        <move id="7" angle="17.288201398762034"/>
        <move id="8" angle="-35.83506971183944"/>
        <move id="9" angle="-35.83506971183944"/>
        <move id="10" angle="9.662229060842426"/>
        <move id="11" angle="9.662229060842426"/>
        <move id="12" angle="-23.79222255798716"/>
        <move id="13" angle="-23.79222255798716"/>
        <move id="14" angle="2.860695287608113"/>
        <move id="15" angle="2.860695287608113"/>
        <move id="16" angle="61.1712324404544"/>
        <move id="17" angle="61.1712324404544"/>
        <move id="18" angle="-65.56862085499172"/>
        <move id="19" angle="-65.56862085499172"/>
        <move id="20" angle="52.31570646596675"/>
        <move id="21" angle="52.31570646596675"/>
    </slot>
</behavior>
