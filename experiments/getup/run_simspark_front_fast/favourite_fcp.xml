<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.18164727612055015">
        <move id="2" angle="-16.88333551536388"/>
        <move id="3" angle="-16.88333551536388"/>
        <move id="4" angle="39.963078594161516"/>
        <move id="5" angle="39.963078594161516"/>
        <move id="6" angle="1.6312824734332079"/>
        <move id="7" angle="1.6312824734332079"/>
        <move id="8" angle="-29.024519436193817"/>
        <move id="9" angle="-29.024519436193817"/>
        <move id="10" angle="-24.31491044625772"/>
        <move id="11" angle="-24.31491044625772"/>
        <move id="12" angle="-26.82161345140883"/>
        <move id="13" angle="-26.82161345140883"/>
        <move id="14" angle="-106.52527851582212"/>
        <move id="15" angle="-106.52527851582212"/>
        <move id="16" angle="84.38778203319833"/>
        <move id="17" angle="84.38778203319833"/>
        <move id="18" angle="21.195702916654433"/>
        <move id="19" angle="21.195702916654433"/>
        <move id="20" angle="33.2281570121877"/>
        <move id="21" angle="33.2281570121877"/>
    </slot>
    <slot delta="0.06012209320003287">
        <move id="2" angle="-63.26373934531035"/>
        <move id="3" angle="-63.26373934531035"/>
        <move id="4" angle="44.384082615489945"/>
        <move id="5" angle="44.384082615489945"/>
        <move id="6" angle="92.88540271598463"/>
        <move id="7" angle="92.88540271598463"/>
        <move id="8" angle="-48.51452642914237"/>
        <move id="9" angle="-48.51452642914237"/>
        <move id="10" angle="66.6276961287255"/>
        <move id="11" angle="66.6276961287255"/>
        <move id="12" angle="-12.09797059364341"/>
        <move id="13" angle="-12.09797059364341"/>
        <move id="14" angle="55.216271996950354"/>
        <move id="15" angle="55.216271996950354"/>
        <move id="16" angle="90.8016282372184"/>
        <move id="17" angle="90.8016282372184"/>
        <move id="18" angle="-43.54072226089327"/>
        <move id="19" angle="-43.54072226089327"/>
        <move id="20" angle="42.45010837672481"/>
        <move id="21" angle="42.45010837672481"/>
    </slot>
    <slot delta="0.06183261479037449">
        <move id="2" angle="-51.517763827772626"/>
        <move id="3" angle="-51.517763827772626"/>
        <move id="4" angle="42.49355530171107"/>
        <move id="5" angle="42.49355530171107"/>
        <move id="6" angle="39.28126562003205"/>
        <move id="7" angle="39.28126562003205"/>
        <move id="8" angle="-80.41279474723825"/>
        <move id="9" angle="-80.41279474723825"/>
        <move id="10" angle="68.15731232769859"/>
        <move id="11" angle="68.15731232769859"/>
        <move id="12" angle="7.754480071338058"/>
        <move id="13" angle="7.754480071338058"/>
        <move id="14" angle="-28.098950136991782"/>
        <move id="15" angle="-28.098950136991782"/>
        <move id="16" angle="21.865816961584922"/>
        <move id="17" angle="21.865816961584922"/>
        <move id="18" angle="79.64546232342066"/>
        <move id="19" angle="79.64546232342066"/>
        <move id="20" angle="78.48764414081322"/>
        <move id="21" angle="78.48764414081322"/>
    </slot>
    <slot delta="0.3020606118951264">
        <move id="2" angle="-59.63923671930544"/>
        <move id="3" angle="-59.63923671930544"/>
        <move id="4" angle="-24.50434635330277"/>
        <move id="5" angle="-24.50434635330277"/>
        <move id="6" angle="88.18155173013236"/>
        <move id="7" angle="88.18155173013236"/>
        <move id="8" angle="-12.724138538555685"/>
        <move id="9" angle="-12.724138538555685"/>
        <move id="10" angle="-11.17668324936113"/>
        <move id="11" angle="-11.17668324936113"/>
        <move id="12" angle="-36.72292081758101"/>
        <move id="13" angle="-36.72292081758101"/>
        <move id="14" angle="77.14793751283513"/>
        <move id="15" angle="77.14793751283513"/>
        <move id="16" angle="82.25397628773871"/>
        <move id="17" angle="82.25397628773871"/>
        <move id="18" angle="8.458339539384404"/>
        <move id="19" angle="8.458339539384404"/>
        <move id="20" angle="-0.9982993887489826"/>
        <move id="21" angle="-0.9982993887489826"/>
    </slot>
    <slot delta="0.13110101478548555">
        <move id="2" angle="-50.74669439489878"/>
        <move id="3" angle="-50.74669439489878"/>
        <move id="4" angle="44.71879076911585"/>
        <move id="5" angle="44.71879076911585"/>
        <move id="6" angle="63.610893689270526"/>
        <move id="7" angle="63.610893689270526"/>
        <move id="8" angle="-123.94803975824357"/>
        <move id="9" angle="-123.94803975824357"/>
        <move id="10" angle="1.739243019087784"/>
        <move id="11" angle="1.739243019087784"/>
        <move id="12" angle="-32.16070824723471"/>
        <move id="13" angle="-32.16070824723471"/>
        <move id="14" angle="-90.66358904583876"/>
        <move id="15" angle="-90.66358904583876"/>
        <move id="16" angle="91.92734834391916"/>
        <move id="17" angle="91.92734834391916"/>
        <move id="18" angle="53.237253747266536"/>
        <move id="19" angle="53.237253747266536"/>
        <move id="20" angle="-0.6208663251582216"/>
        <move id="21" angle="-0.6208663251582216"/>
    </slot>
</behavior>
