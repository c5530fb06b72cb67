<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (best)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="mujoco" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" behaviour.profile="linear">
    <slot delta="0.19943646952712213">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="0.8281186576615482"/>
        <move id="3" angle="-4.88266189519171"/>
        <move id="4" angle="32.69537085559757"/>
        <move id="5" angle="-24.618870300511546"/>
        <move id="6" angle="33.02098720984574"/>
        <move id="7" angle="43.52817446135733"/>
        <move id="8" angle="-13.914590047487387"/>
        <move id="9" angle="-62.42718190866016"/>
        <move id="10" angle="40.265103386156035"/>
        <move id="11" angle="24.438517602327664"/>
        <move id="12" angle="-9.921371863318704"/>
        <move id="13" angle="-28.70843493342612"/>
        <move id="14" angle="-101.84798596703354"/>
        <move id="15" angle="-64.55605417470923"/>
        <move id="16" angle="56.367542736874306"/>
        <move id="17" angle="62.70263764432229"/>
        <move id="18" angle="46.792872348625174"/>
        <move id="19" angle="46.51410452228498"/>
        <move id="20" angle="20.74477538380504"/>
        <move id="21" angle="45.6402639390884"/>
    </slot>
    <slot delta="0.043069177520789474">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-44.83839652683436"/>
        <move id="3" angle="-4.415056801605061"/>
        <move id="4" angle="1.496041140721701"/>
        <move id="5" angle="20.64970531028263"/>
        <move id="6" angle="32.42860666010878"/>
        <move id="7" angle="85.55634414397088"/>
        <move id="8" angle="-45.90066951748111"/>
        <move id="9" angle="-32.81546314112242"/>
        <move id="10" angle="23.611249884128245"/>
        <move id="11" angle="-34.375724796993914"/>
        <move id="12" angle="-34.7746348656714"/>
        <move id="13" angle="-32.727018064958855"/>
        <move id="14" angle="-79.093633920115"/>
        <move id="15" angle="-113.70721415172869"/>
        <move id="16" angle="45.47636994879629"/>
        <move id="17" angle="33.97093708691268"/>
        <move id="18" angle="41.60000632992825"/>
        <move id="19" angle="49.680146022049954"/>
        <move id="20" angle="18.219653336171902"/>
        <move id="21" angle="15.096819958435248"/>
    </slot>
    <slot delta="0.10518869430471567">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-9.85299713076325"/>
        <move id="3" angle="0.6218719359064551"/>
        <move id="4" angle="-9.154514686832359"/>
        <move id="5" angle="9.7970035217135"/>
        <move id="6" angle="8.921077553297614"/>
        <move id="7" angle="54.8279974684652"/>
        <move id="8" angle="-12.908077545180074"/>
        <move id="9" angle="-26.72848691836715"/>
        <move id="10" angle="12.79214510678706"/>
        <move id="11" angle="-4.016189231355185"/>
        <move id="12" angle="11.657950500595952"/>
        <move id="13" angle="-24.45365069523136"/>
        <move id="14" angle="-77.68996270682686"/>
        <move id="15" angle="-69.00363840906525"/>
        <move id="16" angle="36.10178686782799"/>
        <move id="17" angle="50.60085481252766"/>
        <move id="18" angle="118.49671451540593"/>
        <move id="19" angle="86.21910451370164"/>
        <move id="20" angle="17.866512949167607"/>
        <move id="21" angle="48.97172218286558"/>
    </slot>
</behavior>
