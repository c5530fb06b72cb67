<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.2606487677710234">
        <move id="lleg1" angle="-5.660047395281655"/>
        <move id="rleg1" angle="-5.660047395281655"/>
        <move id="lleg2" angle="41.75329134752768"/>
        <move id="rleg2" angle="-41.75329134752768"/>
        <move id="lleg3" angle="19.78287893251112"/>
        <move id="rleg3" angle="19.78287893251112"/>
        <move id="lleg4" angle="-14.73001488820474"/>
        <move id="rleg4" angle="-14.73001488820474"/>
        <move id="lleg5" angle="-42.90272889978133"/>
        <move id="rleg5" angle="-42.90272889978133"/>
        <move id="lleg6" angle="-12.079081444278046"/>
        <move id="rleg6" angle="12.079081444278046"/>
        <move id="larm1" angle="-111.721794692176"/>
        <move id="rarm1" angle="-111.721794692176"/>
        <move id="larm2" angle="88.04254018687378"/>
        <move id="rarm2" angle="-88.04254018687378"/>
        <move id="larm3" angle="-37.04104371305299"/>
        <move id="rarm3" angle="37.04104371305299"/>
        <move id="larm4" angle="-25.657808582812752"/>
        <move id="rarm4" angle="25.657808582812752"/>
    </slot>
    <slot delta="0.08010807891228591">
        <move id="lleg1" angle="-57.82173429900449"/>
        <move id="rleg1" angle="-57.82173429900449"/>
        <move id="lleg2" angle="18.16198541370602"/>
        <move id="rleg2" angle="-18.16198541370602"/>
        <move id="lleg3" angle="72.79463034351788"/>
        <move id="rleg3" angle="72.79463034351788"/>
        <move id="lleg4" angle="-45.47967935088187"/>
        <move id="rleg4" angle="-45.47967935088187"/>
        <move id="lleg5" angle="66.76982527471236"/>
        <move id="rleg5" angle="66.76982527471236"/>
        <move id="lleg6" angle="-27.42587211873423"/>
        <move id="rleg6" angle="27.42587211873423"/>
        <move id="larm1" angle="59.458884322700754"/>
        <move id="rarm1" angle="59.458884322700754"/>
        <move id="larm2" angle="93.4087455632087"/>
        <move id="rarm2" angle="-93.4087455632087"/>
        <move id="larm3" angle="25.754528236187056"/>
        <move id="rarm3" angle="-25.754528236187056"/>
        <move id="larm4" angle="-11.294639304499423"/>
        <move id="rarm4" angle="11.294639304499423"/>
    </slot>
    <slot delta="0.19921753074895704">
        <move id="lleg1" angle="-44.67976889535301"/>
        <move id="rleg1" angle="-44.67976889535301"/>
        <move id="lleg2" angle="44.79886486705311"/>
        <move id="rleg2" angle="-44.79886486705311"/>
        <move id="lleg3" angle="5.911415199135355"/>
        <move id="rleg3" angle="5.911415199135355"/>
        <move id="lleg4" angle="-78.41139248786583"/>
        <move id="rleg4" angle="-78.41139248786583"/>
        <move id="lleg5" angle="74.31028498184463"/>
        <move id="rleg5" angle="74.31028498184463"/>
        <move id="lleg6" angle="16.853213725958575"/>
        <move id="rleg6" angle="-16.853213725958575"/>
        <move id="larm1" angle="-43.07674909284209"/>
        <move id="rarm1" angle="-43.07674909284209"/>
        <move id="larm2" angle="13.423264647806423"/>
        <move id="rarm2" angle="-13.423264647806423"/>
        <move id="larm3" angle="-71.9688421479651"/>
        <move id="rarm3" angle="71.9688421479651"/>
        <move id="larm4" angle="-89.80834493388082"/>
        <move id="rarm4" angle="89.80834493388082"/>
    </slot>
    <slot delta="0.46874893250208094">
        <move id="lleg1" angle="-60.700270658380816"/>
        <move id="rleg1" angle="-60.700270658380816"/>
        <move id="lleg2" angle="-20.55178030449777"/>
        <move id="rleg2" angle="20.55178030449777"/>
        <move id="lleg3" angle="90.35498081199675"/>
        <move id="rleg3" angle="90.35498081199675"/>
        <move id="lleg4" angle="0.5914426236656425"/>
        <move id="rleg4" angle="0.5914426236656425"/>
        <move id="lleg5" angle="-28.358061246199195"/>
        <move id="rleg5" angle="-28.358061246199195"/>
        <move id="lleg6" angle="-35.019952508730135"/>
        <move id="rleg6" angle="35.019952508730135"/>
        <move id="larm1" angle="75.42630901028414"/>
        <move id="rarm1" angle="75.42630901028414"/>
        <move id="larm2" angle="68.38806112980117"/>
        <move id="rarm2" angle="-68.38806112980117"/>
        <move id="larm3" angle="20.407979901056557"/>
        <move id="rarm3" angle="-20.407979901056557"/>
        <move id="larm4" angle="-1.2064989910306032"/>
        <move id="rarm4" angle="1.2064989910306032"/>
    </slot>
    <slot delta="0.18017079405564201">
        <move id="lleg1" angle="-28.56057257060425"/>
        <move id="rleg1" angle="-28.56057257060425"/>
        <move id="lleg2" angle="40.5542259454657"/>
        <move id="rleg2" angle="-40.5542259454657"/>
        <move id="lleg3" angle="42.91993234728735"/>
        <move id="rleg3" angle="42.91993234728735"/>
        <move id="lleg4" angle="-125.86376397016384"/>
        <move id="rleg4" angle="-125.86376397016384"/>
        <move id="lleg5" angle="7.141199811320926"/>
        <move id="rleg5" angle="7.141199811320926"/>
        <move id="lleg6" angle="-40.10379430379274"/>
        <move id="rleg6" angle="40.10379430379274"/>
        <move id="larm1" angle="-77.93056442914252"/>
        <move id="rarm1" angle="-77.93056442914252"/>
        <move id="larm2" angle="86.63541406969648"/>
        <move id="rarm2" angle="-86.63541406969648"/>
        <move id="larm3" angle="-49.78369200825121"/>
        <move id="rarm3" angle="49.78369200825121"/>
        <move id="larm4" angle="0.5623312519336601"/>
        <move id="rarm4" angle="-0.5623312519336601"/>
    </slot>
</behavior>
