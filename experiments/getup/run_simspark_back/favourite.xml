<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49972586126967444">
        <move id="lleg1" angle="-35.71186274438051"/>
        <move id="rleg1" angle="-35.71186274438051"/>
        <move id="lleg2" angle="24.72176927560333"/>
        <move id="rleg2" angle="-24.72176927560333"/>
        <move id="lleg3" angle="63.34789159883463"/>
        <move id="rleg3" angle="63.34789159883463"/>
        <move id="lleg4" angle="-9.204276861211882"/>
        <move id="rleg4" angle="-9.204276861211882"/>
        <move id="lleg5" angle="35.753541846075436"/>
        <move id="rleg5" angle="35.753541846075436"/>
        <move id="lleg6" angle="-16.031932261461137"/>
        <move id="rleg6" angle="16.031932261461137"/>
        <move id="larm1" angle="99.11695626347009"/>
        <move id="rarm1" angle="99.11695626347009"/>
        <move id="larm2" angle="26.09016616434686"/>
        <move id="rarm2" angle="-26.09016616434686"/>
        <move id="larm3" angle="78.06090809364426"/>
        <move id="rarm3" angle="-78.06090809364426"/>
        <move id="larm4" angle="-89.994955349798"/>
        <move id="rarm4" angle="89.994955349798"/>
    </slot>
    <slot delta="0.060211326813457006">
        <move id="lleg1" angle="-79.34861582755012"/>
        <move id="rleg1" angle="-79.34861582755012"/>
        <move id="lleg2" angle="30.586138840183157"/>
        <move id="rleg2" angle="-30.586138840183157"/>
        <move id="lleg3" angle="63.01433112935065"/>
        <move id="rleg3" angle="63.01433112935065"/>
        <move id="lleg4" angle="-1.6405383978991246"/>
        <move id="rleg4" angle="-1.6405383978991246"/>
        <move id="lleg5" angle="5.124689925351596"/>
        <move id="rleg5" angle="5.124689925351596"/>
        <move id="lleg6" angle="-23.043281273004247"/>
        <move id="rleg6" angle="23.043281273004247"/>
        <move id="larm1" angle="-31.87192572255339"/>
        <move id="rarm1" angle="-31.87192572255339"/>
        <move id="larm2" angle="37.262218382044246"/>
        <move id="rarm2" angle="-37.262218382044246"/>
        <move id="larm3" angle="11.306933528894575"/>
        <move id="rarm3" angle="-11.306933528894575"/>
        <move id="larm4" angle="-56.626600399531924"/>
        <move id="rarm4" angle="56.626600399531924"/>
    </slot>
    <slot delta="0.06000647571715201">
        <move id="lleg1" angle="-89.8661656030973"/>
        <move id="rleg1" angle="-89.8661656030973"/>
        <move id="lleg2" angle="12.804489350717557"/>
        <move id="rleg2" angle="-12.804489350717557"/>
        <move id="lleg3" angle="66.6815223279104"/>
        <move id="rleg3" angle="66.6815223279104"/>
        <move id="lleg4" angle="-113.66829125646687"/>
        <move id="rleg4" angle="-113.66829125646687"/>
        <move id="lleg5" angle="-44.99956486080796"/>
        <move id="rleg5" angle="-44.99956486080796"/>
        <move id="lleg6" angle="8.478139306764248"/>
        <move id="rleg6" angle="-8.478139306764248"/>
        <move id="larm1" angle="64.75686913293544"/>
        <move id="rarm1" angle="64.75686913293544"/>
        <move id="larm2" angle="4.142244215220809"/>
        <move id="rarm2" angle="-4.142244215220809"/>
        <move id="larm3" angle="4.873615751761054"/>
        <move id="rarm3" angle="-4.873615751761054"/>
        <move id="larm4" angle="-53.3318117561495"/>
        <move id="rarm4" angle="53.3318117561495"/>
    </slot>
    <slot delta="0.2852511683174848">
        <move id="lleg1" angle="-71.24996836353165"/>
        <move id="rleg1" angle="-71.24996836353165"/>
        <move id="lleg2" angle="26.332374922038575"/>
        <move id="rleg2" angle="-26.332374922038575"/>
        <move id="lleg3" angle="25.818434099985414"/>
        <move id="rleg3" angle="25.818434099985414"/>
        <move id="lleg4" angle="-62.14120029012339"/>
        <move id="rleg4" angle="-62.14120029012339"/>
        <move id="lleg5" angle="-25.733578293504607"/>
        <move id="rleg5" angle="-25.733578293504607"/>
        <move id="lleg6" angle="-15.812093382540546"/>
        <move id="rleg6" angle="15.812093382540546"/>
        <move id="larm1" angle="117.65655771199866"/>
        <move id="rarm1" angle="117.65655771199866"/>
        <move id="larm2" angle="23.37219956432229"/>
        <move id="rarm2" angle="-23.37219956432229"/>
        <move id="larm3" angle="50.92848866336189"/>
        <move id="rarm3" angle="-50.92848866336189"/>
        <move id="larm4" angle="-82.2057335169662"/>
        <move id="rarm4" angle="82.2057335169662"/>
    </slot>
    <slot delta="0.16905940802698077">
        <move id="lleg1" angle="-2.158968278330775"/>
        <move id="rleg1" angle="-2.158968278330775"/>
        <move id="lleg2" angle="-16.74952361212866"/>
        <move id="rleg2" angle="16.74952361212866"/>
        <move id="lleg3" angle="16.52134028928961"/>
        <move id="rleg3" angle="16.52134028928961"/>
        <move id="lleg4" angle="-31.018900127761167"/>
        <move id="rleg4" angle="-31.018900127761167"/>
        <move id="lleg5" angle="7.984234037009006"/>
        <move id="rleg5" angle="7.984234037009006"/>
        <move id="lleg6" angle="-33.114544120112384"/>
        <move id="rleg6" angle="33.114544120112384"/>
        <move id="larm1" angle="-4.989500762970636"/>
        <move id="rarm1" angle="-4.989500762970636"/>
        <move id="larm2" angle="45.977580160872975"/>
        <move id="rarm2" angle="-45.977580160872975"/>
        <move id="larm3" angle="73.7150913890375"/>
        <move id="rarm3" angle="-73.7150913890375"/>
        <move id="larm4" angle="-57.91270331362856"/>
        <move id="rarm4" angle="57.91270331362856"/>
    </slot>
</behavior>
