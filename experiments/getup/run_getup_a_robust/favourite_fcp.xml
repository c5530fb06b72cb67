<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49841858510581266">
        <move id="2" angle="-13.688365125458429"/>
        <move id="3" angle="-13.688365125458429"/>
        <move id="4" angle="9.798287057675136"/>
        <move id="5" angle="9.798287057675136"/>
        <move id="6" angle="61.34791044388822"/>
        <move id="7" angle="61.34791044388822"/>
        <move id="8" angle="-6.276973386428146"/>
        <move id="9" angle="-6.276973386428146"/>
        <move id="10" angle="74.36252407981306"/>
        <move id="11" angle="74.36252407981306"/>
        <move id="12" angle="-29.211808207101328"/>
        <move id="13" angle="-29.211808207101328"/>
        <move id="14" angle="45.69523301308649"/>
        <move id="15" angle="45.69523301308649"/>
        <move id="16" angle="88.23440501353642"/>
        <move id="17" angle="88.23440501353642"/>
        <move id="18" angle="-10.48200971762189"/>
        <move id="19" angle="-10.48200971762189"/>
        <move id="20" angle="26.404129802924018"/>
        <move id="21" angle="26.404129802924018"/>
    </slot>
    <slot delta="0.10275710135548494">
        <move id="2" angle="-67.21770760596186"/>
        <move id="3" angle="-67.21770760596186"/>
        <move id="4" angle="44.94729640486821"/>
        <move id="5" angle="44.94729640486821"/>
        <move id="6" angle="57.81613186486315"/>
        <move id="7" angle="57.81613186486315"/>
        <move id="8" angle="-23.88776878141206"/>
        <move id="9" angle="-23.88776878141206"/>
        <move id="10" angle="-9.772470272054786"/>
        <move id="11" angle="-9.772470272054786"/>
        <move id="12" angle="-10.869465287620523"/>
        <move id="13" angle="-10.869465287620523"/>
        <move id="14" angle="-16.43097700961018"/>
        <move id="15" angle="-16.43097700961018"/>
        <move id="16" angle="43.590035275285985"/>
        <move id="17" angle="43.590035275285985"/>
        <move id="18" angle="41.26136938408692"/>
        <move id="19" angle="41.26136938408692"/>
        <move id="20" angle="84.49278386630554"/>
        <move id="21" angle="84.49278386630554"/>
    </slot>
    <slot delta="0.1619570261440229">
        <move id="2" angle="-88.30359637547713"/>
        <move id="3" angle="-88.30359637547713"/>
        <move id="4" angle="44.99596307622194"/>
        <move id="5" angle="44.99596307622194"/>
        <move id="6" angle="84.78645576001534"/>
        <move id="7" angle="84.78645576001534"/>
        <move id="8" angle="-129.83850837955345"/>
        <move id="9" angle="-129.83850837955345"/>
        <move id="10" angle="8.23184596558183"/>
        <move id="11" angle="8.23184596558183"/>
        <move id="12" angle="2.7580017441291282"/>
        <move id="13" angle="2.7580017441291282"/>
        <move id="14" angle="73.14833278653704"/>
        <move id="15" angle="73.14833278653704"/>
        <move id="16" angle="4.912707448173743"/>
        <move id="17" angle="4.912707448173743"/>
        <move id="18" angle="5.937149918468542"/>
        <move id="19" angle="5.937149918468542"/>
        <move id="20" angle="6.138419835172147"/>
        <move id="21" angle="6.138419835172147"/>
    </slot>
    <slot delta="0.06170607906758363">
        <move id="2" angle="-72.45587320934489"/>
        <move id="3" angle="-72.45587320934489"/>
        <move id="4" angle="41.19281837306047"/>
        <move id="5" angle="41.19281837306047"/>
        <move id="6" angle="36.90377545820529"/>
        <move id="7" angle="36.90377545820529"/>
        <move id="8" angle="-78.57933048764916"/>
        <move id="9" angle="-78.57933048764916"/>
        <move id="10" angle="-26.701785440408248"/>
        <move id="11" angle="-26.701785440408248"/>
        <move id="12" angle="-43.60091191311079"/>
        <move id="13" angle="-43.60091191311079"/>
        <move id="14" angle="119.97593572416899"/>
        <move id="15" angle="119.97593572416899"/>
        <move id="16" angle="58.75727310563181"/>
        <move id="17" angle="58.75727310563181"/>
        <move id="18" angle="-109.30399548076278"/>
        <move id="19" angle="-109.30399548076278"/>
        <move id="20" angle="16.097533516689193"/>
        <move id="21" angle="16.097533516689193"/>
    </slot>
    <slot delta="0.17207147103392445">
        <move id="2" angle="-30.20277571703722"/>
        <move id="3" angle="-30.20277571703722"/>
        <move id="4" angle="11.161798879601267"/>
        <move id="5" angle="11.161798879601267"/>
        <move id="6" angle="14.167823824676436"/>
        <move id="7" angle="14.167823824676436"/>
        <move id="8" angle="-22.0270336286689"/>
        <move id="9" angle="-22.0270336286689"/>
        <move id="10" angle="-1.3434386588611922"/>
        <move id="11" angle="-1.3434386588611922"/>
        <move id="12" angle="-40.48549732034319"/>
        <move id="13" angle="-40.48549732034319"/>
        <move id="14" angle="8.92793287378764"/>
        <move id="15" angle="8.92793287378764"/>
        <move id="16" angle="55.655722056789266"/>
        <move id="17" angle="55.655722056789266"/>
        <move id="18" angle="-1.955301184834262"/>
        <move id="19" angle="-1.955301184834262"/>
        <move id="20" angle="77.17733241976909"/>
        <move id="21" angle="77.17733241976909"/>
    </slot>
</behavior>
