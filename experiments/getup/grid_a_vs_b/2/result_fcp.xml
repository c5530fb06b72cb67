<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4981361013451884">
        <move id="2" angle="-35.01486107696986"/>
        <move id="3" angle="-35.01486107696986"/>
        <move id="4" angle="-15.302074040453176"/>
        <move id="5" angle="-15.302074040453176"/>
        <move id="6" angle="91.53837931612432"/>
        <move id="7" angle="91.53837931612432"/>
        <move id="8" angle="-6.132314650346146"/>
        <move id="9" angle="-6.132314650346146"/>
        <move id="10" angle="41.871252367594266"/>
        <move id="11" angle="41.871252367594266"/>
        <move id="12" angle="16.34656787968403"/>
        <move id="13" angle="16.34656787968403"/>
        <move id="14" angle="103.754729959731"/>
        <move id="15" angle="103.754729959731"/>
        <move id="16" angle="-0.6458560969603124"/>
        <move id="17" angle="-0.6458560969603124"/>
        <move id="18" angle="-73.43185049525512"/>
        <move id="19" angle="-73.43185049525512"/>
        <move id="20" angle="21.089832229903834"/>
        <move id="21" angle="21.089832229903834"/>
    </slot>
    <slot delta="0.4869884084676988">
        <move id="2" angle="-76.47596529288289"/>
        <move id="3" angle="-76.47596529288289"/>
        <move id="4" angle="-24.795177889290233"/>
        <move id="5" angle="-24.795177889290233"/>
        <move id="6" angle="42.145669534458676"/>
        <move id="7" angle="42.145669534458676"/>
        <move id="8" angle="-30.908412885585847"/>
        <move id="9" angle="-30.908412885585847"/>
        <move id="10" angle="-44.76953735753089"/>
        <move id="11" angle="-44.76953735753089"/>
        <move id="12" angle="18.022031683657886"/>
        <move id="13" angle="18.022031683657886"/>
        <move id="14" angle="88.92366061661092"/>
        <move id="15" angle="88.92366061661092"/>
        <move id="16" angle="48.74792283778358"/>
        <move id="17" angle="48.74792283778358"/>
        <move id="18" angle="-67.35957257202374"/>
        <move id="19" angle="-67.35957257202374"/>
        <move id="20" angle="9.437959798596765"/>
        <move id="21" angle="9.437959798596765"/>
    </slot>
    <slot delta="0.4749878916154272">
        <move id="2" angle="-64.61282633510832"/>
        <move id="3" angle="-64.61282633510832"/>
        <move id="4" angle="-24.283593520858954"/>
        <move id="5" angle="-24.283593520858954"/>
        <move id="6" angle="66.66174049034451"/>
        <move id="7" angle="66.66174049034451"/>
        <move id="8" angle="-69.59585900049552"/>
        <move id="9" angle="-69.59585900049552"/>
        <move id="10" angle="30.749088592873107"/>
        <move id="11" angle="30.749088592873107"/>
        <move id="12" angle="-44.32450628188217"/>
        <move id="13" angle="-44.32450628188217"/>
        <move id="14" angle="80.56358992999812"/>
        <move id="15" angle="80.56358992999812"/>
        <move id="16" angle="79.71576224083519"/>
        <move id="17" angle="79.71576224083519"/>
        <move id="18" angle="-60.102627482731734"/>
        <move id="19" angle="-60.102627482731734"/>
        <move id="20" angle="49.02121822533801"/>
        <move id="21" angle="49.02121822533801"/>
    </slot>
    <slot delta="0.4307791705099852">
        <move id="2" angle="-76.11236949097992"/>
        <move id="3" angle="-76.11236949097992"/>
        <move id="4" angle="-24.630549258810518"/>
        <move id="5" angle="-24.630549258810518"/>
        <move id="6" angle="99.98126988753963"/>
        <move id="7" angle="99.98126988753963"/>
        <move id="8" angle="-83.05204382186342"/>
        <move id="9" angle="-83.05204382186342"/>
        <move id="10" angle="-29.255575123736342"/>
        <move id="11" angle="-29.255575123736342"/>
        <move id="12" angle="7.132910669351816"/>
        <move id="13" angle="7.132910669351816"/>
        <move id="14" angle="-16.289404848347203"/>
        <move id="15" angle="-16.289404848347203"/>
        <move id="16" angle="86.18500027174123"/>
        <move id="17" angle="86.18500027174123"/>
        <move id="18" angle="-115.76895663455902"/>
        <move id="19" angle="-115.76895663455902"/>
        <move id="20" angle="24.00235301055764"/>
        <move id="21" angle="24.00235301055764"/>
    </slot>
    <slot delta="0.26428364492253453">
        <move id="2" angle="0.9700017997297721"/>
        <move id="3" angle="0.9700017997297721"/>
        <move id="4" angle="44.66492297967095"/>
        <move id="5" angle="44.66492297967095"/>
        <move id="6" angle="-7.064818061993471"/>
        <move id="7" angle="-7.064818061993471"/>
        <move id="8" angle="0.9609077718811818"/>
        <move id="9" angle="0.9609077718811818"/>
        <move id="10" angle="1.3194752073141274"/>
        <move id="11" angle="1.3194752073141274"/>
        <move id="12" angle="-30.71730728068086"/>
        <move id="13" angle="-30.71730728068086"/>
        <move id="14" angle="-30.80369430566681"/>
        <move id="15" angle="-30.80369430566681"/>
        <move id="16" angle="19.121632751108177"/>
        <move id="17" angle="19.121632751108177"/>
        <move id="18" angle="119.15009357508076"/>
        <move id="19" angle="119.15009357508076"/>
        <move id="20" angle="46.797438845332024"/>
        <move id="21" angle="46.797438845332024"/>
    </slot>
</behavior>
