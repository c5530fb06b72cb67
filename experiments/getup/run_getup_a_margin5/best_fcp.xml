<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4906314030005121">
        <move id="2" angle="-20.072105289587398"/>
        <move id="3" angle="-20.072105289587398"/>
        <move id="4" angle="7.765712106838059"/>
        <move id="5" angle="7.765712106838059"/>
        <move id="6" angle="47.857483876372626"/>
        <move id="7" angle="47.857483876372626"/>
        <move id="8" angle="0.8910595627145117"/>
        <move id="9" angle="0.8910595627145117"/>
        <move id="10" angle="74.6280899656038"/>
        <move id="11" angle="74.6280899656038"/>
        <move id="12" angle="-28.647257763770988"/>
        <move id="13" angle="-28.647257763770988"/>
        <move id="14" angle="41.7442540578282"/>
        <move id="15" angle="41.7442540578282"/>
        <move id="16" angle="86.49912439529355"/>
        <move id="17" angle="86.49912439529355"/>
        <move id="18" angle="-27.309411713040493"/>
        <move id="19" angle="-27.309411713040493"/>
        <move id="20" angle="37.22767382275473"/>
        <move id="21" angle="37.22767382275473"/>
    </slot>
    <slot delta="0.4931894334618384">
        <move id="2" angle="-67.5303061789618"/>
        <move id="3" angle="-67.5303061789618"/>
        <move id="4" angle="42.5970794725261"/>
        <move id="5" angle="42.5970794725261"/>
        <move id="6" angle="63.193514251684086"/>
        <move id="7" angle="63.193514251684086"/>
        <move id="8" angle="-28.541721447090936"/>
        <move id="9" angle="-28.541721447090936"/>
        <move id="10" angle="-4.808826485456015"/>
        <move id="11" angle="-4.808826485456015"/>
        <move id="12" angle="-2.257304954527376"/>
        <move id="13" angle="-2.257304954527376"/>
        <move id="14" angle="5.228271416348205"/>
        <move id="15" angle="5.228271416348205"/>
        <move id="16" angle="24.392666072020297"/>
        <move id="17" angle="24.392666072020297"/>
        <move id="18" angle="34.81095634505887"/>
        <move id="19" angle="34.81095634505887"/>
        <move id="20" angle="85.11010903677118"/>
        <move id="21" angle="85.11010903677118"/>
    </slot>
    <slot delta="0.12111010110319545">
        <move id="2" angle="-89.98595835143597"/>
        <move id="3" angle="-89.98595835143597"/>
        <move id="4" angle="44.16516589637758"/>
        <move id="5" angle="44.16516589637758"/>
        <move id="6" angle="84.58577558109155"/>
        <move id="7" angle="84.58577558109155"/>
        <move id="8" angle="-126.39875373325441"/>
        <move id="9" angle="-126.39875373325441"/>
        <move id="10" angle="7.949854549279953"/>
        <move id="11" angle="7.949854549279953"/>
        <move id="12" angle="-4.752318302338429"/>
        <move id="13" angle="-4.752318302338429"/>
        <move id="14" angle="54.88947736713792"/>
        <move id="15" angle="54.88947736713792"/>
        <move id="16" angle="3.2491763029895306"/>
        <move id="17" angle="3.2491763029895306"/>
        <move id="18" angle="9.010250932775733"/>
        <move id="19" angle="9.010250932775733"/>
        <move id="20" angle="1.0380076257455926"/>
        <move id="21" angle="1.0380076257455926"/>
    </slot>
    <slot delta="0.06541374849614014">
        <move id="2" angle="-71.8534901374882"/>
        <move id="3" angle="-71.8534901374882"/>
        <move id="4" angle="44.88887614751455"/>
        <move id="5" angle="44.88887614751455"/>
        <move id="6" angle="49.09288195600495"/>
        <move id="7" angle="49.09288195600495"/>
        <move id="8" angle="-89.86507043668504"/>
        <move id="9" angle="-89.86507043668504"/>
        <move id="10" angle="-16.474969990924833"/>
        <move id="11" angle="-16.474969990924833"/>
        <move id="12" angle="-44.442602009562236"/>
        <move id="13" angle="-44.442602009562236"/>
        <move id="14" angle="119.49114437850201"/>
        <move id="15" angle="119.49114437850201"/>
        <move id="16" angle="65.48833310896953"/>
        <move id="17" angle="65.48833310896953"/>
        <move id="18" angle="-88.08075766319104"/>
        <move id="19" angle="-88.08075766319104"/>
        <move id="20" angle="13.387409664079566"/>
        <move id="21" angle="13.387409664079566"/>
    </slot>
    <slot delta="0.1210929218356682">
        <move id="2" angle="-29.105957729348766"/>
        <move id="3" angle="-29.105957729348766"/>
        <move id="4" angle="26.67044043879352"/>
        <move id="5" angle="26.67044043879352"/>
        <move id="6" angle="3.6903078195622507"/>
        <move id="7" angle="3.6903078195622507"/>
        <move id="8" angle="-36.086840277456304"/>
        <move id="9" angle="-36.086840277456304"/>
        <move id="10" angle="-4.772214398331424"/>
        <move id="11" angle="-4.772214398331424"/>
        <move id="12" angle="-44.96898946886038"/>
        <move id="13" angle="-44.96898946886038"/>
        <move id="14" angle="14.869895026573804"/>
        <move id="15" angle="14.869895026573804"/>
        <move id="16" angle="51.28377976879662"/>
        <move id="17" angle="51.28377976879662"/>
        <move id="18" angle="-24.02694390240063"/>
        <move id="19" angle="-24.02694390240063"/>
        <move id="20" angle="85.85052940188403"/>
        <move id="21" angle="85.85052940188403"/>
    </slot>
</behavior>
