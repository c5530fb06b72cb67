<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.4533171578948179">
        <move id="2" angle="-17.89218289105264"/>
        <move id="3" angle="-17.89218289105264"/>
        <move id="4" angle="10.251809911741816"/>
        <move id="5" angle="10.251809911741816"/>
        <move id="6" angle="68.3984583609457"/>
        <move id="7" angle="68.3984583609457"/>
        <move id="8" angle="0.8309289461106744"/>
        <move id="9" angle="0.8309289461106744"/>
        <move id="10" angle="62.761313959376565"/>
        <move id="11" angle="62.761313959376565"/>
        <move id="12" angle="-26.863808635083682"/>
        <move id="13" angle="-26.863808635083682"/>
        <move id="14" angle="36.81531131560699"/>
        <move id="15" angle="36.81531131560699"/>
        <move id="16" angle="68.61857089204634"/>
        <move id="17" angle="68.61857089204634"/>
        <move id="18" angle="-28.927897656773283"/>
        <move id="19" angle="-28.927897656773283"/>
        <move id="20" angle="50.24513976515602"/>
        <move id="21" angle="50.24513976515602"/>
    </slot>
    <slot delta="0.1359676228936359">
        <move id="2" angle="-64.57372513369448"/>
        <move id="3" angle="-64.57372513369448"/>
        <move id="4" angle="44.127641052509205"/>
        <move id="5" angle="44.127641052509205"/>
        <move id="6" angle="60.867252972077296"/>
        <move id="7" angle="60.867252972077296"/>
        <move id="8" angle="-22.307150602742652"/>
        <move id="9" angle="-22.307150602742652"/>
        <move id="10" angle="4.192982116162646"/>
        <move id="11" angle="4.192982116162646"/>
        <move id="12" angle="-16.431523705719833"/>
        <move id="13" angle="-16.431523705719833"/>
        <move id="14" angle="7.396765428882901"/>
        <move id="15" angle="7.396765428882901"/>
        <move id="16" angle="41.242811999036235"/>
        <move id="17" angle="41.242811999036235"/>
        <move id="18" angle="36.99510331906967"/>
        <move id="19" angle="36.99510331906967"/>
        <move id="20" angle="87.30951338766072"/>
        <move id="21" angle="87.30951338766072"/>
    </slot>
    <slot delta="0.06204295781199316">
        <move id="2" angle="-89.99957331675205"/>
        <move id="3" angle="-89.99957331675205"/>
        <move id="4" angle="30.785931193538303"/>
        <move id="5" angle="30.785931193538303"/>
        <move id="6" angle="73.49878766652097"/>
        <move id="7" angle="73.49878766652097"/>
        <move id="8" angle="-118.05788265895902"/>
        <move id="9" angle="-118.05788265895902"/>
        <move id="10" angle="-7.532295788596329"/>
        <move id="11" angle="-7.532295788596329"/>
        <move id="12" angle="-9.363091829729541"/>
        <move id="13" angle="-9.363091829729541"/>
        <move id="14" angle="98.79421449286083"/>
        <move id="15" angle="98.79421449286083"/>
        <move id="16" angle="17.762975741687516"/>
        <move id="17" angle="17.762975741687516"/>
        <move id="18" angle="20.25793480319348"/>
        <move id="19" angle="20.25793480319348"/>
        <move id="20" angle="1.1796942081602992"/>
        <move id="21" angle="1.1796942081602992"/>
    </slot>
    <slot delta="0.0634540932611339">
        <move id="2" angle="-65.1832037527787"/>
        <move id="3" angle="-65.1832037527787"/>
        <move id="4" angle="39.355567657570504"/>
        <move id="5" angle="39.355567657570504"/>
        <move id="6" angle="40.49537850081296"/>
        <move id="7" angle="40.49537850081296"/>
        <move id="8" angle="-71.75272407682232"/>
        <move id="9" angle="-71.75272407682232"/>
        <move id="10" angle="-17.62542144223856"/>
        <move id="11" angle="-17.62542144223856"/>
        <move id="12" angle="-41.48723045046006"/>
        <move id="13" angle="-41.48723045046006"/>
        <move id="14" angle="111.63674313904586"/>
        <move id="15" angle="111.63674313904586"/>
        <move id="16" angle="78.3834297648542"/>
        <move id="17" angle="78.3834297648542"/>
        <move id="18" angle="-103.32453768081548"/>
        <move id="19" angle="-103.32453768081548"/>
        <move id="20" angle="24.11275575205744"/>
        <move id="21" angle="24.11275575205744"/>
    </slot>
    <slot delta="0.3522885328124128">
        <move id="2" angle="-22.763057074199125"/>
        <move id="3" angle="-22.763057074199125"/>
        <move id="4" angle="11.984550524560525"/>
        <move id="5" angle="11.984550524560525"/>
        <move id="6" angle="14.080528504278085"/>
        <move id="7" angle="14.080528504278085"/>
        <move id="8" angle="-37.616763397937476"/>
        <move id="9" angle="-37.616763397937476"/>
        <move id="10" angle="3.757635908880836"/>
        <move id="11" angle="3.757635908880836"/>
        <move id="12" angle="-15.320531248589624"/>
        <move id="13" angle="-15.320531248589624"/>
        <move id="14" angle="9.653046720149476"/>
        <move id="15" angle="9.653046720149476"/>
        <move id="16" angle="63.83865116842806"/>
        <move id="17" angle="63.83865116842806"/>
        <move id="18" angle="72.49358666387909"/>
        <move id="19" angle="72.49358666387909"/>
        <move id="20" angle="76.98811744841389"/>
        <move id="21" angle="76.98811744841389"/>
    </slot>
</behavior>
