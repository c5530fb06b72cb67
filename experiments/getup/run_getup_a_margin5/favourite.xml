<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49068359694416286">
        <move id="lleg1" angle="-19.842799502705986"/>
        <move id="rleg1" angle="-19.842799502705986"/>
        <move id="lleg2" angle="7.4882096898376425"/>
        <move id="rleg2" angle="-7.4882096898376425"/>
        <move id="lleg3" angle="48.12273338938827"/>
        <move id="rleg3" angle="48.12273338938827"/>
        <move id="lleg4" angle="0.9117974405338121"/>
        <move id="rleg4" angle="0.9117974405338121"/>
        <move id="lleg5" angle="74.51714281402468"/>
        <move id="rleg5" angle="74.51714281402468"/>
        <move id="lleg6" angle="-28.266367905904264"/>
        <move id="rleg6" angle="28.266367905904264"/>
        <move id="larm1" angle="41.7952313389158"/>
        <move id="rarm1" angle="41.7952313389158"/>
        <move id="larm2" angle="86.58915995384457"/>
        <move id="rarm2" angle="-86.58915995384457"/>
        <move id="larm3" angle="27.027770147644432"/>
        <move id="rarm3" angle="-27.027770147644432"/>
        <move id="larm4" angle="-37.11296107424205"/>
        <move id="rarm4" angle="37.11296107424205"/>
    </slot>
    <slot delta="0.49380787208702703">
        <move id="lleg1" angle="-67.37094120535964"/>
        <move id="rleg1" angle="-67.37094120535964"/>
        <move id="lleg2" angle="42.54984628283658"/>
        <move id="rleg2" angle="-42.54984628283658"/>
        <move id="lleg3" angle="63.47223903396317"/>
        <move id="rleg3" angle="63.47223903396317"/>
        <move id="lleg4" angle="-28.756233155196483"/>
        <move id="rleg4" angle="-28.756233155196483"/>
        <move id="lleg5" angle="-4.593557932272114"/>
        <move id="rleg5" angle="-4.593557932272114"/>
        <move id="lleg6" angle="-2.199233380460628"/>
        <move id="rleg6" angle="2.199233380460628"/>
        <move id="larm1" angle="5.317197207648377"/>
        <move id="rarm1" angle="5.317197207648377"/>
        <move id="larm2" angle="24.267167312029272"/>
        <move id="rarm2" angle="-24.267167312029272"/>
        <move id="larm3" angle="-34.74202421803743"/>
        <move id="rarm3" angle="34.74202421803743"/>
        <move id="larm4" angle="-84.50112337528623"/>
        <move id="rarm4" angle="84.50112337528623"/>
    </slot>
    <slot delta="0.12744604316766095">
        <move id="lleg1" angle="-89.99423388203054"/>
        <move id="rleg1" angle="-89.99423388203054"/>
        <move id="lleg2" angle="44.14349941722364"/>
        <move id="rleg2" angle="-44.14349941722364"/>
        <move id="lleg3" angle="84.34941560181598"/>
        <move id="rleg3" angle="84.34941560181598"/>
        <move id="lleg4" angle="-126.44923884908451"/>
        <move id="rleg4" angle="-126.44923884908451"/>
        <move id="lleg5" angle="8.233123385541752"/>
        <move id="rleg5" angle="8.233123385541752"/>
        <move id="lleg6" angle="-4.775338515085881"/>
        <move id="rleg6" angle="4.775338515085881"/>
        <move id="larm1" angle="55.10088388290524"/>
        <move id="rarm1" angle="55.10088388290524"/>
        <move id="larm2" angle="3.1540312091499203"/>
        <move id="rarm2" angle="-3.1540312091499203"/>
        <move id="larm3" angle="-8.757999868157347"/>
        <move id="rarm3" angle="8.757999868157347"/>
        <move id="larm4" angle="-0.7273901944199039"/>
        <move id="rarm4" angle="0.7273901944199039"/>
    </slot>
    <slot delta="0.06469542846152632">
        <move id="lleg1" angle="-71.94742583542671"/>
        <move id="rleg1" angle="-71.94742583542671"/>
        <move id="lleg2" angle="44.900663004050905"/>
        <move id="rleg2" angle="-44.900663004050905"/>
        <move id="lleg3" angle="49.09281053134387"/>
        <move id="rleg3" angle="49.09281053134387"/>
        <move id="lleg4" angle="-89.61393578261537"/>
        <move id="rleg4" angle="-89.61393578261537"/>
        <move id="lleg5" angle="-16.631055091633073"/>
        <move id="rleg5" angle="-16.631055091633073"/>
        <move id="lleg6" angle="-44.38486034867682"/>
        <move id="rleg6" angle="44.38486034867682"/>
        <move id="larm1" angle="119.63179665397946"/>
        <move id="rarm1" angle="119.63179665397946"/>
        <move id="larm2" angle="65.61716041258356"/>
        <move id="rarm2" angle="-65.61716041258356"/>
        <move id="larm3" angle="88.45407674968205"/>
        <move id="rarm3" angle="-88.45407674968205"/>
        <move id="larm4" angle="-13.354082628824841"/>
        <move id="rarm4" angle="13.354082628824841"/>
    </slot>
    <slot delta="0.12683234652881464">
        <move id="lleg1" angle="-29.10237479859102"/>
        <move id="rleg1" angle="-29.10237479859102"/>
        <move id="lleg2" angle="27.01161057257334"/>
        <move id="rleg2" angle="-27.01161057257334"/>
        <move id="lleg3" angle="3.7474216049901274"/>
        <move id="rleg3" angle="3.7474216049901274"/>
        <move id="lleg4" angle="-36.15938843179332"/>
        <move id="rleg4" angle="-36.15938843179332"/>
        <move id="lleg5" angle="-4.746000612853573"/>
        <move id="rleg5" angle="-4.746000612853573"/>
        <move id="lleg6" angle="-44.934594906381946"/>
        <move id="rleg6" angle="44.934594906381946"/>
        <move id="larm1" angle="15.059554478089261"/>
        <move id="rarm1" angle="15.059554478089261"/>
        <move id="larm2" angle="51.13489128035825"/>
        <move id="rarm2" angle="-51.13489128035825"/>
        <move id="larm3" angle="23.954075064610272"/>
        <move id="rarm3" angle="-23.954075064610272"/>
        <move id="larm4" angle="-85.95097056507736"/>
        <move id="rarm4" angle="85.95097056507736"/>
    </slot>
</behavior>
