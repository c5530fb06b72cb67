<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49944635002479976">
        <move id="lleg1" angle="-20.837478809390177"/>
        <move id="rleg1" angle="-20.837478809390177"/>
        <move id="lleg2" angle="8.395946757903676"/>
        <move id="rleg2" angle="-8.395946757903676"/>
        <move id="lleg3" angle="46.96288860557206"/>
        <move id="rleg3" angle="46.96288860557206"/>
        <move id="lleg4" angle="0.7300396546756289"/>
        <move id="rleg4" angle="0.7300396546756289"/>
        <move id="lleg5" angle="74.99434664498852"/>
        <move id="rleg5" angle="74.99434664498852"/>
        <move id="lleg6" angle="-25.996286670740922"/>
        <move id="rleg6" angle="25.996286670740922"/>
        <move id="larm1" angle="40.49799121196896"/>
        <move id="rarm1" angle="40.49799121196896"/>
        <move id="larm2" angle="87.64457329221541"/>
        <move id="rarm2" angle="-87.64457329221541"/>
        <move id="larm3" angle="27.123458202570745"/>
        <move id="rarm3" angle="-27.123458202570745"/>
        <move id="larm4" angle="-36.60504885357019"/>
        <move id="rarm4" angle="36.60504885357019"/>
    </slot>
    <slot delta="0.4891718013655838">
        <move id="lleg1" angle="-66.29355009907789"/>
        <move id="rleg1" angle="-66.29355009907789"/>
        <move id="lleg2" angle="38.82901023879478"/>
        <move id="rleg2" angle="-38.82901023879478"/>
        <move id="lleg3" angle="64.37104432369355"/>
        <move id="rleg3" angle="64.37104432369355"/>
        <move id="lleg4" angle="-28.918652399698537"/>
        <move id="rleg4" angle="-28.918652399698537"/>
        <move id="lleg5" angle="-2.7482224785525524"/>
        <move id="rleg5" angle="-2.7482224785525524"/>
        <move id="lleg6" angle="-3.9679547593890714"/>
        <move id="rleg6" angle="3.9679547593890714"/>
        <move id="larm1" angle="6.5719215309948265"/>
        <move id="rarm1" angle="6.5719215309948265"/>
        <move id="larm2" angle="23.9371500855583"/>
        <move id="rarm2" angle="-23.9371500855583"/>
        <move id="larm3" angle="-34.62634706900061"/>
        <move id="rarm3" angle="34.62634706900061"/>
        <move id="larm4" angle="-83.27405180838802"/>
        <move id="rarm4" angle="83.27405180838802"/>
    </slot>
    <slot delta="0.13618479901432698">
        <move id="lleg1" angle="-89.80488891956564"/>
        <move id="rleg1" angle="-89.80488891956564"/>
        <move id="lleg2" angle="43.966813893058564"/>
        <move id="rleg2" angle="-43.966813893058564"/>
        <move id="lleg3" angle="85.64406895873746"/>
        <move id="rleg3" angle="85.64406895873746"/>
        <move id="lleg4" angle="-126.48143261476217"/>
        <move id="rleg4" angle="-126.48143261476217"/>
        <move id="lleg5" angle="6.617215365724812"/>
        <move id="rleg5" angle="6.617215365724812"/>
        <move id="lleg6" angle="-5.204157043770152"/>
        <move id="rleg6" angle="5.204157043770152"/>
        <move id="larm1" angle="55.953310517603555"/>
        <move id="rarm1" angle="55.953310517603555"/>
        <move id="larm2" angle="4.595581161488477"/>
        <move id="rarm2" angle="-4.595581161488477"/>
        <move id="larm3" angle="-4.160573595964674"/>
        <move id="rarm3" angle="4.160573595964674"/>
        <move id="larm4" angle="-0.5664770812974194"/>
        <move id="rarm4" angle="0.5664770812974194"/>
    </slot>
    <slot delta="0.06315241647504827">
        <move id="lleg1" angle="-71.68833370291193"/>
        <move id="rleg1" angle="-71.68833370291193"/>
        <move id="lleg2" angle="44.863600037357344"/>
        <move id="rleg2" angle="-44.863600037357344"/>
        <move id="lleg3" angle="49.73027043510888"/>
        <move id="rleg3" angle="49.73027043510888"/>
        <move id="lleg4" angle="-90.4856341719628"/>
        <move id="rleg4" angle="-90.4856341719628"/>
        <move id="lleg5" angle="-16.200667255404763"/>
        <move id="rleg5" angle="-16.200667255404763"/>
        <move id="lleg6" angle="-43.54462199110981"/>
        <move id="rleg6" angle="43.54462199110981"/>
        <move id="larm1" angle="119.01674132837252"/>
        <move id="rarm1" angle="119.01674132837252"/>
        <move id="larm2" angle="66.65805777183165"/>
        <move id="rarm2" angle="-66.65805777183165"/>
        <move id="larm3" angle="88.42393980320517"/>
        <move id="rarm3" angle="-88.42393980320517"/>
        <move id="larm4" angle="-11.437770017835629"/>
        <move id="rarm4" angle="11.437770017835629"/>
    </slot>
    <slot delta="0.11055193783828637">
        <move id="lleg1" angle="-27.702738888010664"/>
        <move id="rleg1" angle="-27.702738888010664"/>
        <move id="lleg2" angle="25.93328305335972"/>
        <move id="rleg2" angle="-25.93328305335972"/>
        <move id="lleg3" angle="4.177569138748823"/>
        <move id="rleg3" angle="4.177569138748823"/>
        <move id="lleg4" angle="-36.56219160408156"/>
        <move id="rleg4" angle="-36.56219160408156"/>
        <move id="lleg5" angle="-2.0799046941244512"/>
        <move id="rleg5" angle="-2.0799046941244512"/>
        <move id="lleg6" angle="-44.18092062927281"/>
        <move id="rleg6" angle="44.18092062927281"/>
        <move id="larm1" angle="13.733076943024257"/>
        <move id="rarm1" angle="13.733076943024257"/>
        <move id="larm2" angle="51.553937721401496"/>
        <move id="rarm2" angle="-51.553937721401496"/>
        <move id="larm3" angle="23.810515962762423"/>
        <move id="rarm3" angle="-23.810515962762423"/>
        <move id="larm4" angle="-81.50236112616962"/>
        <move id="rarm4" angle="81.50236112616962"/>
    </slot>
</behavior>
