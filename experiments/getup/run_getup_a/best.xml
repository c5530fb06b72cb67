<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.7507667309632535">
        <move id="lleg1" angle="-35.068981382940095"/>
        <move id="rleg1" angle="-35.068981382940095"/>
        <move id="lleg2" angle="43.87682440787363"/>
        <move id="rleg2" angle="-43.87682440787363"/>
        <move id="lleg3" angle="48.2743884876937"/>
        <move id="rleg3" angle="48.2743884876937"/>
        <move id="lleg4" angle="-11.098362061218253"/>
        <move id="rleg4" angle="-11.098362061218253"/>
        <move id="lleg5" angle="32.579714990477896"/>
        <move id="rleg5" angle="32.579714990477896"/>
        <move id="lleg6" angle="16.028169102971916"/>
        <move id="rleg6" angle="-16.028169102971916"/>
        <move id="larm1" angle="35.739876837350025"/>
        <move id="rarm1" angle="35.739876837350025"/>
        <move id="larm2" angle="5.854326186615424"/>
        <move id="rarm2" angle="-5.854326186615424"/>
        <move id="larm3" angle="-77.3355675388353"/>
        <move id="rarm3" angle="77.3355675388353"/>
        <move id="larm4" angle="-66.71589158790964"/>
        <move id="rarm4" angle="66.71589158790964"/>
    </slot>
    <slot delta="0.522736214317926">
        <move id="lleg1" angle="-42.43313280866974"/>
        <move id="rleg1" angle="-42.43313280866974"/>
        <move id="lleg2" angle="-22.19038962085068"/>
        <move id="rleg2" angle="22.19038962085068"/>
        <move id="lleg3" angle="99.95930542384598"/>
        <move id="rleg3" angle="99.95930542384598"/>
        <move id="lleg4" angle="-9.892597099346574"/>
        <move id="rleg4" angle="-9.892597099346574"/>
        <move id="lleg5" angle="-19.896210529824792"/>
        <move id="rleg5" angle="-19.896210529824792"/>
        <move id="lleg6" angle="15.01968897667377"/>
        <move id="rleg6" angle="-15.01968897667377"/>
        <move id="larm1" angle="15.386240319496167"/>
        <move id="rarm1" angle="15.386240319496167"/>
        <move id="larm2" angle="67.31815987260309"/>
        <move id="rarm2" angle="-67.31815987260309"/>
        <move id="larm3" angle="-33.40057093889321"/>
        <move id="rarm3" angle="33.40057093889321"/>
        <move id="larm4" angle="-34.909645955691374"/>
        <move id="rarm4" angle="34.909645955691374"/>
    </slot>
    <slot delta="0.27823867816079684">
        <move id="lleg1" angle="-89.68148418800138"/>
        <move id="rleg1" angle="-89.68148418800138"/>
        <move id="lleg2" angle="32.71716399145279"/>
        <move id="rleg2" angle="-32.71716399145279"/>
        <move id="lleg3" angle="12.00494176408349"/>
        <move id="rleg3" angle="12.00494176408349"/>
        <move id="lleg4" angle="-97.85858614691895"/>
        <move id="rleg4" angle="-97.85858614691895"/>
        <move id="lleg5" angle="74.29758350798794"/>
        <move id="rleg5" angle="74.29758350798794"/>
        <move id="lleg6" angle="-6.786191094471498"/>
        <move id="rleg6" angle="6.786191094471498"/>
        <move id="larm1" angle="-28.378664652566897"/>
        <move id="rarm1" angle="-28.378664652566897"/>
        <move id="larm2" angle="93.38914847600714"/>
        <move id="rarm2" angle="-93.38914847600714"/>
        <move id="larm3" angle="-89.62183699969682"/>
        <move id="rarm3" angle="89.62183699969682"/>
        <move id="larm4" angle="-77.3182070952391"/>
        <move id="rarm4" angle="77.3182070952391"/>
    </slot>
    <slot delta="0.2620728901685365">
        <move id="lleg1" angle="0.9823809284166458"/>
        <move id="rleg1" angle="0.9823809284166458"/>
        <move id="lleg2" angle="-11.187523804418985"/>
        <move id="rleg2" angle="11.187523804418985"/>
        <move id="lleg3" angle="97.98536336151679"/>
        <move id="rleg3" angle="97.98536336151679"/>
        <move id="lleg4" angle="-29.155121917597214"/>
        <move id="rleg4" angle="-29.155121917597214"/>
        <move id="lleg5" angle="-44.82306160457967"/>
        <move id="rleg5" angle="-44.82306160457967"/>
        <move id="lleg6" angle="19.628449291474027"/>
        <move id="rleg6" angle="-19.628449291474027"/>
        <move id="larm1" angle="-29.20380849212023"/>
        <move id="rarm1" angle="-29.20380849212023"/>
        <move id="larm2" angle="55.28709782068239"/>
        <move id="rarm2" angle="-55.28709782068239"/>
        <move id="larm3" angle="112.17153690025206"/>
        <move id="rarm3" angle="-112.17153690025206"/>
        <move id="larm4" angle="-25.47610111953111"/>
        <move id="rarm4" angle="25.47610111953111"/>
    </slot>
    <slot delta="0.104687052265663">
        <move id="lleg1" angle="-1.2626933940236853"/>
        <move id="rleg1" angle="-1.2626933940236853"/>
        <move id="lleg2" angle="21.484986918459533"/>
        <move id="rleg2" angle="-21.484986918459533"/>
        <move id="lleg3" angle="26.865213043473"/>
        <move id="rleg3" angle="26.865213043473"/>
        <move id="lleg4" angle="-2.488757035956482"/>
        <move id="rleg4" angle="-2.488757035956482"/>
        <move id="lleg5" angle="-2.625211125842533"/>
        <move id="rleg5" angle="-2.625211125842533"/>
        <move id="lleg6" angle="-41.424182902212685"/>
        <move id="rleg6" angle="41.424182902212685"/>
        <move id="larm1" angle="84.49635698222066"/>
        <move id="rarm1" angle="84.49635698222066"/>
        <move id="larm2" angle="8.290506669078287"/>
        <move id="rarm2" angle="-8.290506669078287"/>
        <move id="larm3" angle="-58.23703910415876"/>
        <move id="rarm3" angle="58.23703910415876"/>
        <move id="larm4" angle="-64.29493188279298"/>
        <move id="rarm4" angle="64.29493188279298"/>
    </slot>
</behavior>
