<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="front" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="200.0" sim.kd_legs="5.0" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.548149829593502">
        <move id="laj1" angle="-6.834455697817816"/>
        <move id="laj2" angle="-63.07732723654194"/>
        <move id="laj3" angle="1.877947495813686"/>
        <move id="laj4" angle="-98.05335789209016"/>
        <move id="raj1" angle="-6.834455697817816"/>
        <move id="raj2" angle="63.07732723654194"/>
        <move id="raj3" angle="1.877947495813686"/>
        <move id="raj4" angle="98.05335789209016"/>
        <move id="llj1" angle="84.52978811763819"/>
        <move id="llj2" angle="39.06859494179091"/>
        <move id="llj3" angle="53.50473771076811"/>
        <move id="llj4" angle="45.39519142104757"/>
        <move id="llj5" angle="-43.56662069993132"/>
        <move id="llj6" angle="22.231964925599293"/>
        <move id="rlj1" angle="84.52978811763819"/>
        <move id="rlj2" angle="-39.06859494179091"/>
        <move id="rlj3" angle="-53.50473771076811"/>
        <move id="rlj4" angle="45.39519142104757"/>
        <move id="rlj5" angle="-43.56662069993132"/>
        <move id="rlj6" angle="-22.231964925599293"/>
    </slot>
    <slot delta="0.7425350767863443">
        <move id="laj1" angle="59.005867850447885"/>
        <move id="laj2" angle="-94.1047414689203"/>
        <move id="laj3" angle="129.3987417048646"/>
        <move id="laj4" angle="-0.46341451531577604"/>
        <move id="raj1" angle="59.005867850447885"/>
        <move id="raj2" angle="94.1047414689203"/>
        <move id="raj3" angle="129.3987417048646"/>
        <move id="raj4" angle="0.46341451531577604"/>
        <move id="llj1" angle="52.431319990855144"/>
        <move id="llj2" angle="57.21204132245787"/>
        <move id="llj3" angle="35.720848937331894"/>
        <move id="llj4" angle="29.96235201000132"/>
        <move id="llj5" angle="-24.373452819739313"/>
        <move id="llj6" angle="14.51259940530251"/>
        <move id="rlj1" angle="52.431319990855144"/>
        <move id="rlj2" angle="-57.21204132245787"/>
        <move id="rlj3" angle="-35.720848937331894"/>
        <move id="rlj4" angle="29.96235201000132"/>
        <move id="rlj5" angle="-24.373452819739313"/>
        <move id="rlj6" angle="-14.51259940530251"/>
    </slot>
    <slot delta="0.7999977635868392">
        <move id="laj1" angle="22.068452504019973"/>
        <move id="laj2" angle="-97.52224366422213"/>
        <move id="laj3" angle="99.50451932812626"/>
        <move id="laj4" angle="-4.276435205232019"/>
        <move id="raj1" angle="22.068452504019973"/>
        <move id="raj2" angle="97.52224366422213"/>
        <move id="raj3" angle="99.50451932812626"/>
        <move id="raj4" angle="4.276435205232019"/>
        <move id="llj1" angle="66.53226903879968"/>
        <move id="llj2" angle="37.45577826495583"/>
        <move id="llj3" angle="56.595916509838034"/>
        <move id="llj4" angle="19.154544961469917"/>
        <move id="llj5" angle="-44.768303462508186"/>
        <move id="llj6" angle="16.616287996085802"/>
        <move id="rlj1" angle="66.53226903879968"/>
        <move id="rlj2" angle="-37.45577826495583"/>
        <move id="rlj3" angle="-56.595916509838034"/>
        <move id="rlj4" angle="19.154544961469917"/>
        <move id="rlj5" angle="-44.768303462508186"/>
        <move id="rlj6" angle="-16.616287996085802"/>
    </slot>
    <slot delta="0.7993146864722067">
        <move id="laj1" angle="12.903435162522044"/>
        <move id="laj2" angle="-96.629977626256"/>
        <move id="laj3" angle="106.29811874921333"/>
        <move id="laj4" angle="-0.9187552883407761"/>
        <move id="raj1" angle="12.903435162522044"/>
        <move id="raj2" angle="96.629977626256"/>
        <move id="raj3" angle="106.29811874921333"/>
        <move id="raj4" angle="0.9187552883407761"/>
        <move id="llj1" angle="62.94228523271002"/>
        <move id="llj2" angle="11.510065657906608"/>
        <move id="llj3" angle="-20.58638987711261"/>
        <move id="llj4" angle="65.6889179299499"/>
        <move id="llj5" angle="-33.054938672121665"/>
        <move id="llj6" angle="24.929005933030368"/>
        <move id="rlj1" angle="62.94228523271002"/>
        <move id="rlj2" angle="-11.510065657906608"/>
        <move id="rlj3" angle="20.58638987711261"/>
        <move id="rlj4" angle="65.6889179299499"/>
        <move id="rlj5" angle="-33.054938672121665"/>
        <move id="rlj6" angle="-24.929005933030368"/>
    </slot>
    <slot delta="0.7999870129832929">
        <move id="laj1" angle="69.23922269267626"/>
        <move id="laj2" angle="-96.39549745174365"/>
        <move id="laj3" angle="83.00891126073688"/>
        <move id="laj4" angle="-0.00018228323565949722"/>
        <move id="raj1" angle="69.23922269267626"/>
        <move id="raj2" angle="96.39549745174365"/>
        <move id="raj3" angle="83.00891126073688"/>
        <move id="raj4" angle="0.00018228323565949722"/>
        <move id="llj1" angle="74.27191668769169"/>
        <move id="llj2" angle="28.6975830325958"/>
        <move id="llj3" angle="43.613543074906715"/>
        <move id="llj4" angle="0.8757637719060245"/>
        <move id="llj5" angle="-0.4611557244304407"/>
        <move id="llj6" angle="-13.459195441700393"/>
        <move id="rlj1" angle="74.27191668769169"/>
        <move id="rlj2" angle="-28.6975830325958"/>
        <move id="rlj3" angle="-43.613543074906715"/>
        <move id="rlj4" angle="0.8757637719060245"/>
        <move id="rlj5" angle="-0.4611557244304407"/>
        <move id="rlj6" angle="13.459195441700393"/>
    </slot>
</behavior>
