<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.49086604164371833">
        <move id="2" angle="-11.552011615358367"/>
        <move id="3" angle="-11.552011615358367"/>
        <move id="4" angle="13.978075410561274"/>
        <move id="5" angle="13.978075410561274"/>
        <move id="6" angle="82.43332920863811"/>
        <move id="7" angle="82.43332920863811"/>
        <move id="8" angle="-0.40678472557871714"/>
        <move id="9" angle="-0.40678472557871714"/>
        <move id="10" angle="63.41411521869637"/>
        <move id="11" angle="63.41411521869637"/>
        <move id="12" angle="-39.28795560452129"/>
        <move id="13" angle="-39.28795560452129"/>
        <move id="14" angle="51.84996735583751"/>
        <move id="15" angle="51.84996735583751"/>
        <move id="16" angle="87.55837380364363"/>
        <move id="17" angle="87.55837380364363"/>
        <move id="18" angle="1.89896034043295"/>
        <move id="19" angle="1.89896034043295"/>
        <move id="20" angle="55.46238374321185"/>
        <move id="21" angle="55.46238374321185"/>
    </slot>
    <slot delta="0.3900923719430874">
        <move id="2" angle="-67.72488290506891"/>
        <move id="3" angle="-67.72488290506891"/>
        <move id="4" angle="-23.929711843783963"/>
        <move id="5" angle="-23.929711843783963"/>
        <move id="6" angle="73.39816797620679"/>
        <move id="7" angle="73.39816797620679"/>
        <move id="8" angle="-67.99867320245346"/>
        <move id="9" angle="-67.99867320245346"/>
        <move id="10" angle="3.7875817258005426"/>
        <move id="11" angle="3.7875817258005426"/>
        <move id="12" angle="-25.58601291522556"/>
        <move id="13" angle="-25.58601291522556"/>
        <move id="14" angle="59.8628844586117"/>
        <move id="15" angle="59.8628844586117"/>
        <move id="16" angle="28.9636777490025"/>
        <move id="17" angle="28.9636777490025"/>
        <move id="18" angle="97.25731320880259"/>
        <move id="19" angle="97.25731320880259"/>
        <move id="20" angle="8.80629301189255"/>
        <move id="21" angle="8.80629301189255"/>
    </slot>
    <slot delta="0.49629462139624597">
        <move id="2" angle="-54.1900081927684"/>
        <move id="3" angle="-54.1900081927684"/>
        <move id="4" angle="-6.480820645085881"/>
        <move id="5" angle="-6.480820645085881"/>
        <move id="6" angle="65.61938435597983"/>
        <move id="7" angle="65.61938435597983"/>
        <move id="8" angle="-11.523119188253872"/>
        <move id="9" angle="-11.523119188253872"/>
        <move id="10" angle="-42.891784051882944"/>
        <move id="11" angle="-42.891784051882944"/>
        <move id="12" angle="3.897756395660913"/>
        <move id="13" angle="3.897756395660913"/>
        <move id="14" angle="111.42097891404104"/>
        <move id="15" angle="111.42097891404104"/>
        <move id="16" angle="6.20183073147299"/>
        <move id="17" angle="6.20183073147299"/>
        <move id="18" angle="106.48757150649631"/>
        <move id="19" angle="106.48757150649631"/>
        <move id="20" angle="39.40492894896194"/>
        <move id="21" angle="39.40492894896194"/>
    </slot>
    <slot delta="0.2733846379438804">
        <move id="2" angle="-86.418611550121"/>
        <move id="3" angle="-86.418611550121"/>
        <move id="4" angle="-23.62428406144454"/>
        <move id="5" angle="-23.62428406144454"/>
        <move id="6" angle="54.86016581026533"/>
        <move id="7" angle="54.86016581026533"/>
        <move id="8" angle="-63.76411789986173"/>
        <move id="9" angle="-63.76411789986173"/>
        <move id="10" angle="57.74746736595907"/>
        <move id="11" angle="57.74746736595907"/>
        <move id="12" angle="9.951611878504238"/>
        <move id="13" angle="9.951611878504238"/>
        <move id="14" angle="13.015018581884974"/>
        <move id="15" angle="13.015018581884974"/>
        <move id="16" angle="30.68073349008808"/>
        <move id="17" angle="30.68073349008808"/>
        <move id="18" angle="23.30323593097812"/>
        <move id="19" angle="23.30323593097812"/>
        <move id="20" angle="60.16496707710967"/>
        <move id="21" angle="60.16496707710967"/>
    </slot>
    <slot delta="0.4350140057796606">
        <move id="2" angle="-7.354004448993919"/>
        <move id="3" angle="-7.354004448993919"/>
        <move id="4" angle="2.564684390663526"/>
        <move id="5" angle="2.564684390663526"/>
        <move id="6" angle="99.07056761259666"/>
        <move id="7" angle="99.07056761259666"/>
        <move id="8" angle="-43.14252353996936"/>
        <move id="9" angle="-43.14252353996936"/>
        <move id="10" angle="-44.857120161552814"/>
        <move id="11" angle="-44.857120161552814"/>
        <move id="12" angle="1.7910447184521985"/>
        <move id="13" angle="1.7910447184521985"/>
        <move id="14" angle="59.955704158799435"/>
        <move id="15" angle="59.955704158799435"/>
        <move id="16" angle="48.242823719505495"/>
        <move id="17" angle="48.242823719505495"/>
        <move id="18" angle="-35.55529095631577"/>
        <move id="19" angle="-35.55529095631577"/>
        <move id="20" angle="33.73782608553571"/>
        <move id="21" angle="33.73782608553571"/>
    </slot>
</behavior>
