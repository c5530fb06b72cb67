<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.38677474040169435">
        <move id="laj1" angle="-187.08419207373004"/>
        <move id="laj2" angle="88.22550477640948"/>
        <move id="laj3" angle="-127.56125980325609"/>
        <move id="laj4" angle="-61.14947262367417"/>
        <move id="raj1" angle="-187.08419207373004"/>
        <move id="raj2" angle="-88.22550477640948"/>
        <move id="raj3" angle="-127.56125980325609"/>
        <move id="raj4" angle="61.14947262367417"/>
        <move id="llj1" angle="-102.0590492040583"/>
        <move id="llj2" angle="31.725727303246217"/>
        <move id="llj3" angle="18.069165028834362"/>
        <move id="llj4" angle="55.77960874326919"/>
        <move id="llj5" angle="9.802434869980829"/>
        <move id="llj6" angle="1.3057702931777477"/>
        <move id="rlj1" angle="-102.0590492040583"/>
        <move id="rlj2" angle="-31.725727303246217"/>
        <move id="rlj3" angle="-18.069165028834362"/>
        <move id="rlj4" angle="55.77960874326919"/>
        <move id="rlj5" angle="9.802434869980829"/>
        <move id="rlj6" angle="-1.3057702931777477"/>
    </slot>
    <slot delta="0.7973702565174594">
        <move id="laj1" angle="-163.66909989561185"/>
        <move id="laj2" angle="51.74388343303687"/>
        <move id="laj3" angle="-104.08925834962791"/>
        <move id="laj4" angle="-0.4158900222687407"/>
        <move id="raj1" angle="-163.66909989561185"/>
        <move id="raj2" angle="-51.74388343303687"/>
        <move id="raj3" angle="-104.08925834962791"/>
        <move id="raj4" angle="0.4158900222687407"/>
        <move id="llj1" angle="-102.82853156218373"/>
        <move id="llj2" angle="-4.908747734893538"/>
        <move id="llj3" angle="-9.782246235022335"/>
        <move id="llj4" angle="30.821861624644356"/>
        <move id="llj5" angle="-25.771807929666615"/>
        <move id="llj6" angle="8.213582094414775"/>
        <move id="rlj1" angle="-102.82853156218373"/>
        <move id="rlj2" angle="4.908747734893538"/>
        <move id="rlj3" angle="9.782246235022335"/>
        <move id="rlj4" angle="30.821861624644356"/>
        <move id="rlj5" angle="-25.771807929666615"/>
        <move id="rlj6" angle="-8.213582094414775"/>
    </slot>
    <slot delta="0.7992903607931756">
        <move id="laj1" angle="-183.32361845118962"/>
        <move id="laj2" angle="15.62186621946681"/>
        <move id="laj3" angle="6.812562981670709"/>
        <move id="laj4" angle="-138.42344998660005"/>
        <move id="raj1" angle="-183.32361845118962"/>
        <move id="raj2" angle="-15.62186621946681"/>
        <move id="raj3" angle="6.812562981670709"/>
        <move id="raj4" angle="138.42344998660005"/>
        <move id="llj1" angle="-101.66959505578525"/>
        <move id="llj2" angle="11.029867211924628"/>
        <move id="llj3" angle="-9.639308026264139"/>
        <move id="llj4" angle="1.733391815223589"/>
        <move id="llj5" angle="-39.77497124201848"/>
        <move id="llj6" angle="5.156346342580552"/>
        <move id="rlj1" angle="-101.66959505578525"/>
        <move id="rlj2" angle="-11.029867211924628"/>
        <move id="rlj3" angle="9.639308026264139"/>
        <move id="rlj4" angle="1.733391815223589"/>
        <move id="rlj5" angle="-39.77497124201848"/>
        <move id="rlj6" angle="-5.156346342580552"/>
    </slot>
    <slot delta="0.7996613705500695">
        <move id="laj1" angle="-185.8958902194619"/>
        <move id="laj2" angle="86.74858276431672"/>
        <move id="laj3" angle="-128.9403759665123"/>
        <move id="laj4" angle="-0.1038968960229738"/>
        <move id="raj1" angle="-185.8958902194619"/>
        <move id="raj2" angle="-86.74858276431672"/>
        <move id="raj3" angle="-128.9403759665123"/>
        <move id="raj4" angle="0.1038968960229738"/>
        <move id="llj1" angle="-81.94615474840529"/>
        <move id="llj2" angle="-11.244712940422493"/>
        <move id="llj3" angle="50.40579691754007"/>
        <move id="llj4" angle="1.5039845856085492"/>
        <move id="llj5" angle="-27.214345119680733"/>
        <move id="llj6" angle="24.64277739288675"/>
        <move id="rlj1" angle="-81.94615474840529"/>
        <move id="rlj2" angle="11.244712940422493"/>
        <move id="rlj3" angle="-50.40579691754007"/>
        <move id="rlj4" angle="1.5039845856085492"/>
        <move id="rlj5" angle="-27.214345119680733"/>
        <move id="rlj6" angle="-24.64277739288675"/>
    </slot>
    <slot delta="0.6917759229358758">
        <move id="laj1" angle="-176.36089076756463"/>
        <move id="laj2" angle="89.53725208977559"/>
        <move id="laj3" angle="-129.3539027737508"/>
        <move id="laj4" angle="-0.4636034847946462"/>
        <move id="raj1" angle="-176.36089076756463"/>
        <move id="raj2" angle="-89.53725208977559"/>
        <move id="raj3" angle="-129.3539027737508"/>
        <move id="raj4" angle="0.4636034847946462"/>
        <move id="llj1" angle="-102.44690692074683"/>
        <move id="llj2" angle="48.01283529596097"/>
        <move id="llj3" angle="-5.885277766894838"/>
        <move id="llj4" angle="59.84126722977677"/>
        <move id="llj5" angle="9.81520658423149"/>
        <move id="llj6" angle="10.897725070165357"/>
        <move id="rlj1" angle="-102.44690692074683"/>
        <move id="rlj2" angle="-48.01283529596097"/>
        <move id="rlj3" angle="5.885277766894838"/>
        <move id="rlj4" angle="59.84126722977677"/>
        <move id="rlj5" angle="9.81520658423149"/>
        <move id="rlj6" angle="-10.897725070165357"/>
    </slot>
</behavior>
