<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.14928910381058724">
        <move id="lleg1" angle="-12.154283427497532"/>
        <move id="rleg1" angle="-12.154283427497532"/>
        <move id="lleg2" angle="36.52689527307908"/>
        <move id="rleg2" angle="-36.52689527307908"/>
        <move id="lleg3" angle="7.208087158666434"/>
        <move id="rleg3" angle="7.208087158666434"/>
        <move id="lleg4" angle="-30.195076736716697"/>
        <move id="rleg4" angle="-30.195076736716697"/>
        <move id="lleg5" angle="-24.45034015298894"/>
        <move id="rleg5" angle="-24.45034015298894"/>
        <move id="lleg6" angle="-33.10618406307825"/>
        <move id="rleg6" angle="33.10618406307825"/>
        <move id="larm1" angle="-106.15689934388683"/>
        <move id="rarm1" angle="-106.15689934388683"/>
        <move id="larm2" angle="87.0838152869739"/>
        <move id="rarm2" angle="-87.0838152869739"/>
        <move id="larm3" angle="-19.571328888842686"/>
        <move id="rarm3" angle="19.571328888842686"/>
        <move id="larm4" angle="-31.360568540430187"/>
        <move id="rarm4" angle="31.360568540430187"/>
    </slot>
    <slot delta="0.06175749409543769">
        <move id="lleg1" angle="-61.68501928771306"/>
        <move id="rleg1" angle="-61.68501928771306"/>
        <move id="lleg2" angle="32.01414049991955"/>
        <move id="rleg2" angle="-32.01414049991955"/>
        <move id="lleg3" angle="94.68527253295159"/>
        <move id="rleg3" angle="94.68527253295159"/>
        <move id="lleg4" angle="-43.24212039121645"/>
        <move id="rleg4" angle="-43.24212039121645"/>
        <move id="lleg5" angle="62.430498785847455"/>
        <move id="rleg5" angle="62.430498785847455"/>
        <move id="lleg6" angle="-15.819662088853867"/>
        <move id="rleg6" angle="15.819662088853867"/>
        <move id="larm1" angle="44.65987508599903"/>
        <move id="rarm1" angle="44.65987508599903"/>
        <move id="larm2" angle="92.49119990368355"/>
        <move id="rarm2" angle="-92.49119990368355"/>
        <move id="larm3" angle="51.62857112340275"/>
        <move id="rarm3" angle="-51.62857112340275"/>
        <move id="larm4" angle="-44.24241362587789"/>
        <move id="rarm4" angle="44.24241362587789"/>
    </slot>
    <slot delta="0.0769556803504347">
        <move id="lleg1" angle="-48.31800214924565"/>
        <move id="rleg1" angle="-48.31800214924565"/>
        <move id="lleg2" angle="43.42225643713625"/>
        <move id="rleg2" angle="-43.42225643713625"/>
        <move id="lleg3" angle="34.97597263342979"/>
        <move id="rleg3" angle="34.97597263342979"/>
        <move id="lleg4" angle="-77.26005742629648"/>
        <move id="rleg4" angle="-77.26005742629648"/>
        <move id="lleg5" angle="69.29600037386714"/>
        <move id="rleg5" angle="69.29600037386714"/>
        <move id="lleg6" angle="7.2036522966803105"/>
        <move id="rleg6" angle="-7.2036522966803105"/>
        <move id="larm1" angle="-20.569039229202925"/>
        <move id="rarm1" angle="-20.569039229202925"/>
        <move id="larm2" angle="30.168602656341143"/>
        <move id="rarm2" angle="-30.168602656341143"/>
        <move id="larm3" angle="-79.72817272622291"/>
        <move id="rarm3" angle="79.72817272622291"/>
        <move id="larm4" angle="-80.96145715945919"/>
        <move id="rarm4" angle="80.96145715945919"/>
    </slot>
    <slot delta="0.3179728665403234">
        <move id="lleg1" angle="-52.97361352672225"/>
        <move id="rleg1" angle="-52.97361352672225"/>
        <move id="lleg2" angle="-23.22494735310643"/>
        <move id="rleg2" angle="23.22494735310643"/>
        <move id="lleg3" angle="91.12109929287996"/>
        <move id="rleg3" angle="91.12109929287996"/>
        <move id="lleg4" angle="-9.478787695466341"/>
        <move id="rleg4" angle="-9.478787695466341"/>
        <move id="lleg5" angle="-11.740595632755003"/>
        <move id="rleg5" angle="-11.740595632755003"/>
        <move id="lleg6" angle="-29.80301788492184"/>
        <move id="rleg6" angle="29.80301788492184"/>
        <move id="larm1" angle="62.53271723068082"/>
        <move id="rarm1" angle="62.53271723068082"/>
        <move id="larm2" angle="71.99165563388549"/>
        <move id="rarm2" angle="-71.99165563388549"/>
        <move id="larm3" angle="-6.56468820893096"/>
        <move id="rarm3" angle="6.56468820893096"/>
        <move id="larm4" angle="-2.6246590781181"/>
        <move id="rarm4" angle="2.6246590781181"/>
    </slot>
    <slot delta="0.12991851528735057">
        <move id="lleg1" angle="-53.814492095255375"/>
        <move id="rleg1" angle="-53.814492095255375"/>
        <move id="lleg2" angle="43.484912582286114"/>
        <move id="rleg2" angle="-43.484912582286114"/>
        <move id="lleg3" angle="59.36605187305732"/>
        <move id="rleg3" angle="59.36605187305732"/>
        <move id="lleg4" angle="-126.68206908502306"/>
        <move id="rleg4" angle="-126.68206908502306"/>
        <move id="lleg5" angle="0.599349165072379"/>
        <move id="rleg5" angle="0.599349165072379"/>
        <move id="lleg6" angle="-36.206419481829414"/>
        <move id="rleg6" angle="36.206419481829414"/>
        <move id="larm1" angle="-88.94309298661695"/>
        <move id="rarm1" angle="-88.94309298661695"/>
        <move id="larm2" angle="89.16010163478911"/>
        <move id="rarm2" angle="-89.16010163478911"/>
        <move id="larm3" angle="-51.230566333338054"/>
        <move id="rarm3" angle="51.230566333338054"/>
        <move id="larm4" angle="-2.4411099073702367"/>
        <move id="rarm4" angle="2.4411099073702367"/>
    </slot>
</behavior>
