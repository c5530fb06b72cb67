<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="K1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="74.92463881061362" sim.kd_legs="5.063752958346403" sim.kp_rest="44.79199067402452" sim.kd_rest="3.881920350248511" behaviour.profile="sinusoidal">
    <slot delta="0.33075627903797933">
        <move id="laj1" angle="-126.97809256996877"/>
        <move id="laj2" angle="-64.84499370928879"/>
        <move id="laj3" angle="-57.03817569718822"/>
        <move id="laj4" angle="-95.88807218109221"/>
        <move id="raj1" angle="-126.97809256996877"/>
        <move id="raj2" angle="64.84499370928879"/>
        <move id="raj3" angle="-57.03817569718822"/>
        <move id="raj4" angle="95.88807218109221"/>
        <move id="llj1" angle="-88.22894698650593"/>
        <move id="llj2" angle="52.41848810854468"/>
        <move id="llj3" angle="9.367047046811024"/>
        <move id="llj4" angle="121.18590816009059"/>
        <move id="llj5" angle="19.120239020340563"/>
        <move id="llj6" angle="-14.850850875543866"/>
        <move id="rlj1" angle="-88.22894698650593"/>
        <move id="rlj2" angle="-52.41848810854468"/>
        <move id="rlj3" angle="-9.367047046811024"/>
        <move id="rlj4" angle="121.18590816009059"/>
        <move id="rlj5" angle="19.120239020340563"/>
        <move id="rlj6" angle="14.850850875543866"/>
    </slot>
    <slot delta="0.42681494722062374">
        <move id="laj1" angle="-67.37948981703903"/>
        <move id="laj2" angle="77.8198340699185"/>
        <move id="laj3" angle="-5.342446311120696"/>
        <move id="laj4" angle="-53.17589507386839"/>
        <move id="raj1" angle="-67.37948981703903"/>
        <move id="raj2" angle="-77.8198340699185"/>
        <move id="raj3" angle="-5.342446311120696"/>
        <move id="raj4" angle="53.17589507386839"/>
        <move id="llj1" angle="-43.50038835214204"/>
        <move id="llj2" angle="62.16252380081954"/>
        <move id="llj3" angle="-36.31570518503463"/>
        <move id="llj4" angle="100.81228076541001"/>
        <move id="llj5" angle="-11.857083539953216"/>
        <move id="llj6" angle="3.1681627714501452"/>
        <move id="rlj1" angle="-43.50038835214204"/>
        <move id="rlj2" angle="-62.16252380081954"/>
        <move id="rlj3" angle="36.31570518503463"/>
        <move id="rlj4" angle="100.81228076541001"/>
        <move id="rlj5" angle="-11.857083539953216"/>
        <move id="rlj6" angle="-3.1681627714501452"/>
    </slot>
    <slot delta="0.6614095041324597">
        <move id="laj1" angle="-87.75329781943205"/>
        <move id="laj2" angle="-99.26731836463887"/>
        <move id="laj3" angle="99.02527032624457"/>
        <move id="laj4" angle="-73.16812438957798"/>
        <move id="raj1" angle="-87.75329781943205"/>
        <move id="raj2" angle="99.26731836463887"/>
        <move id="raj3" angle="99.02527032624457"/>
        <move id="raj4" angle="73.16812438957798"/>
        <move id="llj1" angle="-171.7264793536658"/>
        <move id="llj2" angle="-21.881578389813647"/>
        <move id="llj3" angle="-11.548412115834992"/>
        <move id="llj4" angle="44.83443623980452"/>
        <move id="llj5" angle="-0.3443575807949699"/>
        <move id="llj6" angle="-8.070639816722375"/>
        <move id="rlj1" angle="-171.7264793536658"/>
        <move id="rlj2" angle="21.881578389813647"/>
        <move id="rlj3" angle="11.548412115834992"/>
        <move id="rlj4" angle="44.83443623980452"/>
        <move id="rlj5" angle="-0.3443575807949699"/>
        <move id="rlj6" angle="8.070639816722375"/>
    </slot>
    <slot delta="0.3974181667932972">
        <move id="laj1" angle="-11.06655241398613"/>
        <move id="laj2" angle="-71.26431206322498"/>
        <move id="laj3" angle="-61.75138914011848"/>
        <move id="laj4" angle="-77.40168178030359"/>
        <move id="raj1" angle="-11.06655241398613"/>
        <move id="raj2" angle="71.26431206322498"/>
        <move id="raj3" angle="-61.75138914011848"/>
        <move id="raj4" angle="77.40168178030359"/>
        <move id="llj1" angle="50.413188561386505"/>
        <move id="llj2" angle="72.72602414356773"/>
        <move id="llj3" angle="-12.747368909791163"/>
        <move id="llj4" angle="107.10408506172747"/>
        <move id="llj5" angle="-8.570329388040221"/>
        <move id="llj6" angle="3.5155015056730043"/>
        <move id="rlj1" angle="50.413188561386505"/>
        <move id="rlj2" angle="-72.72602414356773"/>
        <move id="rlj3" angle="12.747368909791163"/>
        <move id="rlj4" angle="107.10408506172747"/>
        <move id="rlj5" angle="-8.570329388040221"/>
        <move id="rlj6" angle="-3.5155015056730043"/>
    </slot>
    <slot delta="0.796334879663092">
        <move id="laj1" angle="-35.92593661796971"/>
        <move id="laj2" angle="-4.816575704953237"/>
        <move id="laj3" angle="106.24881050015281"/>
        <move id="laj4" angle="-54.90183818076321"/>
        <move id="raj1" angle="-35.92593661796971"/>
        <move id="raj2" angle="4.816575704953237"/>
        <move id="raj3" angle="106.24881050015281"/>
        <move id="raj4" angle="54.90183818076321"/>
        <move id="llj1" angle="-47.03183344895831"/>
        <move id="llj2" angle="11.989733508844218"/>
        <move id="llj3" angle="-32.13773994176418"/>
        <move id="llj4" angle="44.54731266866791"/>
        <move id="llj5" angle="-49.50462239799368"/>
        <move id="llj6" angle="-11.97189432443967"/>
        <move id="rlj1" angle="-47.03183344895831"/>
        <move id="rlj2" angle="-11.989733508844218"/>
        <move id="rlj3" angle="32.13773994176418"/>
        <move id="rlj4" angle="44.54731266866791"/>
        <move id="rlj5" angle="-49.50462239799368"/>
        <move id="rlj6" angle="11.97189432443967"/>
    </slot>
</behavior>
