<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.2606487677710234">
        <move id="2" angle="-5.660047395281655"/>
        <move id="3" angle="-5.660047395281655"/>
        <move id="4" angle="41.75329134752768"/>
        <move id="5" angle="41.75329134752768"/>
        <move id="6" angle="19.78287893251112"/>
        <move id="7" angle="19.78287893251112"/>
        <move id="8" angle="-14.73001488820474"/>
        <move id="9" angle="-14.73001488820474"/>
        <move id="10" angle="-42.90272889978133"/>
        <move id="11" angle="-42.90272889978133"/>
        <move id="12" angle="-12.079081444278046"/>
        <move id="13" angle="-12.079081444278046"/>
        <move id="14" angle="-111.721794692176"/>
        <move id="15" angle="-111.721794692176"/>
        <move id="16" angle="88.04254018687378"/>
        <move id="17" angle="88.04254018687378"/>
        <move id="18" angle="37.04104371305299"/>
        <move id="19" angle="37.04104371305299"/>
        <move id="20" angle="25.657808582812752"/>
        <move id="21" angle="25.657808582812752"/>
    </slot>
    <slot delta="0.08010807891228591">
        <move id="2" angle="-57.82173429900449"/>
        <move id="3" angle="-57.82173429900449"/>
        <move id="4" angle="18.16198541370602"/>
        <move id="5" angle="18.16198541370602"/>
        <move id="6" angle="72.79463034351788"/>
        <move id="7" angle="72.79463034351788"/>
        <move id="8" angle="-45.47967935088187"/>
        <move id="9" angle="-45.47967935088187"/>
        <move id="10" angle="66.76982527471236"/>
        <move id="11" angle="66.76982527471236"/>
        <move id="12" angle="-27.42587211873423"/>
        <move id="13" angle="-27.42587211873423"/>
        <move id="14" angle="59.458884322700754"/>
        <move id="15" angle="59.458884322700754"/>
        <move id="16" angle="93.4087455632087"/>
        <move id="17" angle="93.4087455632087"/>
        <move id="18" angle="-25.754528236187056"/>
        <move id="19" angle="-25.754528236187056"/>
        <move id="20" angle="11.294639304499423"/>
        <move id="21" angle="11.294639304499423"/>
    </slot>
    <slot delta="0.19921753074895704">
        <move id="2" angle="-44.67976889535301"/>
        <move id="3" angle="-44.67976889535301"/>
        <move id="4" angle="44.79886486705311"/>
        <move id="5" angle="44.79886486705311"/>
        <move id="6" angle="5.911415199135355"/>
        <move id="7" angle="5.911415199135355"/>
        <move id="8" angle="-78.41139248786583"/>
        <move id="9" angle="-78.41139248786583"/>
        <move id="10" angle="74.31028498184463"/>
        <move id="11" angle="74.31028498184463"/>
        <move id="12" angle="16.853213725958575"/>
        <move id="13" angle="16.853213725958575"/>
        <move id="14" angle="-43.07674909284209"/>
        <move id="15" angle="-43.07674909284209"/>
        <move id="16" angle="13.423264647806423"/>
        <move id="17" angle="13.423264647806423"/>
        <move id="18" angle="71.9688421479651"/>
        <move id="19" angle="71.9688421479651"/>
        <move id="20" angle="89.80834493388082"/>
        <move id="21" angle="89.80834493388082"/>
    </slot>
    <slot delta="0.46874893250208094">
        <move id="2" angle="-60.700270658380816"/>
        <move id="3" angle="-60.700270658380816"/>
        <move id="4" angle="-20.55178030449777"/>
        <move id="5" angle="-20.55178030449777"/>
        <move id="6" angle="90.35498081199675"/>
        <move id="7" angle="90.35498081199675"/>
        <move id="8" angle="0.5914426236656425"/>
        <move id="9" angle="0.5914426236656425"/>
        <move id="10" angle="-28.358061246199195"/>
        <move id="11" angle="-28.358061246199195"/>
        <move id="12" angle="-35.019952508730135"/>
        <move id="13" angle="-35.019952508730135"/>
        <move id="14" angle="75.42630901028414"/>
        <move id="15" angle="75.42630901028414"/>
        <move id="16" angle="68.38806112980117"/>
        <move id="17" angle="68.38806112980117"/>
        <move id="18" angle="-20.407979901056557"/>
        <move id="19" angle="-20.407979901056557"/>
        <move id="20" angle="1.2064989910306032"/>
        <move id="21" angle="1.2064989910306032"/>
    </slot>
    <slot delta="0.18017079405564201">
        <move id="2" angle="-28.56057257060425"/>
        <move id="3" angle="-28.56057257060425"/>
        <move id="4" angle="40.5542259454657"/>
        <move id="5" angle="40.5542259454657"/>
        <move id="6" angle="42.91993234728735"/>
        <move id="7" angle="42.91993234728735"/>
        <move id="8" angle="-125.86376397016384"/>
        <move id="9" angle="-125.86376397016384"/>
        <move id="10" angle="7.141199811320926"/>
        <move id="11" angle="7.141199811320926"/>
        <move id="12" angle="-40.10379430379274"/>
        <move id="13" angle="-40.10379430379274"/>
        <move id="14" angle="-77.93056442914252"/>
        <move id="15" angle="-77.93056442914252"/>
        <move id="16" angle="86.63541406969648"/>
        <move id="17" angle="86.63541406969648"/>
        <move id="18" angle="49.78369200825121"/>
        <move id="19" angle="49.78369200825121"/>
        <move id="20" angle="-0.5623312519336601"/>
        <move id="21" angle="-0.5623312519336601"/>
    </slot>
</behavior>
