<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="321.36578412295785" sim.kd_legs="8.935662385897928" sim.kp_rest="239.0443334356426" sim.kd_rest="5.474854472667433" behaviour.profile="sinusoidal">
    <slot delta="0.06519181916999536">
        <move id="laj1" angle="69.55084030078206"/>
        <move id="laj2" angle="-62.29778726949991"/>
        <move id="laj3" angle="41.630038726265795"/>
        <move id="laj4" angle="-2.9844560585036177"/>
        <move id="raj1" angle="69.55084030078206"/>
        <move id="raj2" angle="62.29778726949991"/>
        <move id="raj3" angle="41.630038726265795"/>
        <move id="raj4" angle="2.9844560585036177"/>
        <move id="llj1" angle="-92.80652139731464"/>
        <move id="llj2" angle="-10.74511780469947"/>
        <move id="llj3" angle="44.82690379654362"/>
        <move id="llj4" angle="12.377446596658961"/>
        <move id="llj5" angle="-6.760631172502222"/>
        <move id="llj6" angle="-18.615901730977225"/>
        <move id="rlj1" angle="-92.80652139731464"/>
        <move id="rlj2" angle="10.74511780469947"/>
        <move id="rlj3" angle="-44.82690379654362"/>
        <move id="rlj4" angle="12.377446596658961"/>
        <move id="rlj5" angle="-6.760631172502222"/>
        <move id="rlj6" angle="18.615901730977225"/>
    </slot>
    <slot delta="0.060056320639354864">
        <move id="laj1" angle="64.26029869253522"/>
        <move id="laj2" angle="-64.76465294343198"/>
        <move id="laj3" angle="-5.194622365993887"/>
        <move id="laj4" angle="-22.26832644024122"/>
        <move id="raj1" angle="64.26029869253522"/>
        <move id="raj2" angle="64.76465294343198"/>
        <move id="raj3" angle="-5.194622365993887"/>
        <move id="raj4" angle="22.26832644024122"/>
        <move id="llj1" angle="-90.47731840159884"/>
        <move id="llj2" angle="11.348793090326787"/>
        <move id="llj3" angle="44.8918970508538"/>
        <move id="llj4" angle="0.16111697133371194"/>
        <move id="llj5" angle="9.108261446748351"/>
        <move id="llj6" angle="-9.925569184600494"/>
        <move id="rlj1" angle="-90.47731840159884"/>
        <move id="rlj2" angle="-11.348793090326787"/>
        <move id="rlj3" angle="-44.8918970508538"/>
        <move id="rlj4" angle="0.16111697133371194"/>
        <move id="rlj5" angle="9.108261446748351"/>
        <move id="rlj6" angle="9.925569184600494"/>
    </slot>
    <slot delta="0.06040923962365314">
        <move id="laj1" angle="40.3727355130158"/>
        <move id="laj2" angle="-79.5491133225189"/>
        <move id="laj3" angle="-28.424036630754156"/>
        <move id="laj4" angle="-22.94905891215188"/>
        <move id="raj1" angle="40.3727355130158"/>
        <move id="raj2" angle="79.5491133225189"/>
        <move id="raj3" angle="-28.424036630754156"/>
        <move id="raj4" angle="22.94905891215188"/>
        <move id="llj1" angle="-87.94312705948668"/>
        <move id="llj2" angle="27.219955714179967"/>
        <move id="llj3" angle="-34.113629460553874"/>
        <move id="llj4" angle="120.98265791891433"/>
        <move id="llj5" angle="-28.07108404525218"/>
        <move id="llj6" angle="0.5883231264778495"/>
        <move id="rlj1" angle="-87.94312705948668"/>
        <move id="rlj2" angle="-27.219955714179967"/>
        <move id="rlj3" angle="34.113629460553874"/>
        <move id="rlj4" angle="120.98265791891433"/>
        <move id="rlj5" angle="-28.07108404525218"/>
        <move id="rlj6" angle="-0.5883231264778495"/>
    </slot>
    <slot delta="0.06788772149090685">
        <move id="laj1" angle="69.14809832322373"/>
        <move id="laj2" angle="-99.36200944933735"/>
        <move id="laj3" angle="-23.584577464488362"/>
        <move id="laj4" angle="-2.097081177702343"/>
        <move id="raj1" angle="69.14809832322373"/>
        <move id="raj2" angle="99.36200944933735"/>
        <move id="raj3" angle="-23.584577464488362"/>
        <move id="raj4" angle="2.097081177702343"/>
        <move id="llj1" angle="-8.963141413028453"/>
        <move id="llj2" angle="-1.0182697078325038"/>
        <move id="llj3" angle="-1.6111679738637008"/>
        <move id="llj4" angle="81.339129868323"/>
        <move id="llj5" angle="2.6875345520886498"/>
        <move id="llj6" angle="-14.268696605379214"/>
        <move id="rlj1" angle="-8.963141413028453"/>
        <move id="rlj2" angle="1.0182697078325038"/>
        <move id="rlj3" angle="1.6111679738637008"/>
        <move id="rlj4" angle="81.339129868323"/>
        <move id="rlj5" angle="2.6875345520886498"/>
        <move id="rlj6" angle="14.268696605379214"/>
    </slot>
    <slot delta="0.1381865448654635">
        <move id="laj1" angle="64.24872267397652"/>
        <move id="laj2" angle="-80.93981029338148"/>
        <move id="laj3" angle="41.272862399390206"/>
        <move id="laj4" angle="-0.15640976263176043"/>
        <move id="raj1" angle="64.24872267397652"/>
        <move id="raj2" angle="80.93981029338148"/>
        <move id="raj3" angle="41.272862399390206"/>
        <move id="raj4" angle="0.15640976263176043"/>
        <move id="llj1" angle="-21.10576110823328"/>
        <move id="llj2" angle="11.341171780424826"/>
        <move id="llj3" angle="30.464895130655492"/>
        <move id="llj4" angle="133.94107990741998"/>
        <move id="llj5" angle="-43.79973260510004"/>
        <move id="llj6" angle="16.0295982462739"/>
        <move id="rlj1" angle="-21.10576110823328"/>
        <move id="rlj2" angle="-11.341171780424826"/>
        <move id="rlj3" angle="-30.464895130655492"/>
        <move id="rlj4" angle="133.94107990741998"/>
        <move id="rlj5" angle="-43.79973260510004"/>
        <move id="rlj6" angle="-16.0295982462739"/>
    </slot>
    <slot delta="0.06647321091185754">
        <move id="laj1" angle="-130.33406989961188"/>
        <move id="laj2" angle="-58.359883489002534"/>
        <move id="laj3" angle="-11.808247132582864"/>
        <move id="laj4" angle="-28.442340429260305"/>
        <move id="raj1" angle="-130.33406989961188"/>
        <move id="raj2" angle="58.359883489002534"/>
        <move id="raj3" angle="-11.808247132582864"/>
        <move id="raj4" angle="28.442340429260305"/>
        <move id="llj1" angle="-97.53093268084054"/>
        <move id="llj2" angle="3.9357563289131576"/>
        <move id="llj3" angle="-18.393459902366804"/>
        <move id="llj4" angle="134.01820371684778"/>
        <move id="llj5" angle="-49.5610421211374"/>
        <move id="llj6" angle="-20.09024145030703"/>
        <move id="rlj1" angle="-97.53093268084054"/>
        <move id="rlj2" angle="-3.9357563289131576"/>
        <move id="rlj3" angle="18.393459902366804"/>
        <move id="rlj4" angle="134.01820371684778"/>
        <move id="rlj5" angle="-49.5610421211374"/>
        <move id="rlj6" angle="20.09024145030703"/>
    </slot>
    <slot delta="0.06607660376157407">
        <move id="laj1" angle="-79.1203781254953"/>
        <move id="laj2" angle="-81.05148446159383"/>
        <move id="laj3" angle="-9.932419329694717"/>
        <move id="laj4" angle="-19.420016106328156"/>
        <move id="raj1" angle="-79.1203781254953"/>
        <move id="raj2" angle="81.05148446159383"/>
        <move id="raj3" angle="-9.932419329694717"/>
        <move id="raj4" angle="19.420016106328156"/>
        <move id="llj1" angle="-100.91586478393812"/>
        <move id="llj2" angle="14.785371288995915"/>
        <move id="llj3" angle="16.694426226032363"/>
        <move id="llj4" angle="103.7987817265625"/>
        <move id="llj5" angle="-37.99800276646919"/>
        <move id="llj6" angle="-10.512017312020864"/>
        <move id="rlj1" angle="-100.91586478393812"/>
        <move id="rlj2" angle="-14.785371288995915"/>
        <move id="rlj3" angle="-16.694426226032363"/>
        <move id="rlj4" angle="103.7987817265625"/>
        <move id="rlj5" angle="-37.99800276646919"/>
        <move id="rlj6" angle="10.512017312020864"/>
    </slot>
    <slot delta="0.20630896401131002">
        <move id="laj1" angle="3.4258253045327365"/>
        <move id="laj2" angle="-55.25515371805294"/>
        <move id="laj3" angle="33.92781383242975"/>
        <move id="laj4" angle="-5.904206510600872"/>
        <move id="raj1" angle="3.4258253045327365"/>
        <move id="raj2" angle="55.25515371805294"/>
        <move id="raj3" angle="33.92781383242975"/>
        <move id="raj4" angle="5.904206510600872"/>
        <move id="llj1" angle="-13.587053506487393"/>
        <move id="llj2" angle="7.5141246089703735"/>
        <move id="llj3" angle="9.073611227434903"/>
        <move id="llj4" angle="28.23277975573361"/>
        <move id="llj5" angle="-18.483063291598267"/>
        <move id="llj6" angle="1.2088013019432857"/>
        <move id="rlj1" angle="-13.587053506487393"/>
        <move id="rlj2" angle="-7.5141246089703735"/>
        <move id="rlj3" angle="-9.073611227434903"/>
        <move id="rlj4" angle="28.23277975573361"/>
        <move id="rlj5" angle="-18.483063291598267"/>
        <move id="rlj6" angle="-1.2088013019432857"/>
    </slot>
</behavior>
