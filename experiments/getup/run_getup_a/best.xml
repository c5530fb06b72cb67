<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.49753548032549066">
        <move id="lleg1" angle="-38.94215400471336"/>
        <move id="rleg1" angle="-38.94215400471336"/>
        <move id="lleg2" angle="25.34426936827655"/>
        <move id="rleg2" angle="-25.34426936827655"/>
        <move id="lleg3" angle="53.73458977216376"/>
        <move id="rleg3" angle="53.73458977216376"/>
        <move id="lleg4" angle="-0.37264834674161307"/>
        <move id="rleg4" angle="-0.37264834674161307"/>
        <move id="lleg5" angle="5.621245748526832"/>
        <move id="rleg5" angle="5.621245748526832"/>
        <move id="lleg6" angle="-34.600470890923255"/>
        <move id="rleg6" angle="34.600470890923255"/>
        <move id="larm1" angle="94.41510326549103"/>
        <move id="rarm1" angle="94.41510326549103"/>
        <move id="larm2" angle="88.79472926826872"/>
        <move id="rarm2" angle="-88.79472926826872"/>
        <move id="larm3" angle="-117.0915277859135"/>
        <move id="rarm3" angle="117.0915277859135"/>
        <move id="larm4" angle="-89.85840520468749"/>
        <move id="rarm4" angle="89.85840520468749"/>
    </slot>
    <slot delta="0.13495245973753028">
        <move id="lleg1" angle="-68.30643564559522"/>
        <move id="rleg1" angle="-68.30643564559522"/>
        <move id="lleg2" angle="13.44389042530397"/>
        <move id="rleg2" angle="-13.44389042530397"/>
        <move id="lleg3" angle="54.8005062360546"/>
        <move id="rleg3" angle="54.8005062360546"/>
        <move id="lleg4" angle="-3.848990022187607"/>
        <move id="rleg4" angle="-3.848990022187607"/>
        <move id="lleg5" angle="53.15079436903025"/>
        <move id="rleg5" angle="53.15079436903025"/>
        <move id="lleg6" angle="-12.323949494851192"/>
        <move id="rleg6" angle="12.323949494851192"/>
        <move id="larm1" angle="-85.7804235442585"/>
        <move id="rarm1" angle="-85.7804235442585"/>
        <move id="larm2" angle="16.656118407329178"/>
        <move id="rarm2" angle="-16.656118407329178"/>
        <move id="larm3" angle="-3.3417670886472735"/>
        <move id="rarm3" angle="3.3417670886472735"/>
        <move id="larm4" angle="-89.81726297253586"/>
        <move id="rarm4" angle="89.81726297253586"/>
    </slot>
    <slot delta="0.17278245264799602">
        <move id="lleg1" angle="-82.19323492370388"/>
        <move id="rleg1" angle="-82.19323492370388"/>
        <move id="lleg2" angle="22.068053825995975"/>
        <move id="rleg2" angle="-22.068053825995975"/>
        <move id="lleg3" angle="74.18078493938117"/>
        <move id="rleg3" angle="74.18078493938117"/>
        <move id="lleg4" angle="-128.56501220691098"/>
        <move id="rleg4" angle="-128.56501220691098"/>
        <move id="lleg5" angle="1.3343257639728492"/>
        <move id="rleg5" angle="1.3343257639728492"/>
        <move id="lleg6" angle="-27.38961245709014"/>
        <move id="rleg6" angle="27.38961245709014"/>
        <move id="larm1" angle="72.81958740546544"/>
        <move id="rarm1" angle="72.81958740546544"/>
        <move id="larm2" angle="22.831673513048283"/>
        <move id="rarm2" angle="-22.831673513048283"/>
        <move id="larm3" angle="-88.85564985407817"/>
        <move id="rarm3" angle="88.85564985407817"/>
        <move id="larm4" angle="0.7040713142979911"/>
        <move id="rarm4" angle="-0.7040713142979911"/>
    </slot>
    <slot delta="0.09069212016919687">
        <move id="lleg1" angle="-48.14019993371261"/>
        <move id="rleg1" angle="-48.14019993371261"/>
        <move id="lleg2" angle="40.104817290027626"/>
        <move id="rleg2" angle="-40.104817290027626"/>
        <move id="lleg3" angle="23.92301948409849"/>
        <move id="rleg3" angle="23.92301948409849"/>
        <move id="lleg4" angle="-112.97228537801523"/>
        <move id="rleg4" angle="-112.97228537801523"/>
        <move id="lleg5" angle="-19.469619287915517"/>
        <move id="rleg5" angle="-19.469619287915517"/>
        <move id="lleg6" angle="-14.67662211412416"/>
        <move id="rleg6" angle="14.67662211412416"/>
        <move id="larm1" angle="109.23280501738829"/>
        <move id="rarm1" angle="109.23280501738829"/>
        <move id="larm2" angle="94.0870453426522"/>
        <move id="rarm2" angle="-94.0870453426522"/>
        <move id="larm3" angle="93.47111697939123"/>
        <move id="rarm3" angle="-93.47111697939123"/>
        <move id="larm4" angle="-2.3566994827351806"/>
        <move id="rarm4" angle="2.3566994827351806"/>
    </slot>
    <slot delta="0.09558539835881283">
        <move id="lleg1" angle="-3.73901612962581"/>
        <move id="rleg1" angle="-3.73901612962581"/>
        <move id="lleg2" angle="23.016033924429024"/>
        <move id="rleg2" angle="-23.016033924429024"/>
        <move id="lleg3" angle="16.606407196680728"/>
        <move id="rleg3" angle="16.606407196680728"/>
        <move id="lleg4" angle="-11.534945068074748"/>
        <move id="rleg4" angle="-11.534945068074748"/>
        <move id="lleg5" angle="-3.061475855983538"/>
        <move id="rleg5" angle="-3.061475855983538"/>
        <move id="lleg6" angle="-43.230765064758934"/>
        <move id="rleg6" angle="43.230765064758934"/>
        <move id="larm1" angle="-81.23709392477546"/>
        <move id="rarm1" angle="-81.23709392477546"/>
        <move id="larm2" angle="93.45302750271713"/>
        <move id="rarm2" angle="-93.45302750271713"/>
        <move id="larm3" angle="-92.90060033276592"/>
        <move id="rarm3" angle="92.90060033276592"/>
        <move id="larm4" angle="-63.72257094007179"/>
        <move id="rarm4" angle="63.72257094007179"/>
    </slot>
</behavior>
