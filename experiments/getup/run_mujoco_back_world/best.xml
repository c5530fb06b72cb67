<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.4646255891573746">
        <move id="lleg1" angle="-28.83628473146929"/>
        <move id="rleg1" angle="-28.83628473146929"/>
        <move id="lleg2" angle="31.666337256971584"/>
        <move id="rleg2" angle="-31.666337256971584"/>
        <move id="lleg3" angle="47.368859533835256"/>
        <move id="rleg3" angle="47.368859533835256"/>
        <move id="lleg4" angle="0.9745761924613099"/>
        <move id="rleg4" angle="0.9745761924613099"/>
        <move id="lleg5" angle="35.638324058098235"/>
        <move id="rleg5" angle="35.638324058098235"/>
        <move id="lleg6" angle="-5.22861651891543"/>
        <move id="rleg6" angle="5.22861651891543"/>
        <move id="larm1" angle="105.53813471176926"/>
        <move id="rarm1" angle="105.53813471176926"/>
        <move id="larm2" angle="39.31407474401144"/>
        <move id="rarm2" angle="-39.31407474401144"/>
        <move id="larm3" angle="44.52923352542979"/>
        <move id="rarm3" angle="-44.52923352542979"/>
        <move id="larm4" angle="-76.5716890074959"/>
        <move id="rarm4" angle="76.5716890074959"/>
    </slot>
    <slot delta="0.3005740627601148">
        <move id="lleg1" angle="-74.53018631683236"/>
        <move id="rleg1" angle="-74.53018631683236"/>
        <move id="lleg2" angle="44.839990181821236"/>
        <move id="rleg2" angle="-44.839990181821236"/>
        <move id="lleg3" angle="64.76359255535418"/>
        <move id="rleg3" angle="64.76359255535418"/>
        <move id="lleg4" angle="-0.4696802265341091"/>
        <move id="rleg4" angle="-0.4696802265341091"/>
        <move id="lleg5" angle="-2.0598915168259566"/>
        <move id="rleg5" angle="-2.0598915168259566"/>
        <move id="lleg6" angle="-9.798158573298572"/>
        <move id="rleg6" angle="9.798158573298572"/>
        <move id="larm1" angle="-13.57067745117692"/>
        <move id="rarm1" angle="-13.57067745117692"/>
        <move id="larm2" angle="35.61274804123239"/>
        <move id="rarm2" angle="-35.61274804123239"/>
        <move id="larm3" angle="7.182044909398726"/>
        <move id="rarm3" angle="-7.182044909398726"/>
        <move id="larm4" angle="-50.656994681898496"/>
        <move id="rarm4" angle="50.656994681898496"/>
    </slot>
    <slot delta="0.20524215065538234">
        <move id="lleg1" angle="-89.40928783360656"/>
        <move id="rleg1" angle="-89.40928783360656"/>
        <move id="lleg2" angle="15.059344503678087"/>
        <move id="rleg2" angle="-15.059344503678087"/>
        <move id="lleg3" angle="69.71964481248966"/>
        <move id="rleg3" angle="69.71964481248966"/>
        <move id="lleg4" angle="-121.66933753552529"/>
        <move id="rleg4" angle="-121.66933753552529"/>
        <move id="lleg5" angle="-30.18968587315225"/>
        <move id="rleg5" angle="-30.18968587315225"/>
        <move id="lleg6" angle="14.994715626902249"/>
        <move id="rleg6" angle="-14.994715626902249"/>
        <move id="larm1" angle="43.06655057798194"/>
        <move id="rarm1" angle="43.06655057798194"/>
        <move id="larm2" angle="30.621516740089497"/>
        <move id="rarm2" angle="-30.621516740089497"/>
        <move id="larm3" angle="4.283755496275909"/>
        <move id="rarm3" angle="-4.283755496275909"/>
        <move id="larm4" angle="-41.09828632471357"/>
        <move id="rarm4" angle="41.09828632471357"/>
    </slot>
    <slot delta="0.06785412290352123">
        <move id="lleg1" angle="-76.02748312828133"/>
        <move id="rleg1" angle="-76.02748312828133"/>
        <move id="lleg2" angle="44.95108940914801"/>
        <move id="rleg2" angle="-44.95108940914801"/>
        <move id="lleg3" angle="27.24577968948701"/>
        <move id="rleg3" angle="27.24577968948701"/>
        <move id="lleg4" angle="-70.73358058843894"/>
        <move id="rleg4" angle="-70.73358058843894"/>
        <move id="lleg5" angle="-15.78076355483234"/>
        <move id="rleg5" angle="-15.78076355483234"/>
        <move id="lleg6" angle="-25.50791881742616"/>
        <move id="rleg6" angle="25.50791881742616"/>
        <move id="larm1" angle="116.28689968607372"/>
        <move id="rarm1" angle="116.28689968607372"/>
        <move id="larm2" angle="29.123040739258467"/>
        <move id="rarm2" angle="-29.123040739258467"/>
        <move id="larm3" angle="58.52153498182419"/>
        <move id="rarm3" angle="-58.52153498182419"/>
        <move id="larm4" angle="-44.063343283179265"/>
        <move id="rarm4" angle="44.063343283179265"/>
    </slot>
    <slot delta="0.2155581603957711">
        <move id="lleg1" angle="-3.9258829023310415"/>
        <move id="rleg1" angle="-3.9258829023310415"/>
        <move id="lleg2" angle="18.053856228818738"/>
        <move id="rleg2" angle="-18.053856228818738"/>
        <move id="lleg3" angle="9.510840628323347"/>
        <move id="rleg3" angle="9.510840628323347"/>
        <move id="lleg4" angle="-38.58182974899393"/>
        <move id="rleg4" angle="-38.58182974899393"/>
        <move id="lleg5" angle="18.067837766741416"/>
        <move id="rleg5" angle="18.067837766741416"/>
        <move id="lleg6" angle="-22.037082657286607"/>
        <move id="rleg6" angle="22.037082657286607"/>
        <move id="larm1" angle="-8.037217082350633"/>
        <move id="rarm1" angle="-8.037217082350633"/>
        <move id="larm2" angle="59.20199721114383"/>
        <move id="rarm2" angle="-59.20199721114383"/>
        <move id="larm3" angle="84.75378001278577"/>
        <move id="rarm3" angle="-84.75378001278577"/>
        <move id="larm4" angle="-54.16551433991083"/>
        <move id="rarm4" angle="54.16551433991083"/>
    </slot>
</behavior>
