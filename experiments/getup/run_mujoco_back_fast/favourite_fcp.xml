<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: pycma's mean" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.400337199412848">
        <move id="2" angle="-18.001867309414294"/>
        <move id="3" angle="-18.001867309414294"/>
        <move id="4" angle="12.573410307173445"/>
        <move id="5" angle="12.573410307173445"/>
        <move id="6" angle="67.23194904267285"/>
        <move id="7" angle="67.23194904267285"/>
        <move id="8" angle="-4.524599854675692"/>
        <move id="9" angle="-4.524599854675692"/>
        <move id="10" angle="40.554493289875865"/>
        <move id="11" angle="40.554493289875865"/>
        <move id="12" angle="-4.0446023067083345"/>
        <move id="13" angle="-4.0446023067083345"/>
        <move id="14" angle="107.90397527019474"/>
        <move id="15" angle="107.90397527019474"/>
        <move id="16" angle="16.859856620663955"/>
        <move id="17" angle="16.859856620663955"/>
        <move id="18" angle="-72.46977323886512"/>
        <move id="19" angle="-72.46977323886512"/>
        <move id="20" angle="81.4344391607155"/>
        <move id="21" angle="81.4344391607155"/>
    </slot>
    <slot delta="0.12853160414554465">
        <move id="2" angle="-87.54449188506155"/>
        <move id="3" angle="-87.54449188506155"/>
        <move id="4" angle="19.04620777765383"/>
        <move id="5" angle="19.04620777765383"/>
        <move id="6" angle="55.26424213155056"/>
        <move id="7" angle="55.26424213155056"/>
        <move id="8" angle="-10.477758766315667"/>
        <move id="9" angle="-10.477758766315667"/>
        <move id="10" angle="0.7804727900157502"/>
        <move id="11" angle="0.7804727900157502"/>
        <move id="12" angle="-12.267914327469043"/>
        <move id="13" angle="-12.267914327469043"/>
        <move id="14" angle="-43.84237430896243"/>
        <move id="15" angle="-43.84237430896243"/>
        <move id="16" angle="52.17668639372519"/>
        <move id="17" angle="52.17668639372519"/>
        <move id="18" angle="-11.96270695514433"/>
        <move id="19" angle="-11.96270695514433"/>
        <move id="20" angle="58.228098652192955"/>
        <move id="21" angle="58.228098652192955"/>
    </slot>
    <slot delta="0.16098502931193287">
        <move id="2" angle="-85.18570345133591"/>
        <move id="3" angle="-85.18570345133591"/>
        <move id="4" angle="22.26159710591646"/>
        <move id="5" angle="22.26159710591646"/>
        <move id="6" angle="73.60307345222266"/>
        <move id="7" angle="73.60307345222266"/>
        <move id="8" angle="-127.95019422674031"/>
        <move id="9" angle="-127.95019422674031"/>
        <move id="10" angle="-41.5961638070567"/>
        <move id="11" angle="-41.5961638070567"/>
        <move id="12" angle="16.029005962288256"/>
        <move id="13" angle="16.029005962288256"/>
        <move id="14" angle="68.76178985686317"/>
        <move id="15" angle="68.76178985686317"/>
        <move id="16" angle="10.840982874380396"/>
        <move id="17" angle="10.840982874380396"/>
        <move id="18" angle="-17.110648722904006"/>
        <move id="19" angle="-17.110648722904006"/>
        <move id="20" angle="64.95949430509839"/>
        <move id="21" angle="64.95949430509839"/>
    </slot>
    <slot delta="0.07297725402387392">
        <move id="2" angle="-76.8875351988728"/>
        <move id="3" angle="-76.8875351988728"/>
        <move id="4" angle="25.797193922819773"/>
        <move id="5" angle="25.797193922819773"/>
        <move id="6" angle="45.21459777269665"/>
        <move id="7" angle="45.21459777269665"/>
        <move id="8" angle="-41.68044667853824"/>
        <move id="9" angle="-41.68044667853824"/>
        <move id="10" angle="-34.32457262076734"/>
        <move id="11" angle="-34.32457262076734"/>
        <move id="12" angle="-10.266636279424503"/>
        <move id="13" angle="-10.266636279424503"/>
        <move id="14" angle="118.8003948472164"/>
        <move id="15" angle="118.8003948472164"/>
        <move id="16" angle="32.474114698741424"/>
        <move id="17" angle="32.474114698741424"/>
        <move id="18" angle="-46.72322538233202"/>
        <move id="19" angle="-46.72322538233202"/>
        <move id="20" angle="79.07493190032785"/>
        <move id="21" angle="79.07493190032785"/>
    </slot>
    <slot delta="0.0947502085862848">
        <move id="2" angle="0.9752581496307826"/>
        <move id="3" angle="0.9752581496307826"/>
        <move id="4" angle="-6.506413044955821"/>
        <move id="5" angle="-6.506413044955821"/>
        <move id="6" angle="16.368687927509782"/>
        <move id="7" angle="16.368687927509782"/>
        <move id="8" angle="-29.860358296800698"/>
        <move id="9" angle="-29.860358296800698"/>
        <move id="10" angle="15.381861440767429"/>
        <move id="11" angle="15.381861440767429"/>
        <move id="12" angle="-31.383325188187065"/>
        <move id="13" angle="-31.383325188187065"/>
        <move id="14" angle="-13.408213340233925"/>
        <move id="15" angle="-13.408213340233925"/>
        <move id="16" angle="54.74804770154799"/>
        <move id="17" angle="54.74804770154799"/>
        <move id="18" angle="-69.93671721509588"/>
        <move id="19" angle="-69.93671721509588"/>
        <move id="20" angle="74.8177489110475"/>
        <move id="21" angle="74.8177489110475"/>
    </slot>
</behavior>
