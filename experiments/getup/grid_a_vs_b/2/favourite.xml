<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4981361013451884">
        <move id="lleg1" angle="-35.01486107696986"/>
        <move id="rleg1" angle="-35.01486107696986"/>
        <move id="lleg2" angle="-15.302074040453176"/>
        <move id="rleg2" angle="15.302074040453176"/>
        <move id="lleg3" angle="91.53837931612432"/>
        <move id="rleg3" angle="91.53837931612432"/>
        <move id="lleg4" angle="-6.132314650346146"/>
        <move id="rleg4" angle="-6.132314650346146"/>
        <move id="lleg5" angle="41.871252367594266"/>
        <move id="rleg5" angle="41.871252367594266"/>
        <move id="lleg6" angle="16.34656787968403"/>
        <move id="rleg6" angle="-16.34656787968403"/>
        <move id="larm1" angle="103.754729959731"/>
        <move id="rarm1" angle="103.754729959731"/>
        <move id="larm2" angle="-0.6458560969603124"/>
        <move id="rarm2" angle="0.6458560969603124"/>
        <move id="larm3" angle="73.43185049525512"/>
        <move id="rarm3" angle="-73.43185049525512"/>
        <move id="larm4" angle="-21.089832229903834"/>
        <move id="rarm4" angle="21.089832229903834"/>
    </slot>
    <slot delta="0.4869884084676988">
        <move id="lleg1" angle="-76.47596529288289"/>
        <move id="rleg1" angle="-76.47596529288289"/>
        <move id="lleg2" angle="-24.795177889290233"/>
        <move id="rleg2" angle="24.795177889290233"/>
        <move id="lleg3" angle="42.145669534458676"/>
        <move id="rleg3" angle="42.145669534458676"/>
        <move id="lleg4" angle="-30.908412885585847"/>
        <move id="rleg4" angle="-30.908412885585847"/>
        <move id="lleg5" angle="-44.76953735753089"/>
        <move id="rleg5" angle="-44.76953735753089"/>
        <move id="lleg6" angle="18.022031683657886"/>
        <move id="rleg6" angle="-18.022031683657886"/>
        <move id="larm1" angle="88.92366061661092"/>
        <move id="rarm1" angle="88.92366061661092"/>
        <move id="larm2" angle="48.74792283778358"/>
        <move id="rarm2" angle="-48.74792283778358"/>
        <move id="larm3" angle="67.35957257202374"/>
        <move id="rarm3" angle="-67.35957257202374"/>
        <move id="larm4" angle="-9.437959798596765"/>
        <move id="rarm4" angle="9.437959798596765"/>
    </slot>
    <slot delta="0.4749878916154272">
        <move id="lleg1" angle="-64.61282633510832"/>
        <move id="rleg1" angle="-64.61282633510832"/>
        <move id="lleg2" angle="-24.283593520858954"/>
        <move id="rleg2" angle="24.283593520858954"/>
        <move id="lleg3" angle="66.66174049034451"/>
        <move id="rleg3" angle="66.66174049034451"/>
        <move id="lleg4" angle="-69.59585900049552"/>
        <move id="rleg4" angle="-69.59585900049552"/>
        <move id="lleg5" angle="30.749088592873107"/>
        <move id="rleg5" angle="30.749088592873107"/>
        <move id="lleg6" angle="-44.32450628188217"/>
        <move id="rleg6" angle="44.32450628188217"/>
        <move id="larm1" angle="80.56358992999812"/>
        <move id="rarm1" angle="80.56358992999812"/>
        <move id="larm2" angle="79.71576224083519"/>
        <move id="rarm2" angle="-79.71576224083519"/>
        <move id="larm3" angle="60.102627482731734"/>
        <move id="rarm3" angle="-60.102627482731734"/>
        <move id="larm4" angle="-49.02121822533801"/>
        <move id="rarm4" angle="49.02121822533801"/>
    </slot>
    <slot delta="0.4307791705099852">
        <move id="lleg1" angle="-76.11236949097992"/>
        <move id="rleg1" angle="-76.11236949097992"/>
        <move id="lleg2" angle="-24.630549258810518"/>
        <move id="rleg2" angle="24.630549258810518"/>
        <move id="lleg3" angle="99.98126988753963"/>
        <move id="rleg3" angle="99.98126988753963"/>
        <move id="lleg4" angle="-83.05204382186342"/>
        <move id="rleg4" angle="-83.05204382186342"/>
        <move id="lleg5" angle="-29.255575123736342"/>
        <move id="rleg5" angle="-29.255575123736342"/>
        <move id="lleg6" angle="7.132910669351816"/>
        <move id="rleg6" angle="-7.132910669351816"/>
        <move id="larm1" angle="-16.289404848347203"/>
        <move id="rarm1" angle="-16.289404848347203"/>
        <move id="larm2" angle="86.18500027174123"/>
        <move id="rarm2" angle="-86.18500027174123"/>
        <move id="larm3" angle="115.76895663455902"/>
        <move id="rarm3" angle="-115.76895663455902"/>
        <move id="larm4" angle="-24.00235301055764"/>
        <move id="rarm4" angle="24.00235301055764"/>
    </slot>
    <slot delta="0.26428364492253453">
        <move id="lleg1" angle="0.9700017997297721"/>
        <move id="rleg1" angle="0.9700017997297721"/>
        <move id="lleg2" angle="44.66492297967095"/>
        <move id="rleg2" angle="-44.66492297967095"/>
        <move id="lleg3" angle="-7.064818061993471"/>
        <move id="rleg3" angle="-7.064818061993471"/>
        <move id="lleg4" angle="0.9609077718811818"/>
        <move id="rleg4" angle="0.9609077718811818"/>
        <move id="lleg5" angle="1.3194752073141274"/>
        <move id="rleg5" angle="1.3194752073141274"/>
        <move id="lleg6" angle="-30.71730728068086"/>
        <move id="rleg6" angle="30.71730728068086"/>
        <move id="larm1" angle="-30.80369430566681"/>
        <move id="rarm1" angle="-30.80369430566681"/>
        <move id="larm2" angle="19.121632751108177"/>
        <move id="rarm2" angle="-19.121632751108177"/>
        <move id="larm3" angle="-119.15009357508076"/>
        <move id="rarm3" angle="119.15009357508076"/>
        <move id="larm4" angle="-46.797438845332024"/>
        <move id="rarm4" angle="46.797438845332024"/>
    </slot>
</behavior>
