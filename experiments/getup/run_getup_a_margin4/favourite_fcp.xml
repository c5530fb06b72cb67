<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49944635002479976">
        <move id="2" angle="-20.837478809390177"/>
        <move id="3" angle="-20.837478809390177"/>
        <move id="4" angle="8.395946757903676"/>
        <move id="5" angle="8.395946757903676"/>
        <move id="6" angle="46.96288860557206"/>
        <move id="7" angle="46.96288860557206"/>
        <move id="8" angle="0.7300396546756289"/>
        <move id="9" angle="0.7300396546756289"/>
        <move id="10" angle="74.99434664498852"/>
        <move id="11" angle="74.99434664498852"/>
        <move id="12" angle="-25.996286670740922"/>
        <move id="13" angle="-25.996286670740922"/>
        <move id="14" angle="40.49799121196896"/>
        <move id="15" angle="40.49799121196896"/>
        <move id="16" angle="87.64457329221541"/>
        <move id="17" angle="87.64457329221541"/>
        <move id="18" angle="-27.123458202570745"/>
        <move id="19" angle="-27.123458202570745"/>
        <move id="20" angle="36.60504885357019"/>
        <move id="21" angle="36.60504885357019"/>
    </slot>
    <slot delta="0.4891718013655838">
        <move id="2" angle="-66.29355009907789"/>
        <move id="3" angle="-66.29355009907789"/>
        <move id="4" angle="38.82901023879478"/>
        <move id="5" angle="38.82901023879478"/>
        <move id="6" angle="64.37104432369355"/>
        <move id="7" angle="64.37104432369355"/>
        <move id="8" angle="-28.918652399698537"/>
        <move id="9" angle="-28.918652399698537"/>
        <move id="10" angle="-2.7482224785525524"/>
        <move id="11" angle="-2.7482224785525524"/>
        <move id="12" angle="-3.9679547593890714"/>
        <move id="13" angle="-3.9679547593890714"/>
        <move id="14" angle="6.5719215309948265"/>
        <move id="15" angle="6.5719215309948265"/>
        <move id="16" angle="23.9371500855583"/>
        <move id="17" angle="23.9371500855583"/>
        <move id="18" angle="34.62634706900061"/>
        <move id="19" angle="34.62634706900061"/>
        <move id="20" angle="83.27405180838802"/>
        <move id="21" angle="83.27405180838802"/>
    </slot>
    <slot delta="0.13618479901432698">
        <move id="2" angle="-89.80488891956564"/>
        <move id="3" angle="-89.80488891956564"/>
        <move id="4" angle="43.966813893058564"/>
        <move id="5" angle="43.966813893058564"/>
        <move id="6" angle="85.64406895873746"/>
        <move id="7" angle="85.64406895873746"/>
        <move id="8" angle="-126.48143261476217"/>
        <move id="9" angle="-126.48143261476217"/>
        <move id="10" angle="6.617215365724812"/>
        <move id="11" angle="6.617215365724812"/>
        <move id="12" angle="-5.204157043770152"/>
        <move id="13" angle="-5.204157043770152"/>
        <move id="14" angle="55.953310517603555"/>
        <move id="15" angle="55.953310517603555"/>
        <move id="16" angle="4.595581161488477"/>
        <move id="17" angle="4.595581161488477"/>
        <move id="18" angle="4.160573595964674"/>
        <move id="19" angle="4.160573595964674"/>
        <move id="20" angle="0.5664770812974194"/>
        <move id="21" angle="0.5664770812974194"/>
    </slot>
    <slot delta="0.06315241647504827">
        <move id="2" angle="-71.68833370291193"/>
        <move id="3" angle="-71.68833370291193"/>
        <move id="4" angle="44.863600037357344"/>
        <move id="5" angle="44.863600037357344"/>
        <move id="6" angle="49.73027043510888"/>
        <move id="7" angle="49.73027043510888"/>
        <move id="8" angle="-90.4856341719628"/>
        <move id="9" angle="-90.4856341719628"/>
        <move id="10" angle="-16.200667255404763"/>
        <move id="11" angle="-16.200667255404763"/>
        <move id="12" angle="-43.54462199110981"/>
        <move id="13" angle="-43.54462199110981"/>
        <move id="14" angle="119.01674132837252"/>
        <move id="15" angle="119.01674132837252"/>
        <move id="16" angle="66.65805777183165"/>
        <move id="17" angle="66.65805777183165"/>
        <move id="18" angle="-88.42393980320517"/>
        <move id="19" angle="-88.42393980320517"/>
        <move id="20" angle="11.437770017835629"/>
        <move id="21" angle="11.437770017835629"/>
    </slot>
    <slot delta="0.11055193783828637">
        <move id="2" angle="-27.702738888010664"/>
        <move id="3" angle="-27.702738888010664"/>
        <move id="4" angle="25.93328305335972"/>
        <move id="5" angle="25.93328305335972"/>
        <move id="6" angle="4.177569138748823"/>
        <move id="7" angle="4.177569138748823"/>
        <move id="8" angle="-36.56219160408156"/>
        <move id="9" angle="-36.56219160408156"/>
        <move id="10" angle="-2.0799046941244512"/>
        <move id="11" angle="-2.0799046941244512"/>
        <move id="12" angle="-44.18092062927281"/>
        <move id="13" angle="-44.18092062927281"/>
        <move id="14" angle="13.733076943024257"/>
        <move id="15" angle="13.733076943024257"/>
        <move id="16" angle="51.553937721401496"/>
        <move id="17" angle="51.553937721401496"/>
        <move id="18" angle="-23.810515962762423"/>
        <move id="19" angle="-23.810515962762423"/>
        <move id="20" angle="81.50236112616962"/>
        <move id="21" angle="81.50236112616962"/>
    </slot>
</behavior>
