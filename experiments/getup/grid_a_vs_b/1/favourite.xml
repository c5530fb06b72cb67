<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.40200454684106723">
        <move id="lleg1" angle="-31.355480561621967"/>
        <move id="rleg1" angle="-31.355480561621967"/>
        <move id="lleg2" angle="3.1732001587357033"/>
        <move id="rleg2" angle="-3.1732001587357033"/>
        <move id="lleg3" angle="71.84506599458237"/>
        <move id="rleg3" angle="71.84506599458237"/>
        <move id="lleg4" angle="0.9704031983469861"/>
        <move id="rleg4" angle="0.9704031983469861"/>
        <move id="lleg5" angle="41.54158608736057"/>
        <move id="rleg5" angle="41.54158608736057"/>
        <move id="lleg6" angle="4.643458989596311"/>
        <move id="rleg6" angle="-4.643458989596311"/>
        <move id="larm1" angle="88.76714241216247"/>
        <move id="rarm1" angle="88.76714241216247"/>
        <move id="larm2" angle="89.97035669263168"/>
        <move id="rarm2" angle="-89.97035669263168"/>
        <move id="larm3" angle="-105.89387344942091"/>
        <move id="rarm3" angle="105.89387344942091"/>
        <move id="larm4" angle="-5.347272446230022"/>
        <move id="rarm4" angle="5.347272446230022"/>
    </slot>
    <slot delta="0.3677706192524816">
        <move id="lleg1" angle="-88.84183308263387"/>
        <move id="rleg1" angle="-88.84183308263387"/>
        <move id="lleg2" angle="-24.392381341254616"/>
        <move id="rleg2" angle="24.392381341254616"/>
        <move id="lleg3" angle="94.97839890075889"/>
        <move id="rleg3" angle="94.97839890075889"/>
        <move id="lleg4" angle="-71.3335859906893"/>
        <move id="rleg4" angle="-71.3335859906893"/>
        <move id="lleg5" angle="-35.925491193704836"/>
        <move id="rleg5" angle="-35.925491193704836"/>
        <move id="lleg6" angle="5.884790367950252"/>
        <move id="rleg6" angle="-5.884790367950252"/>
        <move id="larm1" angle="24.72394412486649"/>
        <move id="rarm1" angle="24.72394412486649"/>
        <move id="larm2" angle="42.09543646678689"/>
        <move id="rarm2" angle="-42.09543646678689"/>
        <move id="larm3" angle="86.81179760862001"/>
        <move id="rarm3" angle="-86.81179760862001"/>
        <move id="larm4" angle="-89.99290529940781"/>
        <move id="rarm4" angle="89.99290529940781"/>
    </slot>
    <slot delta="0.22384712793480374">
        <move id="lleg1" angle="-82.18291472156555"/>
        <move id="rleg1" angle="-82.18291472156555"/>
        <move id="lleg2" angle="40.34919256598634"/>
        <move id="rleg2" angle="-40.34919256598634"/>
        <move id="lleg3" angle="-23.346226194828894"/>
        <move id="rleg3" angle="-23.346226194828894"/>
        <move id="lleg4" angle="-78.81335673807702"/>
        <move id="rleg4" angle="-78.81335673807702"/>
        <move id="lleg5" angle="34.60084651607528"/>
        <move id="rleg5" angle="34.60084651607528"/>
        <move id="lleg6" angle="15.232178494109768"/>
        <move id="rleg6" angle="-15.232178494109768"/>
        <move id="larm1" angle="9.165923517324117"/>
        <move id="rarm1" angle="9.165923517324117"/>
        <move id="larm2" angle="-0.4409123535347055"/>
        <move id="rarm2" angle="0.4409123535347055"/>
        <move id="larm3" angle="-86.96695322642717"/>
        <move id="rarm3" angle="86.96695322642717"/>
        <move id="larm4" angle="-8.307306534923086"/>
        <move id="rarm4" angle="8.307306534923086"/>
    </slot>
    <slot delta="0.06188959267640298">
        <move id="lleg1" angle="0.6215307263882579"/>
        <move id="rleg1" angle="0.6215307263882579"/>
        <move id="lleg2" angle="43.88896623210488"/>
        <move id="rleg2" angle="-43.88896623210488"/>
        <move id="lleg3" angle="-12.50179383372323"/>
        <move id="rleg3" angle="-12.50179383372323"/>
        <move id="lleg4" angle="-17.138697001762395"/>
        <move id="rleg4" angle="-17.138697001762395"/>
        <move id="lleg5" angle="45.818723659916884"/>
        <move id="rleg5" angle="45.818723659916884"/>
        <move id="lleg6" angle="23.45606824221693"/>
        <move id="rleg6" angle="-23.45606824221693"/>
        <move id="larm1" angle="-69.36161679803823"/>
        <move id="rarm1" angle="-69.36161679803823"/>
        <move id="larm2" angle="15.100407428627502"/>
        <move id="rarm2" angle="-15.100407428627502"/>
        <move id="larm3" angle="-69.83978806798471"/>
        <move id="rarm3" angle="69.83978806798471"/>
        <move id="larm4" angle="-8.293195352284854"/>
        <move id="rarm4" angle="8.293195352284854"/>
    </slot>
    <slot delta="0.11276230833885428">
        <move id="lleg1" angle="-7.096294992152124"/>
        <move id="rleg1" angle="-7.096294992152124"/>
        <move id="lleg2" angle="41.18599932428265"/>
        <move id="rleg2" angle="-41.18599932428265"/>
        <move id="lleg3" angle="15.751290736056319"/>
        <move id="rleg3" angle="15.751290736056319"/>
        <move id="lleg4" angle="-47.972096019208465"/>
        <move id="rleg4" angle="-47.972096019208465"/>
        <move id="lleg5" angle="-43.23338137331519"/>
        <move id="rleg5" angle="-43.23338137331519"/>
        <move id="lleg6" angle="-31.62853659467101"/>
        <move id="rleg6" angle="31.62853659467101"/>
        <move id="larm1" angle="109.81101805674037"/>
        <move id="rarm1" angle="109.81101805674037"/>
        <move id="larm2" angle="3.23326673040782"/>
        <move id="rarm2" angle="-3.23326673040782"/>
        <move id="larm3" angle="-58.24191019262112"/>
        <move id="rarm3" angle="58.24191019262112"/>
        <move id="larm4" angle="-6.049610177504746"/>
        <move id="rarm4" angle="6.049610177504746"/>
    </slot>
</behavior>
