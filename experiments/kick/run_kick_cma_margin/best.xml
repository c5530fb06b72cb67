<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.23602403997040838">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-16.616555197835204"/>
        <move id="rleg1" angle="-3.7736349248760845"/>
        <move id="lleg2" angle="44.85796579951975"/>
        <move id="rleg2" angle="10.764200106868742"/>
        <move id="lleg3" angle="11.926121562305044"/>
        <move id="rleg3" angle="64.00973330415302"/>
        <move id="lleg4" angle="-26.352653517423207"/>
        <move id="rleg4" angle="-86.78328162369684"/>
        <move id="lleg5" angle="55.56695663756016"/>
        <move id="rleg5" angle="18.174583781370394"/>
        <move id="lleg6" angle="16.18732782631443"/>
        <move id="rleg6" angle="20.379413601281442"/>
        <move id="larm1" angle="-92.26849277501363"/>
        <move id="rarm1" angle="-62.571523875163145"/>
        <move id="larm2" angle="22.98603259568118"/>
        <move id="rarm2" angle="-54.01049352642527"/>
        <move id="larm3" angle="-50.93145390796728"/>
        <move id="rarm3" angle="40.25770115512308"/>
        <move id="larm4" angle="-29.301923688157686"/>
        <move id="rarm4" angle="13.310501219076283"/>
    </slot>
    <slot delta="0.04004977661900558">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-33.2498860614041"/>
        <move id="rleg1" angle="-36.875267285707025"/>
        <move id="lleg2" angle="-10.922965317468142"/>
        <move id="rleg2" angle="-36.4294498452253"/>
        <move id="lleg3" angle="4.903546177686902"/>
        <move id="rleg3" angle="53.93465332531766"/>
        <move id="lleg4" angle="-29.954769797636512"/>
        <move id="rleg4" angle="-46.918674343723715"/>
        <move id="lleg5" angle="6.746408148232751"/>
        <move id="rleg5" angle="-9.487221834700723"/>
        <move id="lleg6" angle="-27.439590708772517"/>
        <move id="rleg6" angle="44.95164802985151"/>
        <move id="larm1" angle="-56.80536785391281"/>
        <move id="rarm1" angle="-96.25777466549796"/>
        <move id="larm2" angle="45.35704197122308"/>
        <move id="rarm2" angle="-2.9196098753005337"/>
        <move id="larm3" angle="-66.31756906110287"/>
        <move id="rarm3" angle="69.96599231459626"/>
        <move id="larm4" angle="-4.232081575491101"/>
        <move id="rarm4" angle="3.944226901367977"/>
    </slot>
    <slot delta="0.15636729517639522">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-12.88334491678485"/>
        <move id="rleg1" angle="-23.022277958174243"/>
        <move id="lleg2" angle="-23.101418580383722"/>
        <move id="rleg2" angle="-18.30014474756442"/>
        <move id="lleg3" angle="2.2848277780890847"/>
        <move id="rleg3" angle="49.23294315444598"/>
        <move id="lleg4" angle="-6.204475822895079"/>
        <move id="rleg4" angle="-29.312186171921507"/>
        <move id="lleg5" angle="-3.797461902877197"/>
        <move id="rleg5" angle="-31.202259883781373"/>
        <move id="lleg6" angle="9.174960369647433"/>
        <move id="rleg6" angle="18.66249563832732"/>
        <move id="larm1" angle="-58.93493077726385"/>
        <move id="rarm1" angle="-100.64789767437578"/>
        <move id="larm2" angle="19.442453343716885"/>
        <move id="rarm2" angle="-41.32966590263338"/>
        <move id="larm3" angle="-110.26949433558653"/>
        <move id="rarm3" angle="108.60562836566977"/>
        <move id="larm4" angle="-7.966362094222525"/>
        <move id="rarm4" angle="33.54247405150567"/>
    </slot>
</behavior>
