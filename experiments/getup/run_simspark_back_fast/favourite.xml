<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.33639244439698074">
        <move id="lleg1" angle="-25.667288549595973"/>
        <move id="rleg1" angle="-25.667288549595973"/>
        <move id="lleg2" angle="23.248149042362392"/>
        <move id="rleg2" angle="-23.248149042362392"/>
        <move id="lleg3" angle="61.68753262840554"/>
        <move id="rleg3" angle="61.68753262840554"/>
        <move id="lleg4" angle="-2.590484652263484"/>
        <move id="rleg4" angle="-2.590484652263484"/>
        <move id="lleg5" angle="46.52172749337012"/>
        <move id="rleg5" angle="46.52172749337012"/>
        <move id="lleg6" angle="-13.928835861252889"/>
        <move id="rleg6" angle="13.928835861252889"/>
        <move id="larm1" angle="108.86582870057325"/>
        <move id="rarm1" angle="108.86582870057325"/>
        <move id="larm2" angle="14.979888638117282"/>
        <move id="rarm2" angle="-14.979888638117282"/>
        <move id="larm3" angle="60.51340127361907"/>
        <move id="rarm3" angle="-60.51340127361907"/>
        <move id="larm4" angle="-85.64489562461105"/>
        <move id="rarm4" angle="85.64489562461105"/>
    </slot>
    <slot delta="0.23725791031039994">
        <move id="lleg1" angle="-76.45450568353857"/>
        <move id="rleg1" angle="-76.45450568353857"/>
        <move id="lleg2" angle="21.628286360807156"/>
        <move id="rleg2" angle="-21.628286360807156"/>
        <move id="lleg3" angle="74.6355164856672"/>
        <move id="rleg3" angle="74.6355164856672"/>
        <move id="lleg4" angle="-20.77676029683797"/>
        <move id="rleg4" angle="-20.77676029683797"/>
        <move id="lleg5" angle="-2.886820143446279"/>
        <move id="rleg5" angle="-2.886820143446279"/>
        <move id="lleg6" angle="-19.459292043424142"/>
        <move id="rleg6" angle="19.459292043424142"/>
        <move id="larm1" angle="-54.41124202660511"/>
        <move id="rarm1" angle="-54.41124202660511"/>
        <move id="larm2" angle="35.38706397463712"/>
        <move id="rarm2" angle="-35.38706397463712"/>
        <move id="larm3" angle="11.9458152957164"/>
        <move id="rarm3" angle="-11.9458152957164"/>
        <move id="larm4" angle="-62.753612986077044"/>
        <move id="rarm4" angle="62.753612986077044"/>
    </slot>
    <slot delta="0.07997868445980007">
        <move id="lleg1" angle="-89.99959768149368"/>
        <move id="rleg1" angle="-89.99959768149368"/>
        <move id="lleg2" angle="19.036478366637148"/>
        <move id="rleg2" angle="-19.036478366637148"/>
        <move id="lleg3" angle="68.81377609591357"/>
        <move id="rleg3" angle="68.81377609591357"/>
        <move id="lleg4" angle="-121.15324583690645"/>
        <move id="rleg4" angle="-121.15324583690645"/>
        <move id="lleg5" angle="-43.74763871487354"/>
        <move id="rleg5" angle="-43.74763871487354"/>
        <move id="lleg6" angle="20.23838207717356"/>
        <move id="rleg6" angle="-20.23838207717356"/>
        <move id="larm1" angle="72.65549891338195"/>
        <move id="rarm1" angle="72.65549891338195"/>
        <move id="larm2" angle="17.12974746927858"/>
        <move id="rarm2" angle="-17.12974746927858"/>
        <move id="larm3" angle="23.017593915305703"/>
        <move id="rarm3" angle="-23.017593915305703"/>
        <move id="larm4" angle="-73.96869823984115"/>
        <move id="rarm4" angle="73.96869823984115"/>
    </slot>
    <slot delta="0.07263369102481503">
        <move id="lleg1" angle="-79.11774630613765"/>
        <move id="rleg1" angle="-79.11774630613765"/>
        <move id="lleg2" angle="44.972461126995356"/>
        <move id="rleg2" angle="-44.972461126995356"/>
        <move id="lleg3" angle="56.24530032228353"/>
        <move id="rleg3" angle="56.24530032228353"/>
        <move id="lleg4" angle="-58.50459100301836"/>
        <move id="rleg4" angle="-58.50459100301836"/>
        <move id="lleg5" angle="-33.89237801149979"/>
        <move id="rleg5" angle="-33.89237801149979"/>
        <move id="lleg6" angle="-17.557887281162998"/>
        <move id="rleg6" angle="17.557887281162998"/>
        <move id="larm1" angle="119.8794072378911"/>
        <move id="rarm1" angle="119.8794072378911"/>
        <move id="larm2" angle="14.70154390737277"/>
        <move id="rarm2" angle="-14.70154390737277"/>
        <move id="larm3" angle="45.197303228550886"/>
        <move id="rarm3" angle="-45.197303228550886"/>
        <move id="larm4" angle="-77.73621073688399"/>
        <move id="rarm4" angle="77.73621073688399"/>
    </slot>
    <slot delta="0.060149822546121785">
        <move id="lleg1" angle="0.526635457761337"/>
        <move id="rleg1" angle="0.526635457761337"/>
        <move id="lleg2" angle="-7.809991579672168"/>
        <move id="rleg2" angle="7.809991579672168"/>
        <move id="lleg3" angle="15.577239500608215"/>
        <move id="rleg3" angle="15.577239500608215"/>
        <move id="lleg4" angle="-35.79720345052956"/>
        <move id="rleg4" angle="-35.79720345052956"/>
        <move id="lleg5" angle="28.208242434859535"/>
        <move id="rleg5" angle="28.208242434859535"/>
        <move id="lleg6" angle="-38.575856311143006"/>
        <move id="rleg6" angle="38.575856311143006"/>
        <move id="larm1" angle="-7.263607703779343"/>
        <move id="rarm1" angle="-7.263607703779343"/>
        <move id="larm2" angle="59.120527568657565"/>
        <move id="rarm2" angle="-59.120527568657565"/>
        <move id="larm3" angle="74.4464391082704"/>
        <move id="rarm3" angle="-74.4464391082704"/>
        <move id="larm4" angle="-78.53409004443844"/>
        <move id="rarm4" angle="78.53409004443844"/>
    </slot>
</behavior>
