<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.400337199412848">
        <move id="lleg1" angle="-18.001867309414294"/>
        <move id="rleg1" angle="-18.001867309414294"/>
        <move id="lleg2" angle="12.573410307173445"/>
        <move id="rleg2" angle="-12.573410307173445"/>
        <move id="lleg3" angle="67.23194904267285"/>
        <move id="rleg3" angle="67.23194904267285"/>
        <move id="lleg4" angle="-4.524599854675692"/>
        <move id="rleg4" angle="-4.524599854675692"/>
        <move id="lleg5" angle="40.554493289875865"/>
        <move id="rleg5" angle="40.554493289875865"/>
        <move id="lleg6" angle="-4.0446023067083345"/>
        <move id="rleg6" angle="4.0446023067083345"/>
        <move id="larm1" angle="107.90397527019474"/>
        <move id="rarm1" angle="107.90397527019474"/>
        <move id="larm2" angle="16.859856620663955"/>
        <move id="rarm2" angle="-16.859856620663955"/>
        <move id="larm3" angle="72.46977323886512"/>
        <move id="rarm3" angle="-72.46977323886512"/>
        <move id="larm4" angle="-81.4344391607155"/>
        <move id="rarm4" angle="81.4344391607155"/>
    </slot>
    <slot delta="0.12853160414554465">
        <move id="lleg1" angle="-87.54449188506155"/>
        <move id="rleg1" angle="-87.54449188506155"/>
        <move id="lleg2" angle="19.04620777765383"/>
        <move id="rleg2" angle="-19.04620777765383"/>
        <move id="lleg3" angle="55.26424213155056"/>
        <move id="rleg3" angle="55.26424213155056"/>
        <move id="lleg4" angle="-10.477758766315667"/>
        <move id="rleg4" angle="-10.477758766315667"/>
        <move id="lleg5" angle="0.7804727900157502"/>
        <move id="rleg5" angle="0.7804727900157502"/>
        <move id="lleg6" angle="-12.267914327469043"/>
        <move id="rleg6" angle="12.267914327469043"/>
        <move id="larm1" angle="-43.84237430896243"/>
        <move id="rarm1" angle="-43.84237430896243"/>
        <move id="larm2" angle="52.17668639372519"/>
        <move id="rarm2" angle="-52.17668639372519"/>
        <move id="larm3" angle="11.96270695514433"/>
        <move id="rarm3" angle="-11.96270695514433"/>
        <move id="larm4" angle="-58.228098652192955"/>
        <move id="rarm4" angle="58.228098652192955"/>
    </slot>
    <slot delta="0.16098502931193287">
        <move id="lleg1" angle="-85.18570345133591"/>
        <move id="rleg1" angle="-85.18570345133591"/>
        <move id="lleg2" angle="22.26159710591646"/>
        <move id="rleg2" angle="-22.26159710591646"/>
        <move id="lleg3" angle="73.60307345222266"/>
        <move id="rleg3" angle="73.60307345222266"/>
        <move id="lleg4" angle="-127.95019422674031"/>
        <move id="rleg4" angle="-127.95019422674031"/>
        <move id="lleg5" angle="-41.5961638070567"/>
        <move id="rleg5" angle="-41.5961638070567"/>
        <move id="lleg6" angle="16.029005962288256"/>
        <move id="rleg6" angle="-16.029005962288256"/>
        <move id="larm1" angle="68.76178985686317"/>
        <move id="rarm1" angle="68.76178985686317"/>
        <move id="larm2" angle="10.840982874380396"/>
        <move id="rarm2" angle="-10.840982874380396"/>
        <move id="larm3" angle="17.110648722904006"/>
        <move id="rarm3" angle="-17.110648722904006"/>
        <move id="larm4" angle="-64.95949430509839"/>
        <move id="rarm4" angle="64.95949430509839"/>
    </slot>
    <slot delta="0.07297725402387392">
        <move id="lleg1" angle="-76.8875351988728"/>
        <move id="rleg1" angle="-76.8875351988728"/>
        <move id="lleg2" angle="25.797193922819773"/>
        <move id="rleg2" angle="-25.797193922819773"/>
        <move id="lleg3" angle="45.21459777269665"/>
        <move id="rleg3" angle="45.21459777269665"/>
        <move id="lleg4" angle="-41.68044667853824"/>
        <move id="rleg4" angle="-41.68044667853824"/>
        <move id="lleg5" angle="-34.32457262076734"/>
        <move id="rleg5" angle="-34.32457262076734"/>
        <move id="lleg6" angle="-10.266636279424503"/>
        <move id="rleg6" angle="10.266636279424503"/>
        <move id="larm1" angle="118.8003948472164"/>
        <move id="rarm1" angle="118.8003948472164"/>
        <move id="larm2" angle="32.474114698741424"/>
        <move id="rarm2" angle="-32.474114698741424"/>
        <move id="larm3" angle="46.72322538233202"/>
        <move id="rarm3" angle="-46.72322538233202"/>
        <move id="larm4" angle="-79.07493190032785"/>
        <move id="rarm4" angle="79.07493190032785"/>
    </slot>
    <slot delta="0.0947502085862848">
        <move id="lleg1" angle="0.9752581496307826"/>
        <move id="rleg1" angle="0.9752581496307826"/>
        <move id="lleg2" angle="-6.506413044955821"/>
        <move id="rleg2" angle="6.506413044955821"/>
        <move id="lleg3" angle="16.368687927509782"/>
        <move id="rleg3" angle="16.368687927509782"/>
        <move id="lleg4" angle="-29.860358296800698"/>
        <move id="rleg4" angle="-29.860358296800698"/>
        <move id="lleg5" angle="15.381861440767429"/>
        <move id="rleg5" angle="15.381861440767429"/>
        <move id="lleg6" angle="-31.383325188187065"/>
        <move id="rleg6" angle="31.383325188187065"/>
        <move id="larm1" angle="-13.408213340233925"/>
        <move id="rarm1" angle="-13.408213340233925"/>
        <move id="larm2" angle="54.74804770154799"/>
        <move id="rarm2" angle="-54.74804770154799"/>
        <move id="larm3" angle="69.93671721509588"/>
        <move id="rarm3" angle="-69.93671721509588"/>
        <move id="larm4" angle="-74.8177489110475"/>
        <move id="rarm4" angle="74.8177489110475"/>
    </slot>
</behavior>
