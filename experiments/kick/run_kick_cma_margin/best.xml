<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior">
    <slot delta="0.19902302528642501">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-12.555471872209413"/>
        <move id="rleg1" angle="-6.193190888521526"/>
        <move id="lleg2" angle="43.00752453222687"/>
        <move id="rleg2" angle="13.986312278385881"/>
        <move id="lleg3" angle="16.739398300264163"/>
        <move id="rleg3" angle="69.83175301991136"/>
        <move id="lleg4" angle="-29.067701347618666"/>
        <move id="rleg4" angle="-87.92309090785164"/>
        <move id="lleg5" angle="56.779400244433816"/>
        <move id="rleg5" angle="17.873091973235862"/>
        <move id="lleg6" angle="10.783911790820735"/>
        <move id="rleg6" angle="24.188559072258975"/>
        <move id="larm1" angle="-94.40185578897356"/>
        <move id="rarm1" angle="-62.89286995075609"/>
        <move id="larm2" angle="25.065978468548515"/>
        <move id="rarm2" angle="-56.20865803104387"/>
        <move id="larm3" angle="-58.191096260714076"/>
        <move id="rarm3" angle="42.78325333076719"/>
        <move id="larm4" angle="-37.72245134889572"/>
        <move id="rarm4" angle="15.577771905054298"/>
    </slot>
    <slot delta="0.04620050976968139">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-35.51032866641847"/>
        <move id="rleg1" angle="-40.48384865378243"/>
        <move id="lleg2" angle="-8.758533140385858"/>
        <move id="rleg2" angle="-30.974259516730537"/>
        <move id="lleg3" angle="0.5093347434175879"/>
        <move id="rleg3" angle="53.97014766494111"/>
        <move id="lleg4" angle="-27.785849177732022"/>
        <move id="rleg4" angle="-46.91266282437874"/>
        <move id="lleg5" angle="9.229018665361814"/>
        <move id="rleg5" angle="-4.839213123071122"/>
        <move id="lleg6" angle="-24.784180611746834"/>
        <move id="rleg6" angle="44.88306013086085"/>
        <move id="larm1" angle="-54.416592902613814"/>
        <move id="rarm1" angle="-94.80931927660373"/>
        <move id="larm2" angle="48.028824607747076"/>
        <move id="rarm2" angle="-7.381790140346819"/>
        <move id="larm3" angle="-58.91346769863088"/>
        <move id="rarm3" angle="71.88404038208972"/>
        <move id="larm4" angle="-0.13211250747837866"/>
        <move id="rarm4" angle="10.348092576178631"/>
    </slot>
    <slot delta="0.13758832911347227">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-9.826764284058196"/>
        <move id="rleg1" angle="-23.62101952390052"/>
        <move id="lleg2" angle="-22.14289482787357"/>
        <move id="rleg2" angle="-15.517218576801312"/>
        <move id="lleg3" angle="-1.5471698321887182"/>
        <move id="rleg3" angle="53.19876951597983"/>
        <move id="lleg4" angle="-8.431025955727362"/>
        <move id="rleg4" angle="-32.779813722856765"/>
        <move id="lleg5" angle="-9.7155528302365"/>
        <move id="rleg5" angle="-31.123109446699036"/>
        <move id="lleg6" angle="7.268001878413086"/>
        <move id="rleg6" angle="11.593935688422357"/>
        <move id="larm1" angle="-49.05496430302793"/>
        <move id="rarm1" angle="-102.37250683438756"/>
        <move id="larm2" angle="26.012093048854194"/>
        <move id="rarm2" angle="-38.3844189436443"/>
        <move id="larm3" angle="-106.58712765157225"/>
        <move id="rarm3" angle="105.59784861404452"/>
        <move id="larm4" angle="-3.587280425130693"/>
        <move id="rarm4" angle="36.470535969292605"/>
    </slot>
</behavior>
