<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.48325959187226414">
        <move id="2" angle="-21.287903146380494"/>
        <move id="3" angle="-21.287903146380494"/>
        <move id="4" angle="19.89811528242361"/>
        <move id="5" angle="19.89811528242361"/>
        <move id="6" angle="61.887949017208825"/>
        <move id="7" angle="61.887949017208825"/>
        <move id="8" angle="-4.325074268284133"/>
        <move id="9" angle="-4.325074268284133"/>
        <move id="10" angle="38.20125621193074"/>
        <move id="11" angle="38.20125621193074"/>
        <move id="12" angle="4.123588669714152"/>
        <move id="13" angle="4.123588669714152"/>
        <move id="14" angle="89.01626788567927"/>
        <move id="15" angle="89.01626788567927"/>
        <move id="16" angle="50.21832716301121"/>
        <move id="17" angle="50.21832716301121"/>
        <move id="18" angle="-43.20885928922778"/>
        <move id="19" angle="-43.20885928922778"/>
        <move id="20" angle="86.61313221037629"/>
        <move id="21" angle="86.61313221037629"/>
    </slot>
    <slot delta="0.11562308246153113">
        <move id="2" angle="-88.28142074712336"/>
        <move id="3" angle="-88.28142074712336"/>
        <move id="4" angle="34.430318387924146"/>
        <move id="5" angle="34.430318387924146"/>
        <move id="6" angle="58.7218134516817"/>
        <move id="7" angle="58.7218134516817"/>
        <move id="8" angle="-0.3074251174014897"/>
        <move id="9" angle="-0.3074251174014897"/>
        <move id="10" angle="-21.039280694795224"/>
        <move id="11" angle="-21.039280694795224"/>
        <move id="12" angle="3.9303950496876965"/>
        <move id="13" angle="3.9303950496876965"/>
        <move id="14" angle="-31.107449923526243"/>
        <move id="15" angle="-31.107449923526243"/>
        <move id="16" angle="45.31609105354124"/>
        <move id="17" angle="45.31609105354124"/>
        <move id="18" angle="-17.767101939246064"/>
        <move id="19" angle="-17.767101939246064"/>
        <move id="20" angle="65.79082109312859"/>
        <move id="21" angle="65.79082109312859"/>
    </slot>
    <slot delta="0.1618869690081512">
        <move id="2" angle="-89.38901698546726"/>
        <move id="3" angle="-89.38901698546726"/>
        <move id="4" angle="21.47547794118589"/>
        <move id="5" angle="21.47547794118589"/>
        <move id="6" angle="65.53189341718502"/>
        <move id="7" angle="65.53189341718502"/>
        <move id="8" angle="-120.28408386205078"/>
        <move id="9" angle="-120.28408386205078"/>
        <move id="10" angle="-35.053261998650896"/>
        <move id="11" angle="-35.053261998650896"/>
        <move id="12" angle="8.531190721075568"/>
        <move id="13" angle="8.531190721075568"/>
        <move id="14" angle="40.221692893529514"/>
        <move id="15" angle="40.221692893529514"/>
        <move id="16" angle="28.618357269019075"/>
        <move id="17" angle="28.618357269019075"/>
        <move id="18" angle="9.52061281870959"/>
        <move id="19" angle="9.52061281870959"/>
        <move id="20" angle="47.97378665397808"/>
        <move id="21" angle="47.97378665397808"/>
    </slot>
    <slot delta="0.19862287016756364">
        <move id="2" angle="-65.72789808772954"/>
        <move id="3" angle="-65.72789808772954"/>
        <move id="4" angle="40.39621817684205"/>
        <move id="5" angle="40.39621817684205"/>
        <move id="6" angle="23.886663583195688"/>
        <move id="7" angle="23.886663583195688"/>
        <move id="8" angle="-63.60684776162701"/>
        <move id="9" angle="-63.60684776162701"/>
        <move id="10" angle="-2.4383214036221474"/>
        <move id="11" angle="-2.4383214036221474"/>
        <move id="12" angle="-13.17232213611313"/>
        <move id="13" angle="-13.17232213611313"/>
        <move id="14" angle="106.64677466436096"/>
        <move id="15" angle="106.64677466436096"/>
        <move id="16" angle="46.27874757630585"/>
        <move id="17" angle="46.27874757630585"/>
        <move id="18" angle="-45.63291879707084"/>
        <move id="19" angle="-45.63291879707084"/>
        <move id="20" angle="67.93783229380239"/>
        <move id="21" angle="67.93783229380239"/>
    </slot>
    <slot delta="0.06723537432680018">
        <move id="2" angle="0.9960913192460126"/>
        <move id="3" angle="0.9960913192460126"/>
        <move id="4" angle="11.991435837101477"/>
        <move id="5" angle="11.991435837101477"/>
        <move id="6" angle="11.80723969135299"/>
        <move id="7" angle="11.80723969135299"/>
        <move id="8" angle="-60.77631473021163"/>
        <move id="9" angle="-60.77631473021163"/>
        <move id="10" angle="11.701703676507158"/>
        <move id="11" angle="11.701703676507158"/>
        <move id="12" angle="-35.720157145920055"/>
        <move id="13" angle="-35.720157145920055"/>
        <move id="14" angle="12.355216873732115"/>
        <move id="15" angle="12.355216873732115"/>
        <move id="16" angle="60.35523360876188"/>
        <move id="17" angle="60.35523360876188"/>
        <move id="18" angle="-65.90763238555719"/>
        <move id="19" angle="-65.90763238555719"/>
        <move id="20" angle="46.71411140402868"/>
        <move id="21" angle="46.71411140402868"/>
    </slot>
</behavior>
