<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.41430061380069927">
        <move id="lleg1" angle="-31.519430499979507"/>
        <move id="rleg1" angle="-31.519430499979507"/>
        <move id="lleg2" angle="26.23008825742933"/>
        <move id="rleg2" angle="-26.23008825742933"/>
        <move id="lleg3" angle="61.603729518489224"/>
        <move id="rleg3" angle="61.603729518489224"/>
        <move id="lleg4" angle="-1.1016358689823846"/>
        <move id="rleg4" angle="-1.1016358689823846"/>
        <move id="lleg5" angle="31.03644668065405"/>
        <move id="rleg5" angle="31.03644668065405"/>
        <move id="lleg6" angle="-7.7070459500227955"/>
        <move id="rleg6" angle="7.7070459500227955"/>
        <move id="larm1" angle="75.06323272359528"/>
        <move id="rarm1" angle="75.06323272359528"/>
        <move id="larm2" angle="42.34799836075076"/>
        <move id="rarm2" angle="-42.34799836075076"/>
        <move id="larm3" angle="45.88802612347503"/>
        <move id="rarm3" angle="-45.88802612347503"/>
        <move id="larm4" angle="-71.05579615170296"/>
        <move id="rarm4" angle="71.05579615170296"/>
    </slot>
    <slot delta="0.11046951044944422">
        <move id="lleg1" angle="-84.64417961173731"/>
        <move id="rleg1" angle="-84.64417961173731"/>
        <move id="lleg2" angle="28.44381720771848"/>
        <move id="rleg2" angle="-28.44381720771848"/>
        <move id="lleg3" angle="59.0405778856712"/>
        <move id="rleg3" angle="59.0405778856712"/>
        <move id="lleg4" angle="-1.6000859213963707"/>
        <move id="rleg4" angle="-1.6000859213963707"/>
        <move id="lleg5" angle="-26.83911115818377"/>
        <move id="rleg5" angle="-26.83911115818377"/>
        <move id="lleg6" angle="-4.2810851534527"/>
        <move id="rleg6" angle="4.2810851534527"/>
        <move id="larm1" angle="-21.51361269837287"/>
        <move id="rarm1" angle="-21.51361269837287"/>
        <move id="larm2" angle="19.199012930586107"/>
        <move id="rarm2" angle="-19.199012930586107"/>
        <move id="larm3" angle="2.4734011747851525"/>
        <move id="rarm3" angle="-2.4734011747851525"/>
        <move id="larm4" angle="-64.57073018203751"/>
        <move id="rarm4" angle="64.57073018203751"/>
    </slot>
    <slot delta="0.11402589765001529">
        <move id="lleg1" angle="-89.22919453509053"/>
        <move id="rleg1" angle="-89.22919453509053"/>
        <move id="lleg2" angle="3.327105306409983"/>
        <move id="rleg2" angle="-3.327105306409983"/>
        <move id="lleg3" angle="74.64188131711606"/>
        <move id="rleg3" angle="74.64188131711606"/>
        <move id="lleg4" angle="-126.70938852885125"/>
        <move id="rleg4" angle="-126.70938852885125"/>
        <move id="lleg5" angle="-32.308012087013886"/>
        <move id="rleg5" angle="-32.308012087013886"/>
        <move id="lleg6" angle="24.844572494248155"/>
        <move id="rleg6" angle="-24.844572494248155"/>
        <move id="larm1" angle="35.73764369815172"/>
        <move id="rarm1" angle="35.73764369815172"/>
        <move id="larm2" angle="18.276452890985425"/>
        <move id="rarm2" angle="-18.276452890985425"/>
        <move id="larm3" angle="-1.843093856277946"/>
        <move id="rarm3" angle="1.843093856277946"/>
        <move id="larm4" angle="-36.77219578213849"/>
        <move id="rarm4" angle="36.77219578213849"/>
    </slot>
    <slot delta="0.06088177575415152">
        <move id="lleg1" angle="-80.90252331642263"/>
        <move id="rleg1" angle="-80.90252331642263"/>
        <move id="lleg2" angle="32.07216991918149"/>
        <move id="rleg2" angle="-32.07216991918149"/>
        <move id="lleg3" angle="19.53440832274919"/>
        <move id="rleg3" angle="19.53440832274919"/>
        <move id="lleg4" angle="-62.62746879136378"/>
        <move id="rleg4" angle="-62.62746879136378"/>
        <move id="lleg5" angle="-10.156398141038181"/>
        <move id="rleg5" angle="-10.156398141038181"/>
        <move id="lleg6" angle="-23.602677068365146"/>
        <move id="rleg6" angle="23.602677068365146"/>
        <move id="larm1" angle="113.33258733471916"/>
        <move id="rarm1" angle="113.33258733471916"/>
        <move id="larm2" angle="29.286020532100256"/>
        <move id="rarm2" angle="-29.286020532100256"/>
        <move id="larm3" angle="52.43343186162575"/>
        <move id="rarm3" angle="-52.43343186162575"/>
        <move id="larm4" angle="-55.249894568747756"/>
        <move id="rarm4" angle="55.249894568747756"/>
    </slot>
    <slot delta="0.17809556169092725">
        <move id="lleg1" angle="-9.523901779492313"/>
        <move id="rleg1" angle="-9.523901779492313"/>
        <move id="lleg2" angle="5.131098934723461"/>
        <move id="rleg2" angle="-5.131098934723461"/>
        <move id="lleg3" angle="5.324455354615864"/>
        <move id="rleg3" angle="5.324455354615864"/>
        <move id="lleg4" angle="-21.877728684296862"/>
        <move id="rleg4" angle="-21.877728684296862"/>
        <move id="lleg5" angle="25.091292511669337"/>
        <move id="rleg5" angle="25.091292511669337"/>
        <move id="lleg6" angle="-27.887300898137156"/>
        <move id="rleg6" angle="27.887300898137156"/>
        <move id="larm1" angle="-2.781631312437316"/>
        <move id="rarm1" angle="-2.781631312437316"/>
        <move id="larm2" angle="59.38813232855472"/>
        <move id="rarm2" angle="-59.38813232855472"/>
        <move id="larm3" angle="68.23741965528446"/>
        <move id="rarm3" angle="-68.23741965528446"/>
        <move id="larm4" angle="-57.041944825865464"/>
        <move id="rarm4" angle="57.041944825865464"/>
    </slot>
</behavior>
