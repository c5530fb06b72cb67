<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.45724858508873756">
        <move id="lleg1" angle="-14.03565101479007"/>
        <move id="rleg1" angle="-14.03565101479007"/>
        <move id="lleg2" angle="11.222023846612235"/>
        <move id="rleg2" angle="-11.222023846612235"/>
        <move id="lleg3" angle="58.57952929895106"/>
        <move id="rleg3" angle="58.57952929895106"/>
        <move id="lleg4" angle="0.9847598314002397"/>
        <move id="rleg4" angle="0.9847598314002397"/>
        <move id="lleg5" angle="74.36796682937323"/>
        <move id="rleg5" angle="74.36796682937323"/>
        <move id="lleg6" angle="-32.81179909331013"/>
        <move id="rleg6" angle="32.81179909331013"/>
        <move id="larm1" angle="37.21090089982763"/>
        <move id="rarm1" angle="37.21090089982763"/>
        <move id="larm2" angle="87.667196535849"/>
        <move id="rarm2" angle="-87.667196535849"/>
        <move id="larm3" angle="20.06116419306955"/>
        <move id="rarm3" angle="-20.06116419306955"/>
        <move id="larm4" angle="-20.194425891432395"/>
        <move id="rarm4" angle="20.194425891432395"/>
    </slot>
    <slot delta="0.2019135965701446">
        <move id="lleg1" angle="-62.690931028982064"/>
        <move id="rleg1" angle="-62.690931028982064"/>
        <move id="lleg2" angle="37.60132253352897"/>
        <move id="rleg2" angle="-37.60132253352897"/>
        <move id="lleg3" angle="56.464550086468094"/>
        <move id="rleg3" angle="56.464550086468094"/>
        <move id="lleg4" angle="-28.0178256915568"/>
        <move id="rleg4" angle="-28.0178256915568"/>
        <move id="lleg5" angle="9.327130959905997"/>
        <move id="rleg5" angle="9.327130959905997"/>
        <move id="lleg6" angle="-10.564630664916837"/>
        <move id="rleg6" angle="10.564630664916837"/>
        <move id="larm1" angle="-1.8203171478390558"/>
        <move id="rarm1" angle="-1.8203171478390558"/>
        <move id="larm2" angle="40.687153891685995"/>
        <move id="rarm2" angle="-40.687153891685995"/>
        <move id="larm3" angle="-52.26589934067056"/>
        <move id="rarm3" angle="52.26589934067056"/>
        <move id="larm4" angle="-87.79210556269841"/>
        <move id="rarm4" angle="87.79210556269841"/>
    </slot>
    <slot delta="0.16406384337187307">
        <move id="lleg1" angle="-89.36548633307336"/>
        <move id="rleg1" angle="-89.36548633307336"/>
        <move id="lleg2" angle="43.989925570340404"/>
        <move id="rleg2" angle="-43.989925570340404"/>
        <move id="lleg3" angle="94.30621993007506"/>
        <move id="rleg3" angle="94.30621993007506"/>
        <move id="lleg4" angle="-129.67168827840484"/>
        <move id="rleg4" angle="-129.67168827840484"/>
        <move id="lleg5" angle="11.429765366189216"/>
        <move id="rleg5" angle="11.429765366189216"/>
        <move id="lleg6" angle="3.947242593107223"/>
        <move id="rleg6" angle="-3.947242593107223"/>
        <move id="larm1" angle="77.69343027627531"/>
        <move id="rarm1" angle="77.69343027627531"/>
        <move id="larm2" angle="7.1358180042660795"/>
        <move id="rarm2" angle="-7.1358180042660795"/>
        <move id="larm3" angle="-13.890228306195583"/>
        <move id="rarm3" angle="13.890228306195583"/>
        <move id="larm4" angle="0.8877040094007391"/>
        <move id="rarm4" angle="-0.8877040094007391"/>
    </slot>
    <slot delta="0.07756559325942833">
        <move id="lleg1" angle="-62.562190433769345"/>
        <move id="rleg1" angle="-62.562190433769345"/>
        <move id="lleg2" angle="44.014506384350334"/>
        <move id="rleg2" angle="-44.014506384350334"/>
        <move id="lleg3" angle="46.313239534333384"/>
        <move id="rleg3" angle="46.313239534333384"/>
        <move id="lleg4" angle="-73.23334624720044"/>
        <move id="rleg4" angle="-73.23334624720044"/>
        <move id="lleg5" angle="-31.081854579027613"/>
        <move id="rleg5" angle="-31.081854579027613"/>
        <move id="lleg6" angle="-40.30909772334551"/>
        <move id="rleg6" angle="40.30909772334551"/>
        <move id="larm1" angle="114.66661182844634"/>
        <move id="rarm1" angle="114.66661182844634"/>
        <move id="larm2" angle="56.71300665005394"/>
        <move id="rarm2" angle="-56.71300665005394"/>
        <move id="larm3" angle="103.66104902954424"/>
        <move id="rarm3" angle="-103.66104902954424"/>
        <move id="larm4" angle="-24.15839084373027"/>
        <move id="rarm4" angle="24.15839084373027"/>
    </slot>
    <slot delta="0.15874847426187583">
        <move id="lleg1" angle="-24.8589949321401"/>
        <move id="rleg1" angle="-24.8589949321401"/>
        <move id="lleg2" angle="14.408870506530551"/>
        <move id="rleg2" angle="-14.408870506530551"/>
        <move id="lleg3" angle="18.388117302026828"/>
        <move id="rleg3" angle="18.388117302026828"/>
        <move id="lleg4" angle="-26.54237688575285"/>
        <move id="rleg4" angle="-26.54237688575285"/>
        <move id="lleg5" angle="-3.6340556228620855"/>
        <move id="rleg5" angle="-3.6340556228620855"/>
        <move id="lleg6" angle="-39.94312020443189"/>
        <move id="rleg6" angle="39.94312020443189"/>
        <move id="larm1" angle="16.08574635172689"/>
        <move id="rarm1" angle="16.08574635172689"/>
        <move id="larm2" angle="40.632167031571065"/>
        <move id="rarm2" angle="-40.632167031571065"/>
        <move id="larm3" angle="11.83252940650685"/>
        <move id="rarm3" angle="-11.83252940650685"/>
        <move id="larm4" angle="-78.00069497248401"/>
        <move id="rarm4" angle="78.00069497248401"/>
    </slot>
</behavior>
