<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="mujoco" task.fall="front" task.start="fall" task.after_pose="zero" task.after_move="harmonised" sim.ball_robot_erp="0.0678" sim.ball_robot_cfm="0.00459" sim.ball_robot_slip="0.0282" sim.ball_robot_bounce="0.846" sim.ground_robot_erp="0.4" sim.ground_robot_cfm="0.0001" sim.ground_robot_slip="0.005" behaviour.profile="sinusoidal">
    <slot delta="0.1303122345374738">
        <move id="lleg1" angle="-17.930746437199076"/>
        <move id="rleg1" angle="-17.930746437199076"/>
        <move id="lleg2" angle="39.11842951980707"/>
        <move id="rleg2" angle="-39.11842951980707"/>
        <move id="lleg3" angle="9.880396465213394"/>
        <move id="rleg3" angle="9.880396465213394"/>
        <move id="lleg4" angle="-24.985813932356464"/>
        <move id="rleg4" angle="-24.985813932356464"/>
        <move id="lleg5" angle="-24.692069103101506"/>
        <move id="rleg5" angle="-24.692069103101506"/>
        <move id="lleg6" angle="-17.52959613232176"/>
        <move id="rleg6" angle="17.52959613232176"/>
        <move id="larm1" angle="-111.7174013009497"/>
        <move id="rarm1" angle="-111.7174013009497"/>
        <move id="larm2" angle="92.45203371131588"/>
        <move id="rarm2" angle="-92.45203371131588"/>
        <move id="larm3" angle="-32.584637599181484"/>
        <move id="rarm3" angle="32.584637599181484"/>
        <move id="larm4" angle="-32.801859423678096"/>
        <move id="rarm4" angle="32.801859423678096"/>
    </slot>
    <slot delta="0.09133895937283784">
        <move id="lleg1" angle="-50.82453455606209"/>
        <move id="rleg1" angle="-50.82453455606209"/>
        <move id="lleg2" angle="30.89171305102723"/>
        <move id="rleg2" angle="-30.89171305102723"/>
        <move id="lleg3" angle="92.27301005766479"/>
        <move id="rleg3" angle="92.27301005766479"/>
        <move id="lleg4" angle="-54.7458275900361"/>
        <move id="rleg4" angle="-54.7458275900361"/>
        <move id="lleg5" angle="65.85439837797749"/>
        <move id="rleg5" angle="65.85439837797749"/>
        <move id="lleg6" angle="-27.86150640213813"/>
        <move id="rleg6" angle="27.86150640213813"/>
        <move id="larm1" angle="43.2555598633405"/>
        <move id="rarm1" angle="43.2555598633405"/>
        <move id="larm2" angle="94.99994931916216"/>
        <move id="rarm2" angle="-94.99994931916216"/>
        <move id="larm3" angle="50.943861675776034"/>
        <move id="rarm3" angle="-50.943861675776034"/>
        <move id="larm4" angle="-35.107141288385"/>
        <move id="rarm4" angle="35.107141288385"/>
    </slot>
    <slot delta="0.06043774345722398">
        <move id="lleg1" angle="-41.30881631741155"/>
        <move id="rleg1" angle="-41.30881631741155"/>
        <move id="lleg2" angle="44.992316462839725"/>
        <move id="rleg2" angle="-44.992316462839725"/>
        <move id="lleg3" angle="28.339738541864353"/>
        <move id="rleg3" angle="28.339738541864353"/>
        <move id="lleg4" angle="-79.64376278509013"/>
        <move id="rleg4" angle="-79.64376278509013"/>
        <move id="lleg5" angle="67.59723158991301"/>
        <move id="rleg5" angle="67.59723158991301"/>
        <move id="lleg6" angle="12.870995484836039"/>
        <move id="rleg6" angle="-12.870995484836039"/>
        <move id="larm1" angle="-29.35542601564501"/>
        <move id="rarm1" angle="-29.35542601564501"/>
        <move id="larm2" angle="29.86714163362311"/>
        <move id="rarm2" angle="-29.86714163362311"/>
        <move id="larm3" angle="-84.8851130861119"/>
        <move id="rarm3" angle="84.8851130861119"/>
        <move id="larm4" angle="-83.63702729028157"/>
        <move id="rarm4" angle="83.63702729028157"/>
    </slot>
    <slot delta="0.3301552656499602">
        <move id="lleg1" angle="-57.839843657092"/>
        <move id="rleg1" angle="-57.839843657092"/>
        <move id="lleg2" angle="-18.424690429643057"/>
        <move id="rleg2" angle="18.424690429643057"/>
        <move id="lleg3" angle="87.89770928894774"/>
        <move id="rleg3" angle="87.89770928894774"/>
        <move id="lleg4" angle="-8.984132155016422"/>
        <move id="rleg4" angle="-8.984132155016422"/>
        <move id="lleg5" angle="-11.271953199177556"/>
        <move id="rleg5" angle="-11.271953199177556"/>
        <move id="lleg6" angle="-36.25573660209204"/>
        <move id="rleg6" angle="36.25573660209204"/>
        <move id="larm1" angle="61.95500165019425"/>
        <move id="rarm1" angle="61.95500165019425"/>
        <move id="larm2" angle="72.38022030194983"/>
        <move id="rarm2" angle="-72.38022030194983"/>
        <move id="larm3" angle="-6.739848085478894"/>
        <move id="rarm3" angle="6.739848085478894"/>
        <move id="larm4" angle="-0.7685596965334653"/>
        <move id="rarm4" angle="0.7685596965334653"/>
    </slot>
    <slot delta="0.13244110372364418">
        <move id="lleg1" angle="-50.94198648250796"/>
        <move id="rleg1" angle="-50.94198648250796"/>
        <move id="lleg2" angle="44.11117141187445"/>
        <move id="rleg2" angle="-44.11117141187445"/>
        <move id="lleg3" angle="56.77037267463246"/>
        <move id="rleg3" angle="56.77037267463246"/>
        <move id="lleg4" angle="-129.53499792983052"/>
        <move id="rleg4" angle="-129.53499792983052"/>
        <move id="lleg5" angle="4.202272857256032"/>
        <move id="rleg5" angle="4.202272857256032"/>
        <move id="lleg6" angle="-38.50849507403687"/>
        <move id="rleg6" angle="38.50849507403687"/>
        <move id="larm1" angle="-80.4384161273957"/>
        <move id="rarm1" angle="-80.4384161273957"/>
        <move id="larm2" angle="90.8333577813987"/>
        <move id="rarm2" angle="-90.8333577813987"/>
        <move id="larm3" angle="-45.45907576691734"/>
        <move id="rarm3" angle="45.45907576691734"/>
        <move id="larm4" angle="-2.256116185590109"/>
        <move id="rarm4" angle="2.256116185590109"/>
    </slot>
</behavior>
