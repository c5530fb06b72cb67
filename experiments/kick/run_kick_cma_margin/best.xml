<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.19899146341145946">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-18.816433063680666"/>
        <move id="rleg1" angle="-4.550848798842377"/>
        <move id="lleg2" angle="40.289032259484785"/>
        <move id="rleg2" angle="14.315508971397247"/>
        <move id="lleg3" angle="9.662331932042356"/>
        <move id="rleg3" angle="80.78764312720594"/>
        <move id="lleg4" angle="-18.917579534496806"/>
        <move id="rleg4" angle="-72.92972143189247"/>
        <move id="lleg5" angle="51.4466063411862"/>
        <move id="rleg5" angle="-3.271195536212961"/>
        <move id="lleg6" angle="3.685293134285545"/>
        <move id="rleg6" angle="18.32343857252908"/>
        <move id="larm1" angle="-82.15351448048146"/>
        <move id="rarm1" angle="-75.4745736434955"/>
        <move id="larm2" angle="18.166678246308"/>
        <move id="rarm2" angle="-45.930223021596376"/>
        <move id="larm3" angle="-47.4598627080279"/>
        <move id="rarm3" angle="45.97938673375669"/>
        <move id="larm4" angle="-31.880276125310324"/>
        <move id="rarm4" angle="10.094851039598431"/>
    </slot>
    <slot delta="0.05194297144942278">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-19.236473716944293"/>
        <move id="rleg1" angle="-48.10660898820639"/>
        <move id="lleg2" angle="-21.28619884241883"/>
        <move id="rleg2" angle="-43.663345936099326"/>
        <move id="lleg3" angle="-2.2326634751459125"/>
        <move id="rleg3" angle="43.94759910282616"/>
        <move id="lleg4" angle="-19.21587901930605"/>
        <move id="rleg4" angle="-42.98695929827034"/>
        <move id="lleg5" angle="14.53312229564165"/>
        <move id="rleg5" angle="-6.854363492129075"/>
        <move id="lleg6" angle="-19.198638649312592"/>
        <move id="rleg6" angle="39.72434555846651"/>
        <move id="larm1" angle="-66.2138528985699"/>
        <move id="rarm1" angle="-108.36112224824005"/>
        <move id="larm2" angle="59.432897951607515"/>
        <move id="rarm2" angle="-5.645420973187676"/>
        <move id="larm3" angle="-57.2960601481294"/>
        <move id="rarm3" angle="83.2659501569232"/>
        <move id="larm4" angle="-1.6042922884802522"/>
        <move id="rarm4" angle="8.876129096386624"/>
    </slot>
    <slot delta="0.10465451662338668">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-20.50895331367093"/>
        <move id="rleg1" angle="-21.05758647349212"/>
        <move id="lleg2" angle="-24.8440898820088"/>
        <move id="rleg2" angle="-36.535818262294086"/>
        <move id="lleg3" angle="-9.12529668181708"/>
        <move id="rleg3" angle="47.20457028930198"/>
        <move id="lleg4" angle="-17.967719540525458"/>
        <move id="rleg4" angle="-26.99952923031425"/>
        <move id="lleg5" angle="-6.752399702063496"/>
        <move id="rleg5" angle="-23.83188848818603"/>
        <move id="lleg6" angle="1.9160673815264389"/>
        <move id="rleg6" angle="4.558262204312271"/>
        <move id="larm1" angle="-64.4796585014955"/>
        <move id="rarm1" angle="-107.75705822505392"/>
        <move id="larm2" angle="35.60387355073045"/>
        <move id="rarm2" angle="-34.50147999089945"/>
        <move id="larm3" angle="-100.37119851418112"/>
        <move id="rarm3" angle="110.96194603631102"/>
        <move id="larm4" angle="-9.48193198249305"/>
        <move id="rarm4" angle="28.232724377307456"/>
    </slot>
</behavior>
