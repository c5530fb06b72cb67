<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0">
    <slot delta="0.19902302528642501">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-12.555471872209413"/>
        <move id="3" angle="-6.193190888521526"/>
        <move id="4" angle="43.00752453222687"/>
        <move id="5" angle="-13.986312278385881"/>
        <move id="6" angle="16.739398300264163"/>
        <move id="7" angle="69.83175301991136"/>
        <move id="8" angle="-29.067701347618666"/>
        <move id="9" angle="-87.92309090785164"/>
        <move id="10" angle="56.779400244433816"/>
        <move id="11" angle="17.873091973235862"/>
        <move id="12" angle="10.783911790820735"/>
        <move id="13" angle="-24.188559072258975"/>
        <move id="14" angle="-94.40185578897356"/>
        <move id="15" angle="-62.89286995075609"/>
        <move id="16" angle="25.065978468548515"/>
        <move id="17" angle="56.20865803104387"/>
        <move id="18" angle="58.191096260714076"/>
        <move id="19" angle="42.78325333076719"/>
        <move id="20" angle="37.72245134889572"/>
        <move id="21" angle="15.577771905054298"/>
    </slot>
    <slot delta="0.04620050976968139">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-35.51032866641847"/>
        <move id="3" angle="-40.48384865378243"/>
        <move id="4" angle="-8.758533140385858"/>
        <move id="5" angle="30.974259516730537"/>
        <move id="6" angle="0.5093347434175879"/>
        <move id="7" angle="53.97014766494111"/>
        <move id="8" angle="-27.785849177732022"/>
        <move id="9" angle="-46.91266282437874"/>
        <move id="10" angle="9.229018665361814"/>
        <move id="11" angle="-4.839213123071122"/>
        <move id="12" angle="-24.784180611746834"/>
        <move id="13" angle="-44.88306013086085"/>
        <move id="14" angle="-54.416592902613814"/>
        <move id="15" angle="-94.80931927660373"/>
        <move id="16" angle="48.028824607747076"/>
        <move id="17" angle="7.381790140346819"/>
        <move id="18" angle="58.91346769863088"/>
        <move id="19" angle="71.88404038208972"/>
        <move id="20" angle="0.13211250747837866"/>
        <move id="21" angle="10.348092576178631"/>
    </slot>
    <slot delta="0.13758832911347227">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-9.826764284058196"/>
        <move id="3" angle="-23.62101952390052"/>
        <move id="4" angle="-22.14289482787357"/>
        <move id="5" angle="15.517218576801312"/>
        <move id="6" angle="-1.5471698321887182"/>
        <move id="7" angle="53.19876951597983"/>
        <move id="8" angle="-8.431025955727362"/>
        <move id="9" angle="-32.779813722856765"/>
        <move id="10" angle="-9.7155528302365"/>
        <move id="11" angle="-31.123109446699036"/>
        <move id="12" angle="7.268001878413086"/>
        <move id="13" angle="-11.593935688422357"/>
        <move id="14" angle="-49.05496430302793"/>
        <move id="15" angle="-102.37250683438756"/>
        <move id="16" angle="26.012093048854194"/>
        <move id="17" angle="38.3844189436443"/>
        <move id="18" angle="106.58712765157225"/>
        <move id="19" angle="105.59784861404452"/>
        <move id="20" angle="3.587280425130693"/>
        <move id="21" angle="36.470535969292605"/>
    </slot>
</behavior>
