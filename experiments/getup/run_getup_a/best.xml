<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.4635873518942953">
        <move id="lleg1" angle="-43.62965186295711"/>
        <move id="rleg1" angle="-43.62965186295711"/>
        <move id="lleg2" angle="22.53949125601398"/>
        <move id="rleg2" angle="-22.53949125601398"/>
        <move id="lleg3" angle="46.84123532961604"/>
        <move id="rleg3" angle="46.84123532961604"/>
        <move id="lleg4" angle="0.4106054042651124"/>
        <move id="rleg4" angle="0.4106054042651124"/>
        <move id="lleg5" angle="31.06240521582697"/>
        <move id="rleg5" angle="31.06240521582697"/>
        <move id="lleg6" angle="-6.069058978253487"/>
        <move id="rleg6" angle="6.069058978253487"/>
        <move id="larm1" angle="31.301071422128118"/>
        <move id="rarm1" angle="31.301071422128118"/>
        <move id="larm2" angle="46.3590286644473"/>
        <move id="rarm2" angle="-46.3590286644473"/>
        <move id="larm3" angle="-116.48189845762856"/>
        <move id="rarm3" angle="116.48189845762856"/>
        <move id="larm4" angle="-67.31622047825829"/>
        <move id="rarm4" angle="67.31622047825829"/>
    </slot>
    <slot delta="0.2649886683371052">
        <move id="lleg1" angle="-11.885925794904438"/>
        <move id="rleg1" angle="-11.885925794904438"/>
        <move id="lleg2" angle="4.23896045988376"/>
        <move id="rleg2" angle="-4.23896045988376"/>
        <move id="lleg3" angle="47.71370821425958"/>
        <move id="rleg3" angle="47.71370821425958"/>
        <move id="lleg4" angle="0.7164644962149396"/>
        <move id="rleg4" angle="0.7164644962149396"/>
        <move id="lleg5" angle="28.409924759997764"/>
        <move id="rleg5" angle="28.409924759997764"/>
        <move id="lleg6" angle="24.18284026586028"/>
        <move id="rleg6" angle="-24.18284026586028"/>
        <move id="larm1" angle="-65.99160085873119"/>
        <move id="rarm1" angle="-65.99160085873119"/>
        <move id="larm2" angle="67.12184763736897"/>
        <move id="rarm2" angle="-67.12184763736897"/>
        <move id="larm3" angle="-118.85415605837254"/>
        <move id="rarm3" angle="118.85415605837254"/>
        <move id="larm4" angle="-60.37638588363036"/>
        <move id="rarm4" angle="60.37638588363036"/>
    </slot>
    <slot delta="0.21620809431566662">
        <move id="lleg1" angle="-76.68960857969185"/>
        <move id="rleg1" angle="-76.68960857969185"/>
        <move id="lleg2" angle="26.367152006727864"/>
        <move id="rleg2" angle="-26.367152006727864"/>
        <move id="lleg3" angle="47.11510633641339"/>
        <move id="rleg3" angle="47.11510633641339"/>
        <move id="lleg4" angle="-129.26153045483565"/>
        <move id="rleg4" angle="-129.26153045483565"/>
        <move id="lleg5" angle="34.47412282949449"/>
        <move id="rleg5" angle="34.47412282949449"/>
        <move id="lleg6" angle="-3.474117717384864"/>
        <move id="rleg6" angle="3.474117717384864"/>
        <move id="larm1" angle="-74.6455148803346"/>
        <move id="rarm1" angle="-74.6455148803346"/>
        <move id="larm2" angle="69.99057953386342"/>
        <move id="rarm2" angle="-69.99057953386342"/>
        <move id="larm3" angle="-95.75330469933711"/>
        <move id="rarm3" angle="95.75330469933711"/>
        <move id="larm4" angle="-74.26993265763852"/>
        <move id="rarm4" angle="74.26993265763852"/>
    </slot>
    <slot delta="0.07278533683226414">
        <move id="lleg1" angle="-54.761131063787616"/>
        <move id="rleg1" angle="-54.761131063787616"/>
        <move id="lleg2" angle="24.355344563229465"/>
        <move id="rleg2" angle="-24.355344563229465"/>
        <move id="lleg3" angle="19.813771454993685"/>
        <move id="rleg3" angle="19.813771454993685"/>
        <move id="lleg4" angle="-78.71015186697659"/>
        <move id="rleg4" angle="-78.71015186697659"/>
        <move id="lleg5" angle="28.21739918146511"/>
        <move id="rleg5" angle="28.21739918146511"/>
        <move id="lleg6" angle="24.113168938403803"/>
        <move id="rleg6" angle="-24.113168938403803"/>
        <move id="larm1" angle="-42.140848027922004"/>
        <move id="rarm1" angle="-42.140848027922004"/>
        <move id="larm2" angle="86.98797978840209"/>
        <move id="rarm2" angle="-86.98797978840209"/>
        <move id="larm3" angle="-90.11561298333963"/>
        <move id="rarm3" angle="90.11561298333963"/>
        <move id="larm4" angle="-6.273346726191889"/>
        <move id="rarm4" angle="6.273346726191889"/>
    </slot>
    <slot delta="0.16622713320015958">
        <move id="lleg1" angle="0.7993803273773352"/>
        <move id="rleg1" angle="0.7993803273773352"/>
        <move id="lleg2" angle="30.312622594972765"/>
        <move id="rleg2" angle="-30.312622594972765"/>
        <move id="lleg3" angle="25.937351050983864"/>
        <move id="rleg3" angle="25.937351050983864"/>
        <move id="lleg4" angle="-71.51533544473378"/>
        <move id="rleg4" angle="-71.51533544473378"/>
        <move id="lleg5" angle="-7.370931809491438"/>
        <move id="rleg5" angle="-7.370931809491438"/>
        <move id="lleg6" angle="-20.511291513988343"/>
        <move id="rleg6" angle="20.511291513988343"/>
        <move id="larm1" angle="-1.642653453633912"/>
        <move id="rarm1" angle="-1.642653453633912"/>
        <move id="larm2" angle="47.22193949822356"/>
        <move id="rarm2" angle="-47.22193949822356"/>
        <move id="larm3" angle="-115.95471764069022"/>
        <move id="rarm3" angle="115.95471764069022"/>
        <move id="larm4" angle="-49.8935645264725"/>
        <move id="rarm4" angle="49.8935645264725"/>
    </slot>
</behavior>
