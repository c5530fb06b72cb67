<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.19922574582122984">
        <move id="2" angle="-4.478464048494946"/>
        <move id="3" angle="-4.478464048494946"/>
        <move id="4" angle="39.9116988997565"/>
        <move id="5" angle="39.9116988997565"/>
        <move id="6" angle="17.56582670622977"/>
        <move id="7" angle="17.56582670622977"/>
        <move id="8" angle="-9.260720754892695"/>
        <move id="9" angle="-9.260720754892695"/>
        <move id="10" angle="-41.315798149088806"/>
        <move id="11" angle="-41.315798149088806"/>
        <move id="12" angle="-11.379013044153316"/>
        <move id="13" angle="-11.379013044153316"/>
        <move id="14" angle="-112.72456291392028"/>
        <move id="15" angle="-112.72456291392028"/>
        <move id="16" angle="91.76106747231523"/>
        <move id="17" angle="91.76106747231523"/>
        <move id="18" angle="37.30060175858488"/>
        <move id="19" angle="37.30060175858488"/>
        <move id="20" angle="11.8175802875978"/>
        <move id="21" angle="11.8175802875978"/>
    </slot>
    <slot delta="0.06100613226627409">
        <move id="2" angle="-61.84700274161095"/>
        <move id="3" angle="-61.84700274161095"/>
        <move id="4" angle="18.534945782134187"/>
        <move id="5" angle="18.534945782134187"/>
        <move id="6" angle="67.62981671091714"/>
        <move id="7" angle="67.62981671091714"/>
        <move id="8" angle="-47.18111275523279"/>
        <move id="9" angle="-47.18111275523279"/>
        <move id="10" angle="73.77192501640975"/>
        <move id="11" angle="73.77192501640975"/>
        <move id="12" angle="-29.49010243333785"/>
        <move id="13" angle="-29.49010243333785"/>
        <move id="14" angle="62.21073900304466"/>
        <move id="15" angle="62.21073900304466"/>
        <move id="16" angle="90.69903507138713"/>
        <move id="17" angle="90.69903507138713"/>
        <move id="18" angle="-24.388691621245385"/>
        <move id="19" angle="-24.388691621245385"/>
        <move id="20" angle="11.694396994067349"/>
        <move id="21" angle="11.694396994067349"/>
    </slot>
    <slot delta="0.1386362202979155">
        <move id="2" angle="-37.9329045809549"/>
        <move id="3" angle="-37.9329045809549"/>
        <move id="4" angle="40.38100551406593"/>
        <move id="5" angle="40.38100551406593"/>
        <move id="6" angle="1.521735492304181"/>
        <move id="7" angle="1.521735492304181"/>
        <move id="8" angle="-83.47888459717598"/>
        <move id="9" angle="-83.47888459717598"/>
        <move id="10" angle="69.61130502602367"/>
        <move id="11" angle="69.61130502602367"/>
        <move id="12" angle="8.013218829157097"/>
        <move id="13" angle="8.013218829157097"/>
        <move id="14" angle="-44.3895184990603"/>
        <move id="15" angle="-44.3895184990603"/>
        <move id="16" angle="11.858128200943515"/>
        <move id="17" angle="11.858128200943515"/>
        <move id="18" angle="67.64718589251812"/>
        <move id="19" angle="67.64718589251812"/>
        <move id="20" angle="89.81003843776854"/>
        <move id="21" angle="89.81003843776854"/>
    </slot>
    <slot delta="0.4970575445106358">
        <move id="2" angle="-61.90968083550303"/>
        <move id="3" angle="-61.90968083550303"/>
        <move id="4" angle="-20.19379500304835"/>
        <move id="5" angle="-20.19379500304835"/>
        <move id="6" angle="91.99626524849202"/>
        <move id="7" angle="91.99626524849202"/>
        <move id="8" angle="0.576267430746622"/>
        <move id="9" angle="0.576267430746622"/>
        <move id="10" angle="-29.756528912083958"/>
        <move id="11" angle="-29.756528912083958"/>
        <move id="12" angle="-28.377123759678085"/>
        <move id="13" angle="-28.377123759678085"/>
        <move id="14" angle="75.92556274171494"/>
        <move id="15" angle="75.92556274171494"/>
        <move id="16" angle="68.98180278718354"/>
        <move id="17" angle="68.98180278718354"/>
        <move id="18" angle="-14.126884504556983"/>
        <move id="19" angle="-14.126884504556983"/>
        <move id="20" angle="0.8689834162478753"/>
        <move id="21" angle="0.8689834162478753"/>
    </slot>
    <slot delta="0.1817256958272691">
        <move id="2" angle="-25.33497946295641"/>
        <move id="3" angle="-25.33497946295641"/>
        <move id="4" angle="38.382387115400405"/>
        <move id="5" angle="38.382387115400405"/>
        <move id="6" angle="39.85824371170778"/>
        <move id="7" angle="39.85824371170778"/>
        <move id="8" angle="-122.41704873402429"/>
        <move id="9" angle="-122.41704873402429"/>
        <move id="10" angle="7.108385260741557"/>
        <move id="11" angle="7.108385260741557"/>
        <move id="12" angle="-43.13233869267019"/>
        <move id="13" angle="-43.13233869267019"/>
        <move id="14" angle="-78.21420553938634"/>
        <move id="15" angle="-78.21420553938634"/>
        <move id="16" angle="83.61859476123769"/>
        <move id="17" angle="83.61859476123769"/>
        <move id="18" angle="54.87904268926402"/>
        <move id="19" angle="54.87904268926402"/>
        <move id="20" angle="-0.32780966908124753"/>
        <move id="21" angle="-0.32780966908124753"/>
    </slot>
</behavior>
