<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.9594886759973191">
        <move id="lleg1" angle="-50.4715863621004"/>
        <move id="rleg1" angle="-50.4715863621004"/>
        <move id="lleg2" angle="35.043371778347804"/>
        <move id="rleg2" angle="-35.043371778347804"/>
        <move id="lleg3" angle="46.40322689001377"/>
        <move id="rleg3" angle="46.40322689001377"/>
        <move id="lleg4" angle="-7.557615667571795"/>
        <move id="rleg4" angle="-7.557615667571795"/>
        <move id="lleg5" angle="46.57903623664255"/>
        <move id="rleg5" angle="46.57903623664255"/>
        <move id="lleg6" angle="-16.98485479071209"/>
        <move id="rleg6" angle="16.98485479071209"/>
        <move id="larm1" angle="33.921266688477104"/>
        <move id="rarm1" angle="33.921266688477104"/>
        <move id="larm2" angle="46.740679637390514"/>
        <move id="rarm2" angle="-46.740679637390514"/>
        <move id="larm3" angle="-108.41771146896177"/>
        <move id="rarm3" angle="108.41771146896177"/>
        <move id="larm4" angle="-47.53826333140897"/>
        <move id="rarm4" angle="47.53826333140897"/>
    </slot>
    <slot delta="0.6045299686515859">
        <move id="lleg1" angle="-32.357343645874074"/>
        <move id="rleg1" angle="-32.357343645874074"/>
        <move id="lleg2" angle="5.9388837052099035"/>
        <move id="rleg2" angle="-5.9388837052099035"/>
        <move id="lleg3" angle="67.18284402297482"/>
        <move id="rleg3" angle="67.18284402297482"/>
        <move id="lleg4" angle="-19.973208965889214"/>
        <move id="rleg4" angle="-19.973208965889214"/>
        <move id="lleg5" angle="21.646257104875787"/>
        <move id="rleg5" angle="21.646257104875787"/>
        <move id="lleg6" angle="-18.10275425717925"/>
        <move id="rleg6" angle="18.10275425717925"/>
        <move id="larm1" angle="40.14606862594492"/>
        <move id="rarm1" angle="40.14606862594492"/>
        <move id="larm2" angle="78.70443520365278"/>
        <move id="rarm2" angle="-78.70443520365278"/>
        <move id="larm3" angle="77.13275832557359"/>
        <move id="rarm3" angle="-77.13275832557359"/>
        <move id="larm4" angle="-66.99990253079353"/>
        <move id="rarm4" angle="66.99990253079353"/>
    </slot>
    <slot delta="0.4538374276192147">
        <move id="lleg1" angle="-57.38719714627083"/>
        <move id="rleg1" angle="-57.38719714627083"/>
        <move id="lleg2" angle="21.646509442606323"/>
        <move id="rleg2" angle="-21.646509442606323"/>
        <move id="lleg3" angle="27.198872002760652"/>
        <move id="rleg3" angle="27.198872002760652"/>
        <move id="lleg4" angle="-66.99329190501211"/>
        <move id="rleg4" angle="-66.99329190501211"/>
        <move id="lleg5" angle="59.307366604312676"/>
        <move id="rleg5" angle="59.307366604312676"/>
        <move id="lleg6" angle="-1.1356600178423264"/>
        <move id="rleg6" angle="1.1356600178423264"/>
        <move id="larm1" angle="7.892510235822613"/>
        <move id="rarm1" angle="7.892510235822613"/>
        <move id="larm2" angle="94.42106155632753"/>
        <move id="rarm2" angle="-94.42106155632753"/>
        <move id="larm3" angle="-84.56640446876108"/>
        <move id="rarm3" angle="84.56640446876108"/>
        <move id="larm4" angle="-27.50332773791736"/>
        <move id="rarm4" angle="27.50332773791736"/>
    </slot>
    <slot delta="0.21776531951659828">
        <move id="lleg1" angle="-10.070792716041211"/>
        <move id="rleg1" angle="-10.070792716041211"/>
        <move id="lleg2" angle="44.11255173992768"/>
        <move id="rleg2" angle="-44.11255173992768"/>
        <move id="lleg3" angle="23.684593439669328"/>
        <move id="rleg3" angle="23.684593439669328"/>
        <move id="lleg4" angle="-52.26792517105504"/>
        <move id="rleg4" angle="-52.26792517105504"/>
        <move id="lleg5" angle="18.67616339170656"/>
        <move id="rleg5" angle="18.67616339170656"/>
        <move id="lleg6" angle="22.15326867660336"/>
        <move id="rleg6" angle="-22.15326867660336"/>
        <move id="larm1" angle="95.25424066149317"/>
        <move id="rarm1" angle="95.25424066149317"/>
        <move id="larm2" angle="42.10782595713903"/>
        <move id="rarm2" angle="-42.10782595713903"/>
        <move id="larm3" angle="-22.903877491234425"/>
        <move id="rarm3" angle="22.903877491234425"/>
        <move id="larm4" angle="-54.473721939407966"/>
        <move id="rarm4" angle="54.473721939407966"/>
    </slot>
    <slot delta="0.47329906156066626">
        <move id="lleg1" angle="-35.95343387773703"/>
        <move id="rleg1" angle="-35.95343387773703"/>
        <move id="lleg2" angle="37.250568976819146"/>
        <move id="rleg2" angle="-37.250568976819146"/>
        <move id="lleg3" angle="40.78697310317118"/>
        <move id="rleg3" angle="40.78697310317118"/>
        <move id="lleg4" angle="-80.26198545474247"/>
        <move id="rleg4" angle="-80.26198545474247"/>
        <move id="lleg5" angle="-9.616911896366076"/>
        <move id="rleg5" angle="-9.616911896366076"/>
        <move id="lleg6" angle="-44.59500439921307"/>
        <move id="rleg6" angle="44.59500439921307"/>
        <move id="larm1" angle="56.32310486682438"/>
        <move id="rarm1" angle="56.32310486682438"/>
        <move id="larm2" angle="19.243943681483195"/>
        <move id="rarm2" angle="-19.243943681483195"/>
        <move id="larm3" angle="2.703643028433362"/>
        <move id="rarm3" angle="-2.703643028433362"/>
        <move id="larm4" angle="-30.162825441508062"/>
        <move id="rarm4" angle="30.162825441508062"/>
    </slot>
</behavior>
