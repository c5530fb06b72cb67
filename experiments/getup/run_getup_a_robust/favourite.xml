<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.49841858510581266">
        <move id="lleg1" angle="-13.688365125458429"/>
        <move id="rleg1" angle="-13.688365125458429"/>
        <move id="lleg2" angle="9.798287057675136"/>
        <move id="rleg2" angle="-9.798287057675136"/>
        <move id="lleg3" angle="61.34791044388822"/>
        <move id="rleg3" angle="61.34791044388822"/>
        <move id="lleg4" angle="-6.276973386428146"/>
        <move id="rleg4" angle="-6.276973386428146"/>
        <move id="lleg5" angle="74.36252407981306"/>
        <move id="rleg5" angle="74.36252407981306"/>
        <move id="lleg6" angle="-29.211808207101328"/>
        <move id="rleg6" angle="29.211808207101328"/>
        <move id="larm1" angle="45.69523301308649"/>
        <move id="rarm1" angle="45.69523301308649"/>
        <move id="larm2" angle="88.23440501353642"/>
        <move id="rarm2" angle="-88.23440501353642"/>
        <move id="larm3" angle="10.48200971762189"/>
        <move id="rarm3" angle="-10.48200971762189"/>
        <move id="larm4" angle="-26.404129802924018"/>
        <move id="rarm4" angle="26.404129802924018"/>
    </slot>
    <slot delta="0.10275710135548494">
        <move id="lleg1" angle="-67.21770760596186"/>
        <move id="rleg1" angle="-67.21770760596186"/>
        <move id="lleg2" angle="44.94729640486821"/>
        <move id="rleg2" angle="-44.94729640486821"/>
        <move id="lleg3" angle="57.81613186486315"/>
        <move id="rleg3" angle="57.81613186486315"/>
        <move id="lleg4" angle="-23.88776878141206"/>
        <move id="rleg4" angle="-23.88776878141206"/>
        <move id="lleg5" angle="-9.772470272054786"/>
        <move id="rleg5" angle="-9.772470272054786"/>
        <move id="lleg6" angle="-10.869465287620523"/>
        <move id="rleg6" angle="10.869465287620523"/>
        <move id="larm1" angle="-16.43097700961018"/>
        <move id="rarm1" angle="-16.43097700961018"/>
        <move id="larm2" angle="43.590035275285985"/>
        <move id="rarm2" angle="-43.590035275285985"/>
        <move id="larm3" angle="-41.26136938408692"/>
        <move id="rarm3" angle="41.26136938408692"/>
        <move id="larm4" angle="-84.49278386630554"/>
        <move id="rarm4" angle="84.49278386630554"/>
    </slot>
    <slot delta="0.1619570261440229">
        <move id="lleg1" angle="-88.30359637547713"/>
        <move id="rleg1" angle="-88.30359637547713"/>
        <move id="lleg2" angle="44.99596307622194"/>
        <move id="rleg2" angle="-44.99596307622194"/>
        <move id="lleg3" angle="84.78645576001534"/>
        <move id="rleg3" angle="84.78645576001534"/>
        <move id="lleg4" angle="-129.83850837955345"/>
        <move id="rleg4" angle="-129.83850837955345"/>
        <move id="lleg5" angle="8.23184596558183"/>
        <move id="rleg5" angle="8.23184596558183"/>
        <move id="lleg6" angle="2.7580017441291282"/>
        <move id="rleg6" angle="-2.7580017441291282"/>
        <move id="larm1" angle="73.14833278653704"/>
        <move id="rarm1" angle="73.14833278653704"/>
        <move id="larm2" angle="4.912707448173743"/>
        <move id="rarm2" angle="-4.912707448173743"/>
        <move id="larm3" angle="-5.937149918468542"/>
        <move id="rarm3" angle="5.937149918468542"/>
        <move id="larm4" angle="-6.138419835172147"/>
        <move id="rarm4" angle="6.138419835172147"/>
    </slot>
    <slot delta="0.06170607906758363">
        <move id="lleg1" angle="-72.45587320934489"/>
        <move id="rleg1" angle="-72.45587320934489"/>
        <move id="lleg2" angle="41.19281837306047"/>
        <move id="rleg2" angle="-41.19281837306047"/>
        <move id="lleg3" angle="36.90377545820529"/>
        <move id="rleg3" angle="36.90377545820529"/>
        <move id="lleg4" angle="-78.57933048764916"/>
        <move id="rleg4" angle="-78.57933048764916"/>
        <move id="lleg5" angle="-26.701785440408248"/>
        <move id="rleg5" angle="-26.701785440408248"/>
        <move id="lleg6" angle="-43.60091191311079"/>
        <move id="rleg6" angle="43.60091191311079"/>
        <move id="larm1" angle="119.97593572416899"/>
        <move id="rarm1" angle="119.97593572416899"/>
        <move id="larm2" angle="58.75727310563181"/>
        <move id="rarm2" angle="-58.75727310563181"/>
        <move id="larm3" angle="109.30399548076278"/>
        <move id="rarm3" angle="-109.30399548076278"/>
        <move id="larm4" angle="-16.097533516689193"/>
        <move id="rarm4" angle="16.097533516689193"/>
    </slot>
    <slot delta="0.17207147103392445">
        <move id="lleg1" angle="-30.20277571703722"/>
        <move id="rleg1" angle="-30.20277571703722"/>
        <move id="lleg2" angle="11.161798879601267"/>
        <move id="rleg2" angle="-11.161798879601267"/>
        <move id="lleg3" angle="14.167823824676436"/>
        <move id="rleg3" angle="14.167823824676436"/>
        <move id="lleg4" angle="-22.0270336286689"/>
        <move id="rleg4" angle="-22.0270336286689"/>
        <move id="lleg5" angle="-1.3434386588611922"/>
        <move id="rleg5" angle="-1.3434386588611922"/>
        <move id="lleg6" angle="-40.48549732034319"/>
        <move id="rleg6" angle="40.48549732034319"/>
        <move id="larm1" angle="8.92793287378764"/>
        <move id="rarm1" angle="8.92793287378764"/>
        <move id="larm2" angle="55.655722056789266"/>
        <move id="rarm2" angle="-55.655722056789266"/>
        <move id="larm3" angle="1.955301184834262"/>
        <move id="rarm3" angle="-1.955301184834262"/>
        <move id="larm4" angle="-77.17733241976909"/>
        <move id="rarm4" angle="77.17733241976909"/>
    </slot>
</behavior>
