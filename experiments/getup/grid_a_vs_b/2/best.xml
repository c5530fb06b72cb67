<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.46125597360289483">
        <move id="lleg1" angle="-24.499466451956067"/>
        <move id="rleg1" angle="-24.499466451956067"/>
        <move id="lleg2" angle="-2.5416730555820237"/>
        <move id="rleg2" angle="2.5416730555820237"/>
        <move id="lleg3" angle="99.44949177915623"/>
        <move id="rleg3" angle="99.44949177915623"/>
        <move id="lleg4" angle="-15.147421538194024"/>
        <move id="rleg4" angle="-15.147421538194024"/>
        <move id="lleg5" angle="43.647602927633145"/>
        <move id="rleg5" angle="43.647602927633145"/>
        <move id="lleg6" angle="21.041940113232968"/>
        <move id="rleg6" angle="-21.041940113232968"/>
        <move id="larm1" angle="85.56483732989044"/>
        <move id="rarm1" angle="85.56483732989044"/>
        <move id="larm2" angle="5.902038989627896"/>
        <move id="rarm2" angle="-5.902038989627896"/>
        <move id="larm3" angle="78.3375329253666"/>
        <move id="rarm3" angle="-78.3375329253666"/>
        <move id="larm4" angle="-30.52082995528503"/>
        <move id="rarm4" angle="30.52082995528503"/>
    </slot>
    <slot delta="0.4888708137852819">
        <move id="lleg1" angle="-84.64803756820945"/>
        <move id="rleg1" angle="-84.64803756820945"/>
        <move id="lleg2" angle="-18.93649933907665"/>
        <move id="rleg2" angle="18.93649933907665"/>
        <move id="lleg3" angle="47.1069709662667"/>
        <move id="rleg3" angle="47.1069709662667"/>
        <move id="lleg4" angle="-38.00593003731744"/>
        <move id="rleg4" angle="-38.00593003731744"/>
        <move id="lleg5" angle="-25.033632483165796"/>
        <move id="rleg5" angle="-25.033632483165796"/>
        <move id="lleg6" angle="22.064356829087075"/>
        <move id="rleg6" angle="-22.064356829087075"/>
        <move id="larm1" angle="57.05874451090837"/>
        <move id="rarm1" angle="57.05874451090837"/>
        <move id="larm2" angle="46.57498164907986"/>
        <move id="rarm2" angle="-46.57498164907986"/>
        <move id="larm3" angle="95.85471219153128"/>
        <move id="rarm3" angle="-95.85471219153128"/>
        <move id="larm4" angle="-6.722459211833751"/>
        <move id="rarm4" angle="6.722459211833751"/>
    </slot>
    <slot delta="0.4710995467011716">
        <move id="lleg1" angle="-60.76885493086843"/>
        <move id="rleg1" angle="-60.76885493086843"/>
        <move id="lleg2" angle="-24.51136240024527"/>
        <move id="rleg2" angle="24.51136240024527"/>
        <move id="lleg3" angle="63.13869299645164"/>
        <move id="rleg3" angle="63.13869299645164"/>
        <move id="lleg4" angle="-61.06972791530822"/>
        <move id="rleg4" angle="-61.06972791530822"/>
        <move id="lleg5" angle="34.22705336040217"/>
        <move id="rleg5" angle="34.22705336040217"/>
        <move id="lleg6" angle="-25.83309369706749"/>
        <move id="rleg6" angle="25.83309369706749"/>
        <move id="larm1" angle="101.96086543989107"/>
        <move id="rarm1" angle="101.96086543989107"/>
        <move id="larm2" angle="92.7370959582373"/>
        <move id="rarm2" angle="-92.7370959582373"/>
        <move id="larm3" angle="73.90064469636424"/>
        <move id="rarm3" angle="-73.90064469636424"/>
        <move id="larm4" angle="-47.125414181139206"/>
        <move id="rarm4" angle="47.125414181139206"/>
    </slot>
    <slot delta="0.45338635142707606">
        <move id="lleg1" angle="-78.34900234592365"/>
        <move id="rleg1" angle="-78.34900234592365"/>
        <move id="lleg2" angle="-12.884503440243071"/>
        <move id="rleg2" angle="12.884503440243071"/>
        <move id="lleg3" angle="93.87294452397434"/>
        <move id="rleg3" angle="93.87294452397434"/>
        <move id="lleg4" angle="-77.05217095807356"/>
        <move id="rleg4" angle="-77.05217095807356"/>
        <move id="lleg5" angle="-44.48321845250428"/>
        <move id="rleg5" angle="-44.48321845250428"/>
        <move id="lleg6" angle="3.6786128448587476"/>
        <move id="rleg6" angle="-3.6786128448587476"/>
        <move id="larm1" angle="-37.997460145946434"/>
        <move id="rarm1" angle="-37.997460145946434"/>
        <move id="larm2" angle="94.97857292577696"/>
        <move id="rarm2" angle="-94.97857292577696"/>
        <move id="larm3" angle="119.26493858171953"/>
        <move id="rarm3" angle="-119.26493858171953"/>
        <move id="larm4" angle="-23.90238738651034"/>
        <move id="rarm4" angle="23.90238738651034"/>
    </slot>
    <slot delta="0.27105532415168976">
        <move id="lleg1" angle="-8.622546714994897"/>
        <move id="rleg1" angle="-8.622546714994897"/>
        <move id="lleg2" angle="43.24582577114849"/>
        <move id="rleg2" angle="-43.24582577114849"/>
        <move id="lleg3" angle="-2.6439496023204825"/>
        <move id="rleg3" angle="-2.6439496023204825"/>
        <move id="lleg4" angle="0.719068654842971"/>
        <move id="rleg4" angle="0.719068654842971"/>
        <move id="lleg5" angle="12.581060105960013"/>
        <move id="rleg5" angle="12.581060105960013"/>
        <move id="lleg6" angle="-5.482309196732473"/>
        <move id="rleg6" angle="5.482309196732473"/>
        <move id="larm1" angle="-14.03175824925799"/>
        <move id="rarm1" angle="-14.03175824925799"/>
        <move id="larm2" angle="7.670562651188757"/>
        <move id="rarm2" angle="-7.670562651188757"/>
        <move id="larm3" angle="-118.70253420630978"/>
        <move id="rarm3" angle="118.70253420630978"/>
        <move id="larm4" angle="-49.30082272981183"/>
        <move id="rarm4" angle="49.30082272981183"/>
    </slot>
</behavior>
