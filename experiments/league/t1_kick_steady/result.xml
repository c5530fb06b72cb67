<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="208.43882323182066" sim.kd_legs="4.637614164316066" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.05138253733112155">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="2.3437723942830146"/>
        <move id="laj2" angle="-78.91811247761427"/>
        <move id="laj3" angle="-124.47214587770574"/>
        <move id="laj4" angle="-76.99267871090015"/>
        <move id="raj1" angle="47.4654539643832"/>
        <move id="raj2" angle="81.78875409434409"/>
        <move id="raj3" angle="-30.47239784147736"/>
        <move id="raj4" angle="4.292866714242526"/>
        <move id="tj1" angle="28.463499795307705"/>
        <move id="llj1" angle="-47.12135779211679"/>
        <move id="llj2" angle="9.772295755250564"/>
        <move id="llj3" angle="-31.065983507576583"/>
        <move id="llj4" angle="93.72182941854774"/>
        <move id="llj5" angle="-23.093450385614968"/>
        <move id="llj6" angle="-25.157894079087345"/>
        <move id="rlj1" angle="-14.548477231046157"/>
        <move id="rlj2" angle="-0.3421576475958048"/>
        <move id="rlj3" angle="-33.08945747599935"/>
        <move id="rlj4" angle="19.321255344518676"/>
        <move id="rlj5" angle="19.514505012226373"/>
        <move id="rlj6" angle="-15.87029995663635"/>
    </slot>
    <slot delta="0.04006010145305896">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-13.580404507468451"/>
        <move id="laj2" angle="-99.43843227053878"/>
        <move id="laj3" angle="-3.440889761722083"/>
        <move id="laj4" angle="-12.823093071747891"/>
        <move id="raj1" angle="53.34390214990501"/>
        <move id="raj2" angle="63.07505150710183"/>
        <move id="raj3" angle="4.654924211746"/>
        <move id="raj4" angle="11.306474860182165"/>
        <move id="tj1" angle="-12.873264238940578"/>
        <move id="llj1" angle="-72.23258836666899"/>
        <move id="llj2" angle="29.89365737984368"/>
        <move id="llj3" angle="51.84800114288356"/>
        <move id="llj4" angle="123.29201700676404"/>
        <move id="llj5" angle="20.003349831869272"/>
        <move id="llj6" angle="13.895917509282057"/>
        <move id="rlj1" angle="56.66950573627176"/>
        <move id="rlj2" angle="-48.21248065784665"/>
        <move id="rlj3" angle="0.26565848132150904"/>
        <move id="rlj4" angle="31.288067934057644"/>
        <move id="rlj5" angle="0.3596868307157237"/>
        <move id="rlj6" angle="25.172874131078657"/>
    </slot>
    <slot delta="0.04589217833323026">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-5.201394276058025"/>
        <move id="laj2" angle="-57.028217397237256"/>
        <move id="laj3" angle="13.942257222354115"/>
        <move id="laj4" angle="-86.55684366754775"/>
        <move id="raj1" angle="-12.730357056683346"/>
        <move id="raj2" angle="40.76358314255709"/>
        <move id="raj3" angle="-27.92370279151234"/>
        <move id="raj4" angle="21.283190378140986"/>
        <move id="tj1" angle="-3.663104763148368"/>
        <move id="llj1" angle="65.95561214891941"/>
        <move id="llj2" angle="38.036178826673"/>
        <move id="llj3" angle="-57.20917722241818"/>
        <move id="llj4" angle="0.15295054000176023"/>
        <move id="llj5" angle="6.129585607231974"/>
        <move id="llj6" angle="-2.8534668331184427"/>
        <move id="rlj1" angle="-0.1998207114091599"/>
        <move id="rlj2" angle="-58.408953470908045"/>
        <move id="rlj3" angle="-0.5345590430089899"/>
        <move id="rlj4" angle="76.28078040408639"/>
        <move id="rlj5" angle="17.587313503069666"/>
        <move id="rlj6" angle="3.263530484985079"/>
    </slot>
    <slot delta="0.041761852508829654">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-33.11457561489366"/>
        <move id="laj2" angle="-99.51478615226557"/>
        <move id="laj3" angle="22.016447614968"/>
        <move id="laj4" angle="-66.16239392855363"/>
        <move id="raj1" angle="58.96965610600432"/>
        <move id="raj2" angle="-7.284574418101833"/>
        <move id="raj3" angle="-24.40949053735327"/>
        <move id="raj4" angle="7.0701684187400415"/>
        <move id="tj1" angle="-21.01691010736713"/>
        <move id="llj1" angle="-60.749091787346416"/>
        <move id="llj2" angle="17.99680786012094"/>
        <move id="llj3" angle="9.684421609650585"/>
        <move id="llj4" angle="16.625291962750488"/>
        <move id="llj5" angle="-20.09605458646558"/>
        <move id="llj6" angle="-0.9715479981023272"/>
        <move id="rlj1" angle="-100.89995608591484"/>
        <move id="rlj2" angle="10.078509907518516"/>
        <move id="rlj3" angle="-26.032072913664503"/>
        <move id="rlj4" angle="65.6068192061467"/>
        <move id="rlj5" angle="-28.738193874727525"/>
        <move id="rlj6" angle="-24.585486443218144"/>
    </slot>
</behavior>
