<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.47805485017870253">
        <move id="lleg1" angle="-22.806117160258445"/>
        <move id="rleg1" angle="-22.806117160258445"/>
        <move id="lleg2" angle="5.117097522106681"/>
        <move id="rleg2" angle="-5.117097522106681"/>
        <move id="lleg3" angle="46.17176649987619"/>
        <move id="rleg3" angle="46.17176649987619"/>
        <move id="lleg4" angle="0.33605256290282526"/>
        <move id="rleg4" angle="0.33605256290282526"/>
        <move id="lleg5" angle="72.79939771897445"/>
        <move id="rleg5" angle="72.79939771897445"/>
        <move id="lleg6" angle="-28.490601627767397"/>
        <move id="rleg6" angle="28.490601627767397"/>
        <move id="larm1" angle="41.685404305161164"/>
        <move id="rarm1" angle="41.685404305161164"/>
        <move id="larm2" angle="86.44415152236651"/>
        <move id="rarm2" angle="-86.44415152236651"/>
        <move id="larm3" angle="23.934372674240052"/>
        <move id="rarm3" angle="-23.934372674240052"/>
        <move id="larm4" angle="-40.63317658836684"/>
        <move id="rarm4" angle="40.63317658836684"/>
    </slot>
    <slot delta="0.49011616057052415">
        <move id="lleg1" angle="-65.34109222085395"/>
        <move id="rleg1" angle="-65.34109222085395"/>
        <move id="lleg2" angle="39.45895602520828"/>
        <move id="rleg2" angle="-39.45895602520828"/>
        <move id="lleg3" angle="63.654653391316685"/>
        <move id="rleg3" angle="63.654653391316685"/>
        <move id="lleg4" angle="-28.809271448151165"/>
        <move id="rleg4" angle="-28.809271448151165"/>
        <move id="lleg5" angle="-1.0348478734464344"/>
        <move id="rleg5" angle="-1.0348478734464344"/>
        <move id="lleg6" angle="0.03970748800419521"/>
        <move id="rleg6" angle="-0.03970748800419521"/>
        <move id="larm1" angle="4.5138430586548814"/>
        <move id="rarm1" angle="4.5138430586548814"/>
        <move id="larm2" angle="25.263449669999385"/>
        <move id="rarm2" angle="-25.263449669999385"/>
        <move id="larm3" angle="-36.90876045206355"/>
        <move id="rarm3" angle="36.90876045206355"/>
        <move id="larm4" angle="-86.36903638047812"/>
        <move id="rarm4" angle="86.36903638047812"/>
    </slot>
    <slot delta="0.13258617870296874">
        <move id="lleg1" angle="-89.6397631519331"/>
        <move id="rleg1" angle="-89.6397631519331"/>
        <move id="lleg2" angle="43.863604973730304"/>
        <move id="rleg2" angle="-43.863604973730304"/>
        <move id="lleg3" angle="85.9886350831477"/>
        <move id="rleg3" angle="85.9886350831477"/>
        <move id="lleg4" angle="-126.56260683304515"/>
        <move id="rleg4" angle="-126.56260683304515"/>
        <move id="lleg5" angle="7.302656575047365"/>
        <move id="rleg5" angle="7.302656575047365"/>
        <move id="lleg6" angle="-6.399333982580467"/>
        <move id="rleg6" angle="6.399333982580467"/>
        <move id="larm1" angle="52.5722848222066"/>
        <move id="rarm1" angle="52.5722848222066"/>
        <move id="larm2" angle="3.268729352776675"/>
        <move id="rarm2" angle="-3.268729352776675"/>
        <move id="larm3" angle="-5.496180480933889"/>
        <move id="rarm3" angle="5.496180480933889"/>
        <move id="larm4" angle="-2.680262412350947"/>
        <move id="rarm4" angle="2.680262412350947"/>
    </slot>
    <slot delta="0.06726429911791924">
        <move id="lleg1" angle="-71.2093763048469"/>
        <move id="rleg1" angle="-71.2093763048469"/>
        <move id="lleg2" angle="43.693751442510816"/>
        <move id="rleg2" angle="-43.693751442510816"/>
        <move id="lleg3" angle="53.88056280994284"/>
        <move id="rleg3" angle="53.88056280994284"/>
        <move id="lleg4" angle="-90.87757578810007"/>
        <move id="rleg4" angle="-90.87757578810007"/>
        <move id="lleg5" angle="-12.61103033375165"/>
        <move id="rleg5" angle="-12.61103033375165"/>
        <move id="lleg6" angle="-44.92354063374937"/>
        <move id="rleg6" angle="44.92354063374937"/>
        <move id="larm1" angle="119.94459174944136"/>
        <move id="rarm1" angle="119.94459174944136"/>
        <move id="larm2" angle="65.94400414673034"/>
        <move id="rarm2" angle="-65.94400414673034"/>
        <move id="larm3" angle="92.3724883533394"/>
        <move id="rarm3" angle="-92.3724883533394"/>
        <move id="larm4" angle="-12.24638930107746"/>
        <move id="rarm4" angle="12.24638930107746"/>
    </slot>
    <slot delta="0.11322874793839131">
        <move id="lleg1" angle="-29.815022358366175"/>
        <move id="rleg1" angle="-29.815022358366175"/>
        <move id="lleg2" angle="22.38168413522107"/>
        <move id="rleg2" angle="-22.38168413522107"/>
        <move id="lleg3" angle="9.116049510988988"/>
        <move id="rleg3" angle="9.116049510988988"/>
        <move id="lleg4" angle="-36.72398631216407"/>
        <move id="rleg4" angle="-36.72398631216407"/>
        <move id="lleg5" angle="-4.3809961659894885"/>
        <move id="rleg5" angle="-4.3809961659894885"/>
        <move id="lleg6" angle="-44.98802057669071"/>
        <move id="rleg6" angle="44.98802057669071"/>
        <move id="larm1" angle="14.907834203348452"/>
        <move id="rarm1" angle="14.907834203348452"/>
        <move id="larm2" angle="51.93667154236011"/>
        <move id="rarm2" angle="-51.93667154236011"/>
        <move id="larm3" angle="19.46115242939846"/>
        <move id="rarm3" angle="-19.46115242939846"/>
        <move id="larm4" angle="-75.76903204689202"/>
        <move id="rarm4" angle="75.76903204689202"/>
    </slot>
</behavior>
