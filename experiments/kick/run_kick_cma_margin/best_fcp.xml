<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.19899146341145946">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-18.816433063680666"/>
        <move id="3" angle="-4.550848798842377"/>
        <move id="4" angle="40.289032259484785"/>
        <move id="5" angle="-14.315508971397247"/>
        <move id="6" angle="9.662331932042356"/>
        <move id="7" angle="80.78764312720594"/>
        <move id="8" angle="-18.917579534496806"/>
        <move id="9" angle="-72.92972143189247"/>
        <move id="10" angle="51.4466063411862"/>
        <move id="11" angle="-3.271195536212961"/>
        <move id="12" angle="3.685293134285545"/>
        <move id="13" angle="-18.32343857252908"/>
        <move id="14" angle="-82.15351448048146"/>
        <move id="15" angle="-75.4745736434955"/>
        <move id="16" angle="18.166678246308"/>
        <move id="17" angle="45.930223021596376"/>
        <move id="18" angle="47.4598627080279"/>
        <move id="19" angle="45.97938673375669"/>
        <move id="20" angle="31.880276125310324"/>
        <move id="21" angle="10.094851039598431"/>
    </slot>
    <slot delta="0.05194297144942278">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-19.236473716944293"/>
        <move id="3" angle="-48.10660898820639"/>
        <move id="4" angle="-21.28619884241883"/>
        <move id="5" angle="43.663345936099326"/>
        <move id="6" angle="-2.2326634751459125"/>
        <move id="7" angle="43.94759910282616"/>
        <move id="8" angle="-19.21587901930605"/>
        <move id="9" angle="-42.98695929827034"/>
        <move id="10" angle="14.53312229564165"/>
        <move id="11" angle="-6.854363492129075"/>
        <move id="12" angle="-19.198638649312592"/>
        <move id="13" angle="-39.72434555846651"/>
        <move id="14" angle="-66.2138528985699"/>
        <move id="15" angle="-108.36112224824005"/>
        <move id="16" angle="59.432897951607515"/>
        <move id="17" angle="5.645420973187676"/>
        <move id="18" angle="57.2960601481294"/>
        <move id="19" angle="83.2659501569232"/>
        <move id="20" angle="1.6042922884802522"/>
        <move id="21" angle="8.876129096386624"/>
    </slot>
    <slot delta="0.10465451662338668">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-20.50895331367093"/>
        <move id="3" angle="-21.05758647349212"/>
        <move id="4" angle="-24.8440898820088"/>
        <move id="5" angle="36.535818262294086"/>
        <move id="6" angle="-9.12529668181708"/>
        <move id="7" angle="47.20457028930198"/>
        <move id="8" angle="-17.967719540525458"/>
        <move id="9" angle="-26.99952923031425"/>
        <move id="10" angle="-6.752399702063496"/>
        <move id="11" angle="-23.83188848818603"/>
        <move id="12" angle="1.9160673815264389"/>
        <move id="13" angle="-4.558262204312271"/>
        <move id="14" angle="-64.4796585014955"/>
        <move id="15" angle="-107.75705822505392"/>
        <move id="16" angle="35.60387355073045"/>
        <move id="17" angle="34.50147999089945"/>
        <move id="18" angle="100.37119851418112"/>
        <move id="19" angle="110.96194603631102"/>
        <move id="20" angle="9.48193198249305"/>
        <move id="21" angle="28.232724377307456"/>
    </slot>
</behavior>
