<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49971928741925287">
        <move id="lleg1" angle="-24.532932155788302"/>
        <move id="rleg1" angle="-24.532932155788302"/>
        <move id="lleg2" angle="7.856082573582759"/>
        <move id="rleg2" angle="-7.856082573582759"/>
        <move id="lleg3" angle="47.77617546022038"/>
        <move id="rleg3" angle="47.77617546022038"/>
        <move id="lleg4" angle="0.5644036682535951"/>
        <move id="rleg4" angle="0.5644036682535951"/>
        <move id="lleg5" angle="74.8839223270943"/>
        <move id="rleg5" angle="74.8839223270943"/>
        <move id="lleg6" angle="-26.607381311808272"/>
        <move id="rleg6" angle="26.607381311808272"/>
        <move id="larm1" angle="41.86359036717465"/>
        <move id="rarm1" angle="41.86359036717465"/>
        <move id="larm2" angle="86.6977290109319"/>
        <move id="rarm2" angle="-86.6977290109319"/>
        <move id="larm3" angle="28.86127558507764"/>
        <move id="rarm3" angle="-28.86127558507764"/>
        <move id="larm4" angle="-38.74363072764278"/>
        <move id="rarm4" angle="38.74363072764278"/>
    </slot>
    <slot delta="0.46380040672045386">
        <move id="lleg1" angle="-64.14310858062196"/>
        <move id="rleg1" angle="-64.14310858062196"/>
        <move id="lleg2" angle="39.295490405196894"/>
        <move id="rleg2" angle="-39.295490405196894"/>
        <move id="lleg3" angle="63.205454322593454"/>
        <move id="rleg3" angle="63.205454322593454"/>
        <move id="lleg4" angle="-29.58395101107894"/>
        <move id="rleg4" angle="-29.58395101107894"/>
        <move id="lleg5" angle="-0.551493633929887"/>
        <move id="rleg5" angle="-0.551493633929887"/>
        <move id="lleg6" angle="-5.624650131643913"/>
        <move id="rleg6" angle="5.624650131643913"/>
        <move id="larm1" angle="7.33344177018521"/>
        <move id="rarm1" angle="7.33344177018521"/>
        <move id="larm2" angle="22.98483215817837"/>
        <move id="rarm2" angle="-22.98483215817837"/>
        <move id="larm3" angle="-37.62725167937475"/>
        <move id="rarm3" angle="37.62725167937475"/>
        <move id="larm4" angle="-81.37934068384898"/>
        <move id="rarm4" angle="81.37934068384898"/>
    </slot>
    <slot delta="0.13426690032580774">
        <move id="lleg1" angle="-89.74173447708951"/>
        <move id="rleg1" angle="-89.74173447708951"/>
        <move id="lleg2" angle="44.31714506850257"/>
        <move id="rleg2" angle="-44.31714506850257"/>
        <move id="lleg3" angle="83.97873192642847"/>
        <move id="rleg3" angle="83.97873192642847"/>
        <move id="lleg4" angle="-127.59784107669745"/>
        <move id="rleg4" angle="-127.59784107669745"/>
        <move id="lleg5" angle="6.8160302514019335"/>
        <move id="rleg5" angle="6.8160302514019335"/>
        <move id="lleg6" angle="-8.034764862483653"/>
        <move id="rleg6" angle="8.034764862483653"/>
        <move id="larm1" angle="56.84611684068719"/>
        <move id="rarm1" angle="56.84611684068719"/>
        <move id="larm2" angle="4.228464665475833"/>
        <move id="rarm2" angle="-4.228464665475833"/>
        <move id="larm3" angle="-3.319260321507903"/>
        <move id="rarm3" angle="3.319260321507903"/>
        <move id="larm4" angle="0.48910490038241505"/>
        <move id="rarm4" angle="-0.48910490038241505"/>
    </slot>
    <slot delta="0.06950003307999769">
        <move id="lleg1" angle="-68.92660884820984"/>
        <move id="rleg1" angle="-68.92660884820984"/>
        <move id="lleg2" angle="44.485857403773124"/>
        <move id="rleg2" angle="-44.485857403773124"/>
        <move id="lleg3" angle="50.561827259400985"/>
        <move id="rleg3" angle="50.561827259400985"/>
        <move id="lleg4" angle="-90.61263660592579"/>
        <move id="rleg4" angle="-90.61263660592579"/>
        <move id="lleg5" angle="-17.221335318765213"/>
        <move id="rleg5" angle="-17.221335318765213"/>
        <move id="lleg6" angle="-44.44141616794107"/>
        <move id="rleg6" angle="44.44141616794107"/>
        <move id="larm1" angle="119.31253670604563"/>
        <move id="rarm1" angle="119.31253670604563"/>
        <move id="larm2" angle="64.53952673865537"/>
        <move id="rarm2" angle="-64.53952673865537"/>
        <move id="larm3" angle="88.48027761265794"/>
        <move id="rarm3" angle="-88.48027761265794"/>
        <move id="larm4" angle="-10.976852582389855"/>
        <move id="rarm4" angle="10.976852582389855"/>
    </slot>
    <slot delta="0.1123741909320386">
        <move id="lleg1" angle="-29.427693371573795"/>
        <move id="rleg1" angle="-29.427693371573795"/>
        <move id="lleg2" angle="25.69548656711276"/>
        <move id="rleg2" angle="-25.69548656711276"/>
        <move id="lleg3" angle="3.2255346453332683"/>
        <move id="rleg3" angle="3.2255346453332683"/>
        <move id="lleg4" angle="-37.00254605762436"/>
        <move id="rleg4" angle="-37.00254605762436"/>
        <move id="lleg5" angle="-3.683165795340166"/>
        <move id="rleg5" angle="-3.683165795340166"/>
        <move id="lleg6" angle="-44.87395775442958"/>
        <move id="rleg6" angle="44.87395775442958"/>
        <move id="larm1" angle="15.226848960519515"/>
        <move id="rarm1" angle="15.226848960519515"/>
        <move id="larm2" angle="49.90628681780117"/>
        <move id="rarm2" angle="-49.90628681780117"/>
        <move id="larm3" angle="25.433653466130316"/>
        <move id="rarm3" angle="-25.433653466130316"/>
        <move id="larm4" angle="-80.81324916371571"/>
        <move id="rarm4" angle="80.81324916371571"/>
    </slot>
</behavior>
