<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.13626967635356935">
        <move id="2" angle="-13.602699540385574"/>
        <move id="3" angle="-13.602699540385574"/>
        <move id="4" angle="35.98084879636101"/>
        <move id="5" angle="35.98084879636101"/>
        <move id="6" angle="5.015139541437119"/>
        <move id="7" angle="5.015139541437119"/>
        <move id="8" angle="-23.053989755296172"/>
        <move id="9" angle="-23.053989755296172"/>
        <move id="10" angle="-36.179727808328394"/>
        <move id="11" angle="-36.179727808328394"/>
        <move id="12" angle="-22.961379109696495"/>
        <move id="13" angle="-22.961379109696495"/>
        <move id="14" angle="-116.03021730940308"/>
        <move id="15" angle="-116.03021730940308"/>
        <move id="16" angle="84.89915418982534"/>
        <move id="17" angle="84.89915418982534"/>
        <move id="18" angle="39.93111768813441"/>
        <move id="19" angle="39.93111768813441"/>
        <move id="20" angle="38.659981232997694"/>
        <move id="21" angle="38.659981232997694"/>
    </slot>
    <slot delta="0.09468675136020455">
        <move id="2" angle="-58.791649972693094"/>
        <move id="3" angle="-58.791649972693094"/>
        <move id="4" angle="12.10977817377429"/>
        <move id="5" angle="12.10977817377429"/>
        <move id="6" angle="79.17795783431053"/>
        <move id="7" angle="79.17795783431053"/>
        <move id="8" angle="-48.274097616489975"/>
        <move id="9" angle="-48.274097616489975"/>
        <move id="10" angle="70.1816686849632"/>
        <move id="11" angle="70.1816686849632"/>
        <move id="12" angle="-24.664325279984574"/>
        <move id="13" angle="-24.664325279984574"/>
        <move id="14" angle="60.104921246002704"/>
        <move id="15" angle="60.104921246002704"/>
        <move id="16" angle="93.62198263355315"/>
        <move id="17" angle="93.62198263355315"/>
        <move id="18" angle="-45.22172143085226"/>
        <move id="19" angle="-45.22172143085226"/>
        <move id="20" angle="30.933328161585308"/>
        <move id="21" angle="30.933328161585308"/>
    </slot>
    <slot delta="0.24254061800756013">
        <move id="2" angle="-51.546656225473384"/>
        <move id="3" angle="-51.546656225473384"/>
        <move id="4" angle="43.38733716769069"/>
        <move id="5" angle="43.38733716769069"/>
        <move id="6" angle="16.099362875179704"/>
        <move id="7" angle="16.099362875179704"/>
        <move id="8" angle="-65.75622265620697"/>
        <move id="9" angle="-65.75622265620697"/>
        <move id="10" angle="73.73191771045053"/>
        <move id="11" angle="73.73191771045053"/>
        <move id="12" angle="20.35754451853298"/>
        <move id="13" angle="20.35754451853298"/>
        <move id="14" angle="-37.721037993314155"/>
        <move id="15" angle="-37.721037993314155"/>
        <move id="16" angle="16.485750147104856"/>
        <move id="17" angle="16.485750147104856"/>
        <move id="18" angle="65.35291703666006"/>
        <move id="19" angle="65.35291703666006"/>
        <move id="20" angle="89.15080942329169"/>
        <move id="21" angle="89.15080942329169"/>
    </slot>
    <slot delta="0.40594226630214525">
        <move id="2" angle="-50.675248135005646"/>
        <move id="3" angle="-50.675248135005646"/>
        <move id="4" angle="-19.453053216788103"/>
        <move id="5" angle="-19.453053216788103"/>
        <move id="6" angle="95.13584048141388"/>
        <move id="7" angle="95.13584048141388"/>
        <move id="8" angle="-6.181898558334002"/>
        <move id="9" angle="-6.181898558334002"/>
        <move id="10" angle="-8.546188148743042"/>
        <move id="11" angle="-8.546188148743042"/>
        <move id="12" angle="-32.966625759213386"/>
        <move id="13" angle="-32.966625759213386"/>
        <move id="14" angle="77.21467565226031"/>
        <move id="15" angle="77.21467565226031"/>
        <move id="16" angle="71.35306741174703"/>
        <move id="17" angle="71.35306741174703"/>
        <move id="18" angle="-1.498660231894051"/>
        <move id="19" angle="-1.498660231894051"/>
        <move id="20" angle="0.8791734233072717"/>
        <move id="21" angle="0.8791734233072717"/>
    </slot>
    <slot delta="0.19328845596803354">
        <move id="2" angle="-35.72438876711534"/>
        <move id="3" angle="-35.72438876711534"/>
        <move id="4" angle="44.984035307546606"/>
        <move id="5" angle="44.984035307546606"/>
        <move id="6" angle="48.58617764131406"/>
        <move id="7" angle="48.58617764131406"/>
        <move id="8" angle="-127.75128562313755"/>
        <move id="9" angle="-127.75128562313755"/>
        <move id="10" angle="13.727776027366573"/>
        <move id="11" angle="13.727776027366573"/>
        <move id="12" angle="-42.440615685019964"/>
        <move id="13" angle="-42.440615685019964"/>
        <move id="14" angle="-62.006355145451344"/>
        <move id="15" angle="-62.006355145451344"/>
        <move id="16" angle="85.83748292259408"/>
        <move id="17" angle="85.83748292259408"/>
        <move id="18" angle="55.83516262449584"/>
        <move id="19" angle="55.83516262449584"/>
        <move id="20" angle="0.23384034269180276"/>
        <move id="21" angle="0.23384034269180276"/>
    </slot>
</behavior>
