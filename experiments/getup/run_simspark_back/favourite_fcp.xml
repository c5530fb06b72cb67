<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49972586126967444">
        <move id="2" angle="-35.71186274438051"/>
        <move id="3" angle="-35.71186274438051"/>
        <move id="4" angle="24.72176927560333"/>
        <move id="5" angle="24.72176927560333"/>
        <move id="6" angle="63.34789159883463"/>
        <move id="7" angle="63.34789159883463"/>
        <move id="8" angle="-9.204276861211882"/>
        <move id="9" angle="-9.204276861211882"/>
        <move id="10" angle="35.753541846075436"/>
        <move id="11" angle="35.753541846075436"/>
        <move id="12" angle="-16.031932261461137"/>
        <move id="13" angle="-16.031932261461137"/>
        <move id="14" angle="99.11695626347009"/>
        <move id="15" angle="99.11695626347009"/>
        <move id="16" angle="26.09016616434686"/>
        <move id="17" angle="26.09016616434686"/>
        <move id="18" angle="-78.06090809364426"/>
        <move id="19" angle="-78.06090809364426"/>
        <move id="20" angle="89.994955349798"/>
        <move id="21" angle="89.994955349798"/>
    </slot>
    <slot delta="0.060211326813457006">
        <move id="2" angle="-79.34861582755012"/>
        <move id="3" angle="-79.34861582755012"/>
        <move id="4" angle="30.586138840183157"/>
        <move id="5" angle="30.586138840183157"/>
        <move id="6" angle="63.01433112935065"/>
        <move id="7" angle="63.01433112935065"/>
        <move id="8" angle="-1.6405383978991246"/>
        <move id="9" angle="-1.6405383978991246"/>
        <move id="10" angle="5.124689925351596"/>
        <move id="11" angle="5.124689925351596"/>
        <move id="12" angle="-23.043281273004247"/>
        <move id="13" angle="-23.043281273004247"/>
        <move id="14" angle="-31.87192572255339"/>
        <move id="15" angle="-31.87192572255339"/>
        <move id="16" angle="37.262218382044246"/>
        <move id="17" angle="37.262218382044246"/>
        <move id="18" angle="-11.306933528894575"/>
        <move id="19" angle="-11.306933528894575"/>
        <move id="20" angle="56.626600399531924"/>
        <move id="21" angle="56.626600399531924"/>
    </slot>
    <slot delta="0.06000647571715201">
        <move id="2" angle="-89.8661656030973"/>
        <move id="3" angle="-89.8661656030973"/>
        <move id="4" angle="12.804489350717557"/>
        <move id="5" angle="12.804489350717557"/>
        <move id="6" angle="66.6815223279104"/>
        <move id="7" angle="66.6815223279104"/>
        <move id="8" angle="-113.66829125646687"/>
        <move id="9" angle="-113.66829125646687"/>
        <move id="10" angle="-44.99956486080796"/>
        <move id="11" angle="-44.99956486080796"/>
        <move id="12" angle="8.478139306764248"/>
        <move id="13" angle="8.478139306764248"/>
        <move id="14" angle="64.75686913293544"/>
        <move id="15" angle="64.75686913293544"/>
        <move id="16" angle="4.142244215220809"/>
        <move id="17" angle="4.142244215220809"/>
        <move id="18" angle="-4.873615751761054"/>
        <move id="19" angle="-4.873615751761054"/>
        <move id="20" angle="53.3318117561495"/>
        <move id="21" angle="53.3318117561495"/>
    </slot>
    <slot delta="0.2852511683174848">
        <move id="2" angle="-71.24996836353165"/>
        <move id="3" angle="-71.24996836353165"/>
        <move id="4" angle="26.332374922038575"/>
        <move id="5" angle="26.332374922038575"/>
        <move id="6" angle="25.818434099985414"/>
        <move id="7" angle="25.818434099985414"/>
        <move id="8" angle="-62.14120029012339"/>
        <move id="9" angle="-62.14120029012339"/>
        <move id="10" angle="-25.733578293504607"/>
        <move id="11" angle="-25.733578293504607"/>
        <move id="12" angle="-15.812093382540546"/>
        <move id="13" angle="-15.812093382540546"/>
        <move id="14" angle="117.65655771199866"/>
        <move id="15" angle="117.65655771199866"/>
        <move id="16" angle="23.37219956432229"/>
        <move id="17" angle="23.37219956432229"/>
        <move id="18" angle="-50.92848866336189"/>
        <move id="19" angle="-50.92848866336189"/>
        <move id="20" angle="82.2057335169662"/>
        <move id="21" angle="82.2057335169662"/>
    </slot>
    <slot delta="0.16905940802698077">
        <move id="2" angle="-2.158968278330775"/>
        <move id="3" angle="-2.158968278330775"/>
        <move id="4" angle="-16.74952361212866"/>
        <move id="5" angle="-16.74952361212866"/>
        <move id="6" angle="16.52134028928961"/>
        <move id="7" angle="16.52134028928961"/>
        <move id="8" angle="-31.018900127761167"/>
        <move id="9" angle="-31.018900127761167"/>
        <move id="10" angle="7.984234037009006"/>
        <move id="11" angle="7.984234037009006"/>
        <move id="12" angle="-33.114544120112384"/>
        <move id="13" angle="-33.114544120112384"/>
        <move id="14" angle="-4.989500762970636"/>
        <move id="15" angle="-4.989500762970636"/>
        <move id="16" angle="45.977580160872975"/>
        <move id="17" angle="45.977580160872975"/>
        <move id="18" angle="-73.7150913890375"/>
        <move id="19" angle="-73.7150913890375"/>
        <move id="20" angle="57.91270331362856"/>
        <move id="21" angle="57.91270331362856"/>
    </slot>
</behavior>
