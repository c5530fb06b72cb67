<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="246.3668068488165" sim.kd_legs="6.714188963975223" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.05535698582587588">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="21.905310096528034"/>
        <move id="laj2" angle="-88.27554044917905"/>
        <move id="laj3" angle="-127.39630911447621"/>
        <move id="laj4" angle="-62.52233758295375"/>
        <move id="raj1" angle="40.60005504990014"/>
        <move id="raj2" angle="80.92529894820012"/>
        <move id="raj3" angle="-34.231032856511554"/>
        <move id="raj4" angle="11.898404565013344"/>
        <move id="tj1" angle="34.64488001769269"/>
        <move id="llj1" angle="-57.172322755726114"/>
        <move id="llj2" angle="1.8761317045429031"/>
        <move id="llj3" angle="-24.538075032460767"/>
        <move id="llj4" angle="77.88664630145288"/>
        <move id="llj5" angle="-29.56145907301729"/>
        <move id="llj6" angle="-23.304812360684526"/>
        <move id="rlj1" angle="-19.91937253951407"/>
        <move id="rlj2" angle="-17.91471050319376"/>
        <move id="rlj3" angle="-40.77319192357634"/>
        <move id="rlj4" angle="20.15898298999853"/>
        <move id="rlj5" angle="16.945142210930804"/>
        <move id="rlj6" angle="-4.533554830831552"/>
    </slot>
    <slot delta="0.04432119087469073">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-10.060060667652905"/>
        <move id="laj2" angle="-99.00640252851807"/>
        <move id="laj3" angle="-14.24528601000928"/>
        <move id="laj4" angle="-4.857005904613722"/>
        <move id="raj1" angle="52.768722012449295"/>
        <move id="raj2" angle="61.150774625797546"/>
        <move id="raj3" angle="16.31599335262655"/>
        <move id="raj4" angle="9.581724380403845"/>
        <move id="tj1" angle="-8.536441984859358"/>
        <move id="llj1" angle="-61.86149077673868"/>
        <move id="llj2" angle="28.238352817110865"/>
        <move id="llj3" angle="50.66343786454689"/>
        <move id="llj4" angle="124.5379924574344"/>
        <move id="llj5" angle="16.63919298104023"/>
        <move id="llj6" angle="12.368001350977096"/>
        <move id="rlj1" angle="48.09904071198152"/>
        <move id="rlj2" angle="-57.74002685536558"/>
        <move id="rlj3" angle="12.860114136593829"/>
        <move id="rlj4" angle="35.69271284628784"/>
        <move id="rlj5" angle="12.333570661232528"/>
        <move id="rlj6" angle="15.804238391834325"/>
    </slot>
    <slot delta="0.07560422302198658">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-7.060497393534092"/>
        <move id="laj2" angle="-58.238345475668645"/>
        <move id="laj3" angle="-1.8407977028397298"/>
        <move id="laj4" angle="-63.576601716659646"/>
        <move id="raj1" angle="-18.13055942547063"/>
        <move id="raj2" angle="31.938404302179514"/>
        <move id="raj3" angle="-24.023438139071303"/>
        <move id="raj4" angle="17.72784040646108"/>
        <move id="tj1" angle="-0.22401682421210012"/>
        <move id="llj1" angle="66.6590067211296"/>
        <move id="llj2" angle="24.404415908096958"/>
        <move id="llj3" angle="-50.67667610824578"/>
        <move id="llj4" angle="0.0290131517352444"/>
        <move id="llj5" angle="-0.7176521007382917"/>
        <move id="llj6" angle="-9.913619824696264"/>
        <move id="rlj1" angle="2.296417565922866"/>
        <move id="rlj2" angle="-27.560810878968027"/>
        <move id="rlj3" angle="-7.9876157959370815"/>
        <move id="rlj4" angle="66.60256908107476"/>
        <move id="rlj5" angle="19.60870131057652"/>
        <move id="rlj6" angle="6.8572054858730525"/>
    </slot>
    <slot delta="0.08238075751826177">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="-18.74304632016367"/>
        <move id="laj2" angle="-94.48055121290396"/>
        <move id="laj3" angle="27.506330363878355"/>
        <move id="laj4" angle="-42.81831822320678"/>
        <move id="raj1" angle="53.94502201925194"/>
        <move id="raj2" angle="-3.5254501565031404"/>
        <move id="raj3" angle="-3.2959322480543776"/>
        <move id="raj4" angle="5.908090878167155"/>
        <move id="tj1" angle="-25.288426612215297"/>
        <move id="llj1" angle="-64.31338031348977"/>
        <move id="llj2" angle="8.57797957055222"/>
        <move id="llj3" angle="7.369664690494261"/>
        <move id="llj4" angle="22.094439860576525"/>
        <move id="llj5" angle="-29.53092821054081"/>
        <move id="llj6" angle="-6.349729883771026"/>
        <move id="rlj1" angle="-102.15576915913793"/>
        <move id="rlj2" angle="10.55460101247025"/>
        <move id="rlj3" angle="-28.28271650623356"/>
        <move id="rlj4" angle="55.38846395938469"/>
        <move id="rlj5" angle="-22.19151631531861"/>
        <move id="rlj6" angle="-24.61318514399684"/>
    </slot>
</behavior>
