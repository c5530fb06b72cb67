<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="192.02424236461525" sim.kd_legs="9.686743188863955" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.048471614413522116">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="34.79752390089262"/>
        <move id="laj2" angle="-80.69211171705969"/>
        <move id="laj3" angle="-83.45423118256889"/>
        <move id="laj4" angle="-50.862872121589206"/>
        <move id="raj1" angle="51.588972769623155"/>
        <move id="raj2" angle="84.88189740943209"/>
        <move id="raj3" angle="-27.20731711070547"/>
        <move id="raj4" angle="11.77269501136288"/>
        <move id="tj1" angle="56.236153809386124"/>
        <move id="llj1" angle="-49.77249220479063"/>
        <move id="llj2" angle="5.394408484094125"/>
        <move id="llj3" angle="-6.580286366371226"/>
        <move id="llj4" angle="47.03793547352524"/>
        <move id="llj5" angle="-11.06487238842854"/>
        <move id="llj6" angle="-10.85666791775904"/>
        <move id="rlj1" angle="-33.90568142687148"/>
        <move id="rlj2" angle="-28.403590471179612"/>
        <move id="rlj3" angle="-33.35647106086846"/>
        <move id="rlj4" angle="16.519224758918757"/>
        <move id="rlj5" angle="14.953367761385664"/>
        <move id="rlj6" angle="-6.22093081065978"/>
    </slot>
    <slot delta="0.06594245712326141">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-29.26979780621808"/>
        <move id="laj2" angle="-98.74269909558161"/>
        <move id="laj3" angle="-28.23110538143674"/>
        <move id="laj4" angle="-1.0081711616671782"/>
        <move id="raj1" angle="52.03774735487035"/>
        <move id="raj2" angle="27.449637893541265"/>
        <move id="raj3" angle="-15.842041621931287"/>
        <move id="raj4" angle="12.627581765022484"/>
        <move id="tj1" angle="20.64637172896817"/>
        <move id="llj1" angle="-71.39341144327292"/>
        <move id="llj2" angle="43.87954973992852"/>
        <move id="llj3" angle="55.37810505620302"/>
        <move id="llj4" angle="133.51116728349166"/>
        <move id="llj5" angle="14.305784897894846"/>
        <move id="llj6" angle="24.33343578640485"/>
        <move id="rlj1" angle="38.460018042705514"/>
        <move id="rlj2" angle="-47.19609451759866"/>
        <move id="rlj3" angle="39.2692916259803"/>
        <move id="rlj4" angle="43.89359929680026"/>
        <move id="rlj5" angle="-2.2108023726182324"/>
        <move id="rlj6" angle="21.02764859065792"/>
    </slot>
    <slot delta="0.08864929081887114">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-12.45567734024589"/>
        <move id="laj2" angle="-34.79876408226747"/>
        <move id="laj3" angle="-40.50571415300477"/>
        <move id="laj4" angle="-19.713423644560294"/>
        <move id="raj1" angle="8.714460610575799"/>
        <move id="raj2" angle="1.7780521509966807"/>
        <move id="raj3" angle="13.771963188886147"/>
        <move id="raj4" angle="13.670728360975328"/>
        <move id="tj1" angle="28.831430505830212"/>
        <move id="llj1" angle="31.975224281007065"/>
        <move id="llj2" angle="1.0936099568898712"/>
        <move id="llj3" angle="-43.13714758326206"/>
        <move id="llj4" angle="0.20952387521701218"/>
        <move id="llj5" angle="-0.22861852383060466"/>
        <move id="llj6" angle="-15.92957981964693"/>
        <move id="rlj1" angle="-4.528605090873938"/>
        <move id="rlj2" angle="-13.414959881945574"/>
        <move id="rlj3" angle="18.8797880428914"/>
        <move id="rlj4" angle="76.01939969451224"/>
        <move id="rlj5" angle="-5.084264948304984"/>
        <move id="rlj6" angle="12.031474428866687"/>
    </slot>
    <slot delta="0.05377104228429232">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-7.984177687935485"/>
        <move id="laj2" angle="-87.26669185402282"/>
        <move id="laj3" angle="-8.120247814978171"/>
        <move id="laj4" angle="-59.63178188823246"/>
        <move id="raj1" angle="27.44542796637829"/>
        <move id="raj2" angle="-5.7790058737132775"/>
        <move id="raj3" angle="-16.21370023404681"/>
        <move id="raj4" angle="3.8464665172663963"/>
        <move id="tj1" angle="-16.31697963818648"/>
        <move id="llj1" angle="-53.249573598895445"/>
        <move id="llj2" angle="-6.547820989494431"/>
        <move id="llj3" angle="13.272250202984505"/>
        <move id="llj4" angle="0.9408791652834841"/>
        <move id="llj5" angle="-26.907596313878656"/>
        <move id="llj6" angle="-1.5748098356569038"/>
        <move id="rlj1" angle="-65.77791057873159"/>
        <move id="rlj2" angle="-3.5202837008809773"/>
        <move id="rlj3" angle="-20.5075233136574"/>
        <move id="rlj4" angle="35.02797647912713"/>
        <move id="rlj5" angle="-30.320483257238813"/>
        <move id="rlj6" angle="-24.947844919734845"/>
    </slot>
</behavior>
