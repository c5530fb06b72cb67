<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.18164727612055015">
        <move id="lleg1" angle="-16.88333551536388"/>
        <move id="rleg1" angle="-16.88333551536388"/>
        <move id="lleg2" angle="39.963078594161516"/>
        <move id="rleg2" angle="-39.963078594161516"/>
        <move id="lleg3" angle="1.6312824734332079"/>
        <move id="rleg3" angle="1.6312824734332079"/>
        <move id="lleg4" angle="-29.024519436193817"/>
        <move id="rleg4" angle="-29.024519436193817"/>
        <move id="lleg5" angle="-24.31491044625772"/>
        <move id="rleg5" angle="-24.31491044625772"/>
        <move id="lleg6" angle="-26.82161345140883"/>
        <move id="rleg6" angle="26.82161345140883"/>
        <move id="larm1" angle="-106.52527851582212"/>
        <move id="rarm1" angle="-106.52527851582212"/>
        <move id="larm2" angle="84.38778203319833"/>
        <move id="rarm2" angle="-84.38778203319833"/>
        <move id="larm3" angle="-21.195702916654433"/>
        <move id="rarm3" angle="21.195702916654433"/>
        <move id="larm4" angle="-33.2281570121877"/>
        <move id="rarm4" angle="33.2281570121877"/>
    </slot>
    <slot delta="0.06012209320003287">
        <move id="lleg1" angle="-63.26373934531035"/>
        <move id="rleg1" angle="-63.26373934531035"/>
        <move id="lleg2" angle="44.384082615489945"/>
        <move id="rleg2" angle="-44.384082615489945"/>
        <move id="lleg3" angle="92.88540271598463"/>
        <move id="rleg3" angle="92.88540271598463"/>
        <move id="lleg4" angle="-48.51452642914237"/>
        <move id="rleg4" angle="-48.51452642914237"/>
        <move id="lleg5" angle="66.6276961287255"/>
        <move id="rleg5" angle="66.6276961287255"/>
        <move id="lleg6" angle="-12.09797059364341"/>
        <move id="rleg6" angle="12.09797059364341"/>
        <move id="larm1" angle="55.216271996950354"/>
        <move id="rarm1" angle="55.216271996950354"/>
        <move id="larm2" angle="90.8016282372184"/>
        <move id="rarm2" angle="-90.8016282372184"/>
        <move id="larm3" angle="43.54072226089327"/>
        <move id="rarm3" angle="-43.54072226089327"/>
        <move id="larm4" angle="-42.45010837672481"/>
        <move id="rarm4" angle="42.45010837672481"/>
    </slot>
    <slot delta="0.06183261479037449">
        <move id="lleg1" angle="-51.517763827772626"/>
        <move id="rleg1" angle="-51.517763827772626"/>
        <move id="lleg2" angle="42.49355530171107"/>
        <move id="rleg2" angle="-42.49355530171107"/>
        <move id="lleg3" angle="39.28126562003205"/>
        <move id="rleg3" angle="39.28126562003205"/>
        <move id="lleg4" angle="-80.41279474723825"/>
        <move id="rleg4" angle="-80.41279474723825"/>
        <move id="lleg5" angle="68.15731232769859"/>
        <move id="rleg5" angle="68.15731232769859"/>
        <move id="lleg6" angle="7.754480071338058"/>
        <move id="rleg6" angle="-7.754480071338058"/>
        <move id="larm1" angle="-28.098950136991782"/>
        <move id="rarm1" angle="-28.098950136991782"/>
        <move id="larm2" angle="21.865816961584922"/>
        <move id="rarm2" angle="-21.865816961584922"/>
        <move id="larm3" angle="-79.64546232342066"/>
        <move id="rarm3" angle="79.64546232342066"/>
        <move id="larm4" angle="-78.48764414081322"/>
        <move id="rarm4" angle="78.48764414081322"/>
    </slot>
    <slot delta="0.3020606118951264">
        <move id="lleg1" angle="-59.63923671930544"/>
        <move id="rleg1" angle="-59.63923671930544"/>
        <move id="lleg2" angle="-24.50434635330277"/>
        <move id="rleg2" angle="24.50434635330277"/>
        <move id="lleg3" angle="88.18155173013236"/>
        <move id="rleg3" angle="88.18155173013236"/>
        <move id="lleg4" angle="-12.724138538555685"/>
        <move id="rleg4" angle="-12.724138538555685"/>
        <move id="lleg5" angle="-11.17668324936113"/>
        <move id="rleg5" angle="-11.17668324936113"/>
        <move id="lleg6" angle="-36.72292081758101"/>
        <move id="rleg6" angle="36.72292081758101"/>
        <move id="larm1" angle="77.14793751283513"/>
        <move id="rarm1" angle="77.14793751283513"/>
        <move id="larm2" angle="82.25397628773871"/>
        <move id="rarm2" angle="-82.25397628773871"/>
        <move id="larm3" angle="-8.458339539384404"/>
        <move id="rarm3" angle="8.458339539384404"/>
        <move id="larm4" angle="0.9982993887489826"/>
        <move id="rarm4" angle="-0.9982993887489826"/>
    </slot>
    <slot delta="0.13110101478548555">
        <move id="lleg1" angle="-50.74669439489878"/>
        <move id="rleg1" angle="-50.74669439489878"/>
        <move id="lleg2" angle="44.71879076911585"/>
        <move id="rleg2" angle="-44.71879076911585"/>
        <move id="lleg3" angle="63.610893689270526"/>
        <move id="rleg3" angle="63.610893689270526"/>
        <move id="lleg4" angle="-123.94803975824357"/>
        <move id="rleg4" angle="-123.94803975824357"/>
        <move id="lleg5" angle="1.739243019087784"/>
        <move id="rleg5" angle="1.739243019087784"/>
        <move id="lleg6" angle="-32.16070824723471"/>
        <move id="rleg6" angle="32.16070824723471"/>
        <move id="larm1" angle="-90.66358904583876"/>
        <move id="rarm1" angle="-90.66358904583876"/>
        <move id="larm2" angle="91.92734834391916"/>
        <move id="rarm2" angle="-91.92734834391916"/>
        <move id="larm3" angle="-53.237253747266536"/>
        <move id="rarm3" angle="53.237253747266536"/>
        <move id="larm4" angle="0.6208663251582216"/>
        <move id="rarm4" angle="-0.6208663251582216"/>
    </slot>
</behavior>
