<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.40200454684106723">
        <move id="2" angle="-31.355480561621967"/>
        <move id="3" angle="-31.355480561621967"/>
        <move id="4" angle="3.1732001587357033"/>
        <move id="5" angle="3.1732001587357033"/>
        <move id="6" angle="71.84506599458237"/>
        <move id="7" angle="71.84506599458237"/>
        <move id="8" angle="0.9704031983469861"/>
        <move id="9" angle="0.9704031983469861"/>
        <move id="10" angle="41.54158608736057"/>
        <move id="11" angle="41.54158608736057"/>
        <move id="12" angle="4.643458989596311"/>
        <move id="13" angle="4.643458989596311"/>
        <move id="14" angle="88.76714241216247"/>
        <move id="15" angle="88.76714241216247"/>
        <move id="16" angle="89.97035669263168"/>
        <move id="17" angle="89.97035669263168"/>
        <move id="18" angle="105.89387344942091"/>
        <move id="19" angle="105.89387344942091"/>
        <move id="20" angle="5.347272446230022"/>
        <move id="21" angle="5.347272446230022"/>
    </slot>
    <slot delta="0.3677706192524816">
        <move id="2" angle="-88.84183308263387"/>
        <move id="3" angle="-88.84183308263387"/>
        <move id="4" angle="-24.392381341254616"/>
        <move id="5" angle="-24.392381341254616"/>
        <move id="6" angle="94.97839890075889"/>
        <move id="7" angle="94.97839890075889"/>
        <move id="8" angle="-71.3335859906893"/>
        <move id="9" angle="-71.3335859906893"/>
        <move id="10" angle="-35.925491193704836"/>
        <move id="11" angle="-35.925491193704836"/>
        <move id="12" angle="5.884790367950252"/>
        <move id="13" angle="5.884790367950252"/>
        <move id="14" angle="24.72394412486649"/>
        <move id="15" angle="24.72394412486649"/>
        <move id="16" angle="42.09543646678689"/>
        <move id="17" angle="42.09543646678689"/>
        <move id="18" angle="-86.81179760862001"/>
        <move id="19" angle="-86.81179760862001"/>
        <move id="20" angle="89.99290529940781"/>
        <move id="21" angle="89.99290529940781"/>
    </slot>
    <slot delta="0.22384712793480374">
        <move id="2" angle="-82.18291472156555"/>
        <move id="3" angle="-82.18291472156555"/>
        <move id="4" angle="40.34919256598634"/>
        <move id="5" angle="40.34919256598634"/>
        <move id="6" angle="-23.346226194828894"/>
        <move id="7" angle="-23.346226194828894"/>
        <move id="8" angle="-78.81335673807702"/>
        <move id="9" angle="-78.81335673807702"/>
        <move id="10" angle="34.60084651607528"/>
        <move id="11" angle="34.60084651607528"/>
        <move id="12" angle="15.232178494109768"/>
        <move id="13" angle="15.232178494109768"/>
        <move id="14" angle="9.165923517324117"/>
        <move id="15" angle="9.165923517324117"/>
        <move id="16" angle="-0.4409123535347055"/>
        <move id="17" angle="-0.4409123535347055"/>
        <move id="18" angle="86.96695322642717"/>
        <move id="19" angle="86.96695322642717"/>
        <move id="20" angle="8.307306534923086"/>
        <move id="21" angle="8.307306534923086"/>
    </slot>
    <slot delta="0.06188959267640298">
        <move id="2" angle="0.6215307263882579"/>
        <move id="3" angle="0.6215307263882579"/>
        <move id="4" angle="43.88896623210488"/>
        <move id="5" angle="43.88896623210488"/>
        <move id="6" angle="-12.50179383372323"/>
        <move id="7" angle="-12.50179383372323"/>
        <move id="8" angle="-17.138697001762395"/>
        <move id="9" angle="-17.138697001762395"/>
        <move id="10" angle="45.818723659916884"/>
        <move id="11" angle="45.818723659916884"/>
        <move id="12" angle="23.45606824221693"/>
        <move id="13" angle="23.45606824221693"/>
        <move id="14" angle="-69.36161679803823"/>
        <move id="15" angle="-69.36161679803823"/>
        <move id="16" angle="15.100407428627502"/>
        <move id="17" angle="15.100407428627502"/>
        <move id="18" angle="69.83978806798471"/>
        <move id="19" angle="69.83978806798471"/>
        <move id="20" angle="8.293195352284854"/>
        <move id="21" angle="8.293195352284854"/>
    </slot>
    <slot delta="0.11276230833885428">
        <move id="2" angle="-7.096294992152124"/>
        <move id="3" angle="-7.096294992152124"/>
        <move id="4" angle="41.18599932428265"/>
        <move id="5" angle="41.18599932428265"/>
        <move id="6" angle="15.751290736056319"/>
        <move id="7" angle="15.751290736056319"/>
        <move id="8" angle="-47.972096019208465"/>
        <move id="9" angle="-47.972096019208465"/>
        <move id="10" angle="-43.23338137331519"/>
        <move id="11" angle="-43.23338137331519"/>
        <move id="12" angle="-31.62853659467101"/>
        <move id="13" angle="-31.62853659467101"/>
        <move id="14" angle="109.81101805674037"/>
        <move id="15" angle="109.81101805674037"/>
        <move id="16" angle="3.23326673040782"/>
        <move id="17" angle="3.23326673040782"/>
        <move id="18" angle="58.24191019262112"/>
        <move id="19" angle="58.24191019262112"/>
        <move id="20" angle="6.049610177504746"/>
        <move id="21" angle="6.049610177504746"/>
    </slot>
</behavior>
