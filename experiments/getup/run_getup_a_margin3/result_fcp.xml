<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49971928741925287">
        <move id="2" angle="-24.532932155788302"/>
        <move id="3" angle="-24.532932155788302"/>
        <move id="4" angle="7.856082573582759"/>
        <move id="5" angle="7.856082573582759"/>
        <move id="6" angle="47.77617546022038"/>
        <move id="7" angle="47.77617546022038"/>
        <move id="8" angle="0.5644036682535951"/>
        <move id="9" angle="0.5644036682535951"/>
        <move id="10" angle="74.8839223270943"/>
        <move id="11" angle="74.8839223270943"/>
        <move id="12" angle="-26.607381311808272"/>
        <move id="13" angle="-26.607381311808272"/>
        <move id="14" angle="41.86359036717465"/>
        <move id="15" angle="41.86359036717465"/>
        <move id="16" angle="86.6977290109319"/>
        <move id="17" angle="86.6977290109319"/>
        <move id="18" angle="-28.86127558507764"/>
        <move id="19" angle="-28.86127558507764"/>
        <move id="20" angle="38.74363072764278"/>
        <move id="21" angle="38.74363072764278"/>
    </slot>
    <slot delta="0.46380040672045386">
        <move id="2" angle="-64.14310858062196"/>
        <move id="3" angle="-64.14310858062196"/>
        <move id="4" angle="39.295490405196894"/>
        <move id="5" angle="39.295490405196894"/>
        <move id="6" angle="63.205454322593454"/>
        <move id="7" angle="63.205454322593454"/>
        <move id="8" angle="-29.58395101107894"/>
        <move id="9" angle="-29.58395101107894"/>
        <move id="10" angle="-0.551493633929887"/>
        <move id="11" angle="-0.551493633929887"/>
        <move id="12" angle="-5.624650131643913"/>
        <move id="13" angle="-5.624650131643913"/>
        <move id="14" angle="7.33344177018521"/>
        <move id="15" angle="7.33344177018521"/>
        <move id="16" angle="22.98483215817837"/>
        <move id="17" angle="22.98483215817837"/>
        <move id="18" angle="37.62725167937475"/>
        <move id="19" angle="37.62725167937475"/>
        <move id="20" angle="81.37934068384898"/>
        <move id="21" angle="81.37934068384898"/>
    </slot>
    <slot delta="0.13426690032580774">
        <move id="2" angle="-89.74173447708951"/>
        <move id="3" angle="-89.74173447708951"/>
        <move id="4" angle="44.31714506850257"/>
        <move id="5" angle="44.31714506850257"/>
        <move id="6" angle="83.97873192642847"/>
        <move id="7" angle="83.97873192642847"/>
        <move id="8" angle="-127.59784107669745"/>
        <move id="9" angle="-127.59784107669745"/>
        <move id="10" angle="6.8160302514019335"/>
        <move id="11" angle="6.8160302514019335"/>
        <move id="12" angle="-8.034764862483653"/>
        <move id="13" angle="-8.034764862483653"/>
        <move id="14" angle="56.84611684068719"/>
        <move id="15" angle="56.84611684068719"/>
        <move id="16" angle="4.228464665475833"/>
        <move id="17" angle="4.228464665475833"/>
        <move id="18" angle="3.319260321507903"/>
        <move id="19" angle="3.319260321507903"/>
        <move id="20" angle="-0.48910490038241505"/>
        <move id="21" angle="-0.48910490038241505"/>
    </slot>
    <slot delta="0.06950003307999769">
        <move id="2" angle="-68.92660884820984"/>
        <move id="3" angle="-68.92660884820984"/>
        <move id="4" angle="44.485857403773124"/>
        <move id="5" angle="44.485857403773124"/>
        <move id="6" angle="50.561827259400985"/>
        <move id="7" angle="50.561827259400985"/>
        <move id="8" angle="-90.61263660592579"/>
        <move id="9" angle="-90.61263660592579"/>
        <move id="10" angle="-17.221335318765213"/>
        <move id="11" angle="-17.221335318765213"/>
        <move id="12" angle="-44.44141616794107"/>
        <move id="13" angle="-44.44141616794107"/>
        <move id="14" angle="119.31253670604563"/>
        <move id="15" angle="119.31253670604563"/>
        <move id="16" angle="64.53952673865537"/>
        <move id="17" angle="64.53952673865537"/>
        <move id="18" angle="-88.48027761265794"/>
        <move id="19" angle="-88.48027761265794"/>
        <move id="20" angle="10.976852582389855"/>
        <move id="21" angle="10.976852582389855"/>
    </slot>
    <slot delta="0.1123741909320386">
        <move id="2" angle="-29.427693371573795"/>
        <move id="3" angle="-29.427693371573795"/>
        <move id="4" angle="25.69548656711276"/>
        <move id="5" angle="25.69548656711276"/>
        <move id="6" angle="3.2255346453332683"/>
        <move id="7" angle="3.2255346453332683"/>
        <move id="8" angle="-37.00254605762436"/>
        <move id="9" angle="-37.00254605762436"/>
        <move id="10" angle="-3.683165795340166"/>
        <move id="11" angle="-3.683165795340166"/>
        <move id="12" angle="-44.87395775442958"/>
        <move id="13" angle="-44.87395775442958"/>
        <move id="14" angle="15.226848960519515"/>
        <move id="15" angle="15.226848960519515"/>
        <move id="16" angle="49.90628681780117"/>
        <move id="17" angle="49.90628681780117"/>
        <move id="18" angle="-25.433653466130316"/>
        <move id="19" angle="-25.433653466130316"/>
        <move id="20" angle="80.81324916371571"/>
        <move id="21" angle="80.81324916371571"/>
    </slot>
</behavior>
