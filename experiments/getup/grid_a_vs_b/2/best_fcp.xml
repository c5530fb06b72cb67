<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.46125597360289483">
        <move id="2" angle="-24.499466451956067"/>
        <move id="3" angle="-24.499466451956067"/>
        <move id="4" angle="-2.5416730555820237"/>
        <move id="5" angle="-2.5416730555820237"/>
        <move id="6" angle="99.44949177915623"/>
        <move id="7" angle="99.44949177915623"/>
        <move id="8" angle="-15.147421538194024"/>
        <move id="9" angle="-15.147421538194024"/>
        <move id="10" angle="43.647602927633145"/>
        <move id="11" angle="43.647602927633145"/>
        <move id="12" angle="21.041940113232968"/>
        <move id="13" angle="21.041940113232968"/>
        <move id="14" angle="85.56483732989044"/>
        <move id="15" angle="85.56483732989044"/>
        <move id="16" angle="5.902038989627896"/>
        <move id="17" angle="5.902038989627896"/>
        <move id="18" angle="-78.3375329253666"/>
        <move id="19" angle="-78.3375329253666"/>
        <move id="20" angle="30.52082995528503"/>
        <move id="21" angle="30.52082995528503"/>
    </slot>
    <slot delta="0.4888708137852819">
        <move id="2" angle="-84.64803756820945"/>
        <move id="3" angle="-84.64803756820945"/>
        <move id="4" angle="-18.93649933907665"/>
        <move id="5" angle="-18.93649933907665"/>
        <move id="6" angle="47.1069709662667"/>
        <move id="7" angle="47.1069709662667"/>
        <move id="8" angle="-38.00593003731744"/>
        <move id="9" angle="-38.00593003731744"/>
        <move id="10" angle="-25.033632483165796"/>
        <move id="11" angle="-25.033632483165796"/>
        <move id="12" angle="22.064356829087075"/>
        <move id="13" angle="22.064356829087075"/>
        <move id="14" angle="57.05874451090837"/>
        <move id="15" angle="57.05874451090837"/>
        <move id="16" angle="46.57498164907986"/>
        <move id="17" angle="46.57498164907986"/>
        <move id="18" angle="-95.85471219153128"/>
        <move id="19" angle="-95.85471219153128"/>
        <move id="20" angle="6.722459211833751"/>
        <move id="21" angle="6.722459211833751"/>
    </slot>
    <slot delta="0.4710995467011716">
        <move id="2" angle="-60.76885493086843"/>
        <move id="3" angle="-60.76885493086843"/>
        <move id="4" angle="-24.51136240024527"/>
        <move id="5" angle="-24.51136240024527"/>
        <move id="6" angle="63.13869299645164"/>
        <move id="7" angle="63.13869299645164"/>
        <move id="8" angle="-61.06972791530822"/>
        <move id="9" angle="-61.06972791530822"/>
        <move id="10" angle="34.22705336040217"/>
        <move id="11" angle="34.22705336040217"/>
        <move id="12" angle="-25.83309369706749"/>
        <move id="13" angle="-25.83309369706749"/>
        <move id="14" angle="101.96086543989107"/>
        <move id="15" angle="101.96086543989107"/>
        <move id="16" angle="92.7370959582373"/>
        <move id="17" angle="92.7370959582373"/>
        <move id="18" angle="-73.90064469636424"/>
        <move id="19" angle="-73.90064469636424"/>
        <move id="20" angle="47.125414181139206"/>
        <move id="21" angle="47.125414181139206"/>
    </slot>
    <slot delta="0.45338635142707606">
        <move id="2" angle="-78.34900234592365"/>
        <move id="3" angle="-78.34900234592365"/>
        <move id="4" angle="-12.884503440243071"/>
        <move id="5" angle="-12.884503440243071"/>
        <move id="6" angle="93.87294452397434"/>
        <move id="7" angle="93.87294452397434"/>
        <move id="8" angle="-77.05217095807356"/>
        <move id="9" angle="-77.05217095807356"/>
        <move id="10" angle="-44.48321845250428"/>
        <move id="11" angle="-44.48321845250428"/>
        <move id="12" angle="3.6786128448587476"/>
        <move id="13" angle="3.6786128448587476"/>
        <move id="14" angle="-37.997460145946434"/>
        <move id="15" angle="-37.997460145946434"/>
        <move id="16" angle="94.97857292577696"/>
        <move id="17" angle="94.97857292577696"/>
        <move id="18" angle="-119.26493858171953"/>
        <move id="19" angle="-119.26493858171953"/>
        <move id="20" angle="23.90238738651034"/>
        <move id="21" angle="23.90238738651034"/>
    </slot>
    <slot delta="0.27105532415168976">
        <move id="2" angle="-8.622546714994897"/>
        <move id="3" angle="-8.622546714994897"/>
        <move id="4" angle="43.24582577114849"/>
        <move id="5" angle="43.24582577114849"/>
        <move id="6" angle="-2.6439496023204825"/>
        <move id="7" angle="-2.6439496023204825"/>
        <move id="8" angle="0.719068654842971"/>
        <move id="9" angle="0.719068654842971"/>
        <move id="10" angle="12.581060105960013"/>
        <move id="11" angle="12.581060105960013"/>
        <move id="12" angle="-5.482309196732473"/>
        <move id="13" angle="-5.482309196732473"/>
        <move id="14" angle="-14.03175824925799"/>
        <move id="15" angle="-14.03175824925799"/>
        <move id="16" angle="7.670562651188757"/>
        <move id="17" angle="7.670562651188757"/>
        <move id="18" angle="118.70253420630978"/>
        <move id="19" angle="118.70253420630978"/>
        <move id="20" angle="49.30082272981183"/>
        <move id="21" angle="49.30082272981183"/>
    </slot>
</behavior>
