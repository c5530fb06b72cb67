<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4994378180132972">
        <move id="2" angle="-27.02451715806933"/>
        <move id="3" angle="-27.02451715806933"/>
        <move id="4" angle="21.07931320859699"/>
        <move id="5" angle="21.07931320859699"/>
        <move id="6" angle="64.89385310685117"/>
        <move id="7" angle="64.89385310685117"/>
        <move id="8" angle="-5.264705318073325"/>
        <move id="9" angle="-5.264705318073325"/>
        <move id="10" angle="40.73519060753901"/>
        <move id="11" angle="40.73519060753901"/>
        <move id="12" angle="-2.328864093769244"/>
        <move id="13" angle="-2.328864093769244"/>
        <move id="14" angle="88.91617962102241"/>
        <move id="15" angle="88.91617962102241"/>
        <move id="16" angle="50.63238569960837"/>
        <move id="17" angle="50.63238569960837"/>
        <move id="18" angle="-53.04428446775941"/>
        <move id="19" angle="-53.04428446775941"/>
        <move id="20" angle="84.22454669821565"/>
        <move id="21" angle="84.22454669821565"/>
    </slot>
    <slot delta="0.08204039077020878">
        <move id="2" angle="-87.05869295297911"/>
        <move id="3" angle="-87.05869295297911"/>
        <move id="4" angle="34.672384698121775"/>
        <move id="5" angle="34.672384698121775"/>
        <move id="6" angle="59.206687943278986"/>
        <move id="7" angle="59.206687943278986"/>
        <move id="8" angle="-2.564095361062293"/>
        <move id="9" angle="-2.564095361062293"/>
        <move id="10" angle="-24.35739098750664"/>
        <move id="11" angle="-24.35739098750664"/>
        <move id="12" angle="5.556168372074062"/>
        <move id="13" angle="5.556168372074062"/>
        <move id="14" angle="-34.02853868426105"/>
        <move id="15" angle="-34.02853868426105"/>
        <move id="16" angle="47.45006966103621"/>
        <move id="17" angle="47.45006966103621"/>
        <move id="18" angle="-18.500166090590014"/>
        <move id="19" angle="-18.500166090590014"/>
        <move id="20" angle="66.5646509849937"/>
        <move id="21" angle="66.5646509849937"/>
    </slot>
    <slot delta="0.12120540810956383">
        <move id="2" angle="-89.97824867086243"/>
        <move id="3" angle="-89.97824867086243"/>
        <move id="4" angle="21.731789062179402"/>
        <move id="5" angle="21.731789062179402"/>
        <move id="6" angle="66.916713474794"/>
        <move id="7" angle="66.916713474794"/>
        <move id="8" angle="-121.81731144276225"/>
        <move id="9" angle="-121.81731144276225"/>
        <move id="10" angle="-31.58888162204053"/>
        <move id="11" angle="-31.58888162204053"/>
        <move id="12" angle="10.133581860429345"/>
        <move id="13" angle="10.133581860429345"/>
        <move id="14" angle="42.63842896569139"/>
        <move id="15" angle="42.63842896569139"/>
        <move id="16" angle="23.264502100589517"/>
        <move id="17" angle="23.264502100589517"/>
        <move id="18" angle="12.594513408766154"/>
        <move id="19" angle="12.594513408766154"/>
        <move id="20" angle="47.336509959717205"/>
        <move id="21" angle="47.336509959717205"/>
    </slot>
    <slot delta="0.16655773571358215">
        <move id="2" angle="-69.5127189840791"/>
        <move id="3" angle="-69.5127189840791"/>
        <move id="4" angle="38.151963727845626"/>
        <move id="5" angle="38.151963727845626"/>
        <move id="6" angle="31.936052071211922"/>
        <move id="7" angle="31.936052071211922"/>
        <move id="8" angle="-59.393559362198346"/>
        <move id="9" angle="-59.393559362198346"/>
        <move id="10" angle="5.9542637774979745"/>
        <move id="11" angle="5.9542637774979745"/>
        <move id="12" angle="-17.455609452181395"/>
        <move id="13" angle="-17.455609452181395"/>
        <move id="14" angle="103.56290018336205"/>
        <move id="15" angle="103.56290018336205"/>
        <move id="16" angle="43.37466510663464"/>
        <move id="17" angle="43.37466510663464"/>
        <move id="18" angle="-50.96680259191646"/>
        <move id="19" angle="-50.96680259191646"/>
        <move id="20" angle="61.59787313381001"/>
        <move id="21" angle="61.59787313381001"/>
    </slot>
    <slot delta="0.08608034754299908">
        <move id="2" angle="0.690026143231961"/>
        <move id="3" angle="0.690026143231961"/>
        <move id="4" angle="9.570311776617046"/>
        <move id="5" angle="9.570311776617046"/>
        <move id="6" angle="13.746841788948203"/>
        <move id="7" angle="13.746841788948203"/>
        <move id="8" angle="-61.52712269786005"/>
        <move id="9" angle="-61.52712269786005"/>
        <move id="10" angle="11.22053772227822"/>
        <move id="11" angle="11.22053772227822"/>
        <move id="12" angle="-40.45551422254603"/>
        <move id="13" angle="-40.45551422254603"/>
        <move id="14" angle="9.021834614988823"/>
        <move id="15" angle="9.021834614988823"/>
        <move id="16" angle="58.24815402622657"/>
        <move id="17" angle="58.24815402622657"/>
        <move id="18" angle="-68.81268413146903"/>
        <move id="19" angle="-68.81268413146903"/>
        <move id="20" angle="56.8276752430963"/>
        <move id="21" angle="56.8276752430963"/>
    </slot>
</behavior>
