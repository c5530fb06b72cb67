<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4997563878777669">
        <move id="2" angle="-21.96022148242175"/>
        <move id="3" angle="-21.96022148242175"/>
        <move id="4" angle="7.463412138674478"/>
        <move id="5" angle="7.463412138674478"/>
        <move id="6" angle="48.088459154244234"/>
        <move id="7" angle="48.088459154244234"/>
        <move id="8" angle="0.9244782956356374"/>
        <move id="9" angle="0.9244782956356374"/>
        <move id="10" angle="74.98433534394903"/>
        <move id="11" angle="74.98433534394903"/>
        <move id="12" angle="-26.888324557687774"/>
        <move id="13" angle="-26.888324557687774"/>
        <move id="14" angle="39.759059116404"/>
        <move id="15" angle="39.759059116404"/>
        <move id="16" angle="87.41196714348057"/>
        <move id="17" angle="87.41196714348057"/>
        <move id="18" angle="-28.598172056772462"/>
        <move id="19" angle="-28.598172056772462"/>
        <move id="20" angle="37.44461590052377"/>
        <move id="21" angle="37.44461590052377"/>
    </slot>
    <slot delta="0.49467268625341254">
        <move id="2" angle="-66.00716089746048"/>
        <move id="3" angle="-66.00716089746048"/>
        <move id="4" angle="39.89044554679852"/>
        <move id="5" angle="39.89044554679852"/>
        <move id="6" angle="63.2038756188611"/>
        <move id="7" angle="63.2038756188611"/>
        <move id="8" angle="-29.2829212201229"/>
        <move id="9" angle="-29.2829212201229"/>
        <move id="10" angle="-3.462607135869119"/>
        <move id="11" angle="-3.462607135869119"/>
        <move id="12" angle="-3.496442307544239"/>
        <move id="13" angle="-3.496442307544239"/>
        <move id="14" angle="6.490898066457554"/>
        <move id="15" angle="6.490898066457554"/>
        <move id="16" angle="23.0210040828352"/>
        <move id="17" angle="23.0210040828352"/>
        <move id="18" angle="34.06871498995447"/>
        <move id="19" angle="34.06871498995447"/>
        <move id="20" angle="83.61567139826055"/>
        <move id="21" angle="83.61567139826055"/>
    </slot>
    <slot delta="0.120375895175392">
        <move id="2" angle="-89.50513851395637"/>
        <move id="3" angle="-89.50513851395637"/>
        <move id="4" angle="43.45679919654613"/>
        <move id="5" angle="43.45679919654613"/>
        <move id="6" angle="86.3924101538516"/>
        <move id="7" angle="86.3924101538516"/>
        <move id="8" angle="-125.52628633064285"/>
        <move id="9" angle="-125.52628633064285"/>
        <move id="10" angle="5.620674414506656"/>
        <move id="11" angle="5.620674414506656"/>
        <move id="12" angle="-6.486464089317542"/>
        <move id="13" angle="-6.486464089317542"/>
        <move id="14" angle="55.7309233430548"/>
        <move id="15" angle="55.7309233430548"/>
        <move id="16" angle="3.7913361663609297"/>
        <move id="17" angle="3.7913361663609297"/>
        <move id="18" angle="3.5597647139824833"/>
        <move id="19" angle="3.5597647139824833"/>
        <move id="20" angle="0.5042055188696768"/>
        <move id="21" angle="0.5042055188696768"/>
    </slot>
    <slot delta="0.061480972784051645">
        <move id="2" angle="-70.84996872594843"/>
        <move id="3" angle="-70.84996872594843"/>
        <move id="4" angle="44.93433920175712"/>
        <move id="5" angle="44.93433920175712"/>
        <move id="6" angle="50.11832909056602"/>
        <move id="7" angle="50.11832909056602"/>
        <move id="8" angle="-90.16016501164502"/>
        <move id="9" angle="-90.16016501164502"/>
        <move id="10" angle="-15.895723780260935"/>
        <move id="11" angle="-15.895723780260935"/>
        <move id="12" angle="-44.28836718905132"/>
        <move id="13" angle="-44.28836718905132"/>
        <move id="14" angle="119.97664874226865"/>
        <move id="15" angle="119.97664874226865"/>
        <move id="16" angle="67.33525803581824"/>
        <move id="17" angle="67.33525803581824"/>
        <move id="18" angle="-88.89688975975642"/>
        <move id="19" angle="-88.89688975975642"/>
        <move id="20" angle="12.377561076818978"/>
        <move id="21" angle="12.377561076818978"/>
    </slot>
    <slot delta="0.1286343365055677">
        <move id="2" angle="-28.9014002551441"/>
        <move id="3" angle="-28.9014002551441"/>
        <move id="4" angle="25.75350633560309"/>
        <move id="5" angle="25.75350633560309"/>
        <move id="6" angle="4.7198597318084685"/>
        <move id="7" angle="4.7198597318084685"/>
        <move id="8" angle="-35.662448613553565"/>
        <move id="9" angle="-35.662448613553565"/>
        <move id="10" angle="-2.3305285018361737"/>
        <move id="11" angle="-2.3305285018361737"/>
        <move id="12" angle="-43.8256693084517"/>
        <move id="13" angle="-43.8256693084517"/>
        <move id="14" angle="14.071977199154956"/>
        <move id="15" angle="14.071977199154956"/>
        <move id="16" angle="49.61507369516942"/>
        <move id="17" angle="49.61507369516942"/>
        <move id="18" angle="-24.61273307362709"/>
        <move id="19" angle="-24.61273307362709"/>
        <move id="20" angle="82.10902838895925"/>
        <move id="21" angle="82.10902838895925"/>
    </slot>
</behavior>
