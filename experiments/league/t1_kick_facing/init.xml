<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="182.13181378421933" sim.kd_legs="7.898699559408973" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.04299860672674891">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="25.5583242280456"/>
        <move id="laj2" angle="-89.5457650883393"/>
        <move id="laj3" angle="-123.95692962679001"/>
        <move id="laj4" angle="-68.94494502683936"/>
        <move id="raj1" angle="40.596689691375076"/>
        <move id="raj2" angle="86.34317970330916"/>
        <move id="raj3" angle="-35.48898475172628"/>
        <move id="raj4" angle="17.54117744807007"/>
        <move id="tj1" angle="36.6483457551612"/>
        <move id="llj1" angle="-56.96752562457948"/>
        <move id="llj2" angle="5.85854796168427"/>
        <move id="llj3" angle="-24.10670161030525"/>
        <move id="llj4" angle="77.37709480373691"/>
        <move id="llj5" angle="-30.31040254920349"/>
        <move id="llj6" angle="-24.45325055600469"/>
        <move id="rlj1" angle="-26.002773831721328"/>
        <move id="rlj2" angle="-20.613998441978524"/>
        <move id="rlj3" angle="-47.96149313959438"/>
        <move id="rlj4" angle="16.841780023575637"/>
        <move id="rlj5" angle="19.02337589951121"/>
        <move id="rlj6" angle="-11.110607428008686"/>
    </slot>
    <slot delta="0.045257545901110335">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-19.1744017836386"/>
        <move id="laj2" angle="-99.57485882455107"/>
        <move id="laj3" angle="-15.67881458574228"/>
        <move id="laj4" angle="-15.369697629267563"/>
        <move id="raj1" angle="43.68620307025593"/>
        <move id="raj2" angle="62.175990188158494"/>
        <move id="raj3" angle="15.974398188236265"/>
        <move id="raj4" angle="12.933686405604998"/>
        <move id="tj1" angle="-6.766802874478024"/>
        <move id="llj1" angle="-64.0731546615851"/>
        <move id="llj2" angle="35.828184862039734"/>
        <move id="llj3" angle="48.43180376254762"/>
        <move id="llj4" angle="118.96709748952749"/>
        <move id="llj5" angle="19.828252383208728"/>
        <move id="llj6" angle="16.15152712913602"/>
        <move id="rlj1" angle="45.30635530430638"/>
        <move id="rlj2" angle="-52.44490464631374"/>
        <move id="rlj3" angle="11.584708955446853"/>
        <move id="rlj4" angle="38.035297006736606"/>
        <move id="rlj5" angle="7.4103450055118785"/>
        <move id="rlj6" angle="20.623954916967293"/>
    </slot>
    <slot delta="0.09148157129888591">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-11.34446456493184"/>
        <move id="laj2" angle="-49.90208353854167"/>
        <move id="laj3" angle="-5.312156701355164"/>
        <move id="laj4" angle="-64.45054697795624"/>
        <move id="raj1" angle="-13.602637116681564"/>
        <move id="raj2" angle="41.138955261816584"/>
        <move id="raj3" angle="-24.146985745564876"/>
        <move id="raj4" angle="13.458612576701027"/>
        <move id="tj1" angle="6.907194374832805"/>
        <move id="llj1" angle="64.03801501157793"/>
        <move id="llj2" angle="16.440689749069534"/>
        <move id="llj3" angle="-51.47497246555831"/>
        <move id="llj4" angle="0.9889095228720745"/>
        <move id="llj5" angle="-2.967887744204802"/>
        <move id="llj6" angle="-11.950974334470969"/>
        <move id="rlj1" angle="-0.23507630808585844"/>
        <move id="rlj2" angle="-16.91580603286949"/>
        <move id="rlj3" angle="-1.5074679958257065"/>
        <move id="rlj4" angle="67.44532672260866"/>
        <move id="rlj5" angle="19.992107842654008"/>
        <move id="rlj6" angle="8.194452515765015"/>
    </slot>
    <slot delta="0.09193502426536976">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-22.43359388911074"/>
        <move id="laj2" angle="-98.8211241764975"/>
        <move id="laj3" angle="36.169321758983585"/>
        <move id="laj4" angle="-46.28644578667212"/>
        <move id="raj1" angle="49.32309231806515"/>
        <move id="raj2" angle="-7.947231173460814"/>
        <move id="raj3" angle="-5.731971334449533"/>
        <move id="raj4" angle="6.9707489469876425"/>
        <move id="tj1" angle="-27.129705329298865"/>
        <move id="llj1" angle="-70.70393865075314"/>
        <move id="llj2" angle="15.065444520812797"/>
        <move id="llj3" angle="5.103929297897945"/>
        <move id="llj4" angle="20.328208531090134"/>
        <move id="llj5" angle="-32.240803494734216"/>
        <move id="llj6" angle="-5.324999449388407"/>
        <move id="rlj1" angle="-102.77069082563573"/>
        <move id="rlj2" angle="7.4073456628932846"/>
        <move id="rlj3" angle="-30.143856071539883"/>
        <move id="rlj4" angle="56.69945982837953"/>
        <move id="rlj5" angle="-22.250915277090932"/>
        <move id="rlj6" angle="-24.330930451941"/>
    </slot>
</behavior>
