<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.12727126280438694">
        <move id="lleg1" angle="-14.472762142037007"/>
        <move id="rleg1" angle="-14.472762142037007"/>
        <move id="lleg2" angle="41.66858004429516"/>
        <move id="rleg2" angle="-41.66858004429516"/>
        <move id="lleg3" angle="2.811539039749775"/>
        <move id="rleg3" angle="2.811539039749775"/>
        <move id="lleg4" angle="-25.76623853135915"/>
        <move id="rleg4" angle="-25.76623853135915"/>
        <move id="lleg5" angle="-38.401793477270814"/>
        <move id="rleg5" angle="-38.401793477270814"/>
        <move id="lleg6" angle="-28.758485510270056"/>
        <move id="rleg6" angle="28.758485510270056"/>
        <move id="larm1" angle="-116.00367226896066"/>
        <move id="rarm1" angle="-116.00367226896066"/>
        <move id="larm2" angle="82.17329298853919"/>
        <move id="rarm2" angle="-82.17329298853919"/>
        <move id="larm3" angle="-33.47664872909515"/>
        <move id="rarm3" angle="33.47664872909515"/>
        <move id="larm4" angle="-39.41155180497558"/>
        <move id="rarm4" angle="39.41155180497558"/>
    </slot>
    <slot delta="0.10400770406025117">
        <move id="lleg1" angle="-62.5542259105726"/>
        <move id="rleg1" angle="-62.5542259105726"/>
        <move id="lleg2" angle="3.0586759418373326"/>
        <move id="rleg2" angle="-3.0586759418373326"/>
        <move id="lleg3" angle="74.04960998627385"/>
        <move id="rleg3" angle="74.04960998627385"/>
        <move id="lleg4" angle="-51.43827142270885"/>
        <move id="rleg4" angle="-51.43827142270885"/>
        <move id="lleg5" angle="71.77391765652419"/>
        <move id="rleg5" angle="71.77391765652419"/>
        <move id="lleg6" angle="-24.095423005357475"/>
        <move id="rleg6" angle="24.095423005357475"/>
        <move id="larm1" angle="58.51185493642937"/>
        <move id="rarm1" angle="58.51185493642937"/>
        <move id="larm2" angle="91.72833785881275"/>
        <move id="rarm2" angle="-91.72833785881275"/>
        <move id="larm3" angle="39.28802850149846"/>
        <move id="rarm3" angle="-39.28802850149846"/>
        <move id="larm4" angle="-29.405208222709224"/>
        <move id="rarm4" angle="29.405208222709224"/>
    </slot>
    <slot delta="0.25203634527819935">
        <move id="lleg1" angle="-50.4521515946545"/>
        <move id="rleg1" angle="-50.4521515946545"/>
        <move id="lleg2" angle="44.70389038667203"/>
        <move id="rleg2" angle="-44.70389038667203"/>
        <move id="lleg3" angle="20.133011095620468"/>
        <move id="rleg3" angle="20.133011095620468"/>
        <move id="lleg4" angle="-67.6010848537621"/>
        <move id="rleg4" angle="-67.6010848537621"/>
        <move id="lleg5" angle="74.17387638233888"/>
        <move id="rleg5" angle="74.17387638233888"/>
        <move id="lleg6" angle="18.15881684467193"/>
        <move id="rleg6" angle="-18.15881684467193"/>
        <move id="larm1" angle="-36.77333261339238"/>
        <move id="rarm1" angle="-36.77333261339238"/>
        <move id="larm2" angle="17.326847043611846"/>
        <move id="rarm2" angle="-17.326847043611846"/>
        <move id="larm3" angle="-63.56341190314845"/>
        <move id="rarm3" angle="63.56341190314845"/>
        <move id="larm4" angle="-89.13717620591306"/>
        <move id="rarm4" angle="89.13717620591306"/>
    </slot>
    <slot delta="0.38223197187220526">
        <move id="lleg1" angle="-51.466773193450095"/>
        <move id="rleg1" angle="-51.466773193450095"/>
        <move id="lleg2" angle="-22.46393060927612"/>
        <move id="rleg2" angle="22.46393060927612"/>
        <move id="lleg3" angle="95.59551343594282"/>
        <move id="rleg3" angle="95.59551343594282"/>
        <move id="lleg4" angle="-4.709630011774781"/>
        <move id="rleg4" angle="-4.709630011774781"/>
        <move id="lleg5" angle="-12.170186577573148"/>
        <move id="rleg5" angle="-12.170186577573148"/>
        <move id="lleg6" angle="-42.10916419172047"/>
        <move id="rleg6" angle="42.10916419172047"/>
        <move id="larm1" angle="76.75626411136986"/>
        <move id="rarm1" angle="76.75626411136986"/>
        <move id="larm2" angle="65.84379969894519"/>
        <move id="rarm2" angle="-65.84379969894519"/>
        <move id="larm3" angle="6.585537675205232"/>
        <move id="rarm3" angle="-6.585537675205232"/>
        <move id="larm4" angle="-7.358746561241768"/>
        <move id="rarm4" angle="7.358746561241768"/>
    </slot>
    <slot delta="0.19164145687891723">
        <move id="lleg1" angle="-43.13054126192879"/>
        <move id="rleg1" angle="-43.13054126192879"/>
        <move id="lleg2" angle="44.30593214936302"/>
        <move id="rleg2" angle="-44.30593214936302"/>
        <move id="lleg3" angle="53.699302702322065"/>
        <move id="rleg3" angle="53.699302702322065"/>
        <move id="lleg4" angle="-129.77769126928067"/>
        <move id="rleg4" angle="-129.77769126928067"/>
        <move id="lleg5" angle="11.633594609270421"/>
        <move id="rleg5" angle="11.633594609270421"/>
        <move id="lleg6" angle="-43.72085628179916"/>
        <move id="rleg6" angle="43.72085628179916"/>
        <move id="larm1" angle="-59.196358375291524"/>
        <move id="rarm1" angle="-59.196358375291524"/>
        <move id="larm2" angle="84.60635314411995"/>
        <move id="rarm2" angle="-84.60635314411995"/>
        <move id="larm3" angle="-59.80507009108248"/>
        <move id="rarm3" angle="59.80507009108248"/>
        <move id="larm4" angle="0.9945100426512283"/>
        <move id="rarm4" angle="-0.9945100426512283"/>
    </slot>
</behavior>
