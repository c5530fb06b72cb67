<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4141933801640743">
        <move id="lleg1" angle="-32.13581764716988"/>
        <move id="rleg1" angle="-32.13581764716988"/>
        <move id="lleg2" angle="22.146009243853236"/>
        <move id="rleg2" angle="-22.146009243853236"/>
        <move id="lleg3" angle="69.21720037135343"/>
        <move id="rleg3" angle="69.21720037135343"/>
        <move id="lleg4" angle="-2.9713015731278674"/>
        <move id="rleg4" angle="-2.9713015731278674"/>
        <move id="lleg5" angle="43.45912561013335"/>
        <move id="rleg5" angle="43.45912561013335"/>
        <move id="lleg6" angle="-23.255030209051423"/>
        <move id="rleg6" angle="23.255030209051423"/>
        <move id="larm1" angle="89.10612772283721"/>
        <move id="rarm1" angle="89.10612772283721"/>
        <move id="larm2" angle="53.846257890907594"/>
        <move id="rarm2" angle="-53.846257890907594"/>
        <move id="larm3" angle="59.46164665293749"/>
        <move id="rarm3" angle="-59.46164665293749"/>
        <move id="larm4" angle="-72.94605819398026"/>
        <move id="rarm4" angle="72.94605819398026"/>
    </slot>
    <slot delta="0.11615319536322487">
        <move id="lleg1" angle="-86.1680203278571"/>
        <move id="rleg1" angle="-86.1680203278571"/>
        <move id="lleg2" angle="36.17491085935913"/>
        <move id="rleg2" angle="-36.17491085935913"/>
        <move id="lleg3" angle="58.710060892826064"/>
        <move id="rleg3" angle="58.710060892826064"/>
        <move id="lleg4" angle="-2.1222596813172103"/>
        <move id="rleg4" angle="-2.1222596813172103"/>
        <move id="lleg5" angle="-3.2764199866395742"/>
        <move id="rleg5" angle="-3.2764199866395742"/>
        <move id="lleg6" angle="-13.215810160394083"/>
        <move id="rleg6" angle="13.215810160394083"/>
        <move id="larm1" angle="-16.3816040170774"/>
        <move id="rarm1" angle="-16.3816040170774"/>
        <move id="larm2" angle="35.292277825410636"/>
        <move id="rarm2" angle="-35.292277825410636"/>
        <move id="larm3" angle="13.242872910075583"/>
        <move id="rarm3" angle="-13.242872910075583"/>
        <move id="larm4" angle="-53.718629767906165"/>
        <move id="rarm4" angle="53.718629767906165"/>
    </slot>
    <slot delta="0.19307049898662776">
        <move id="lleg1" angle="-87.223561612992"/>
        <move id="rleg1" angle="-87.223561612992"/>
        <move id="lleg2" angle="18.451338245012078"/>
        <move id="rleg2" angle="-18.451338245012078"/>
        <move id="lleg3" angle="61.03762538197873"/>
        <move id="rleg3" angle="61.03762538197873"/>
        <move id="lleg4" angle="-119.63124340452315"/>
        <move id="rleg4" angle="-119.63124340452315"/>
        <move id="lleg5" angle="-41.40411884396136"/>
        <move id="rleg5" angle="-41.40411884396136"/>
        <move id="lleg6" angle="8.826854442834811"/>
        <move id="rleg6" angle="-8.826854442834811"/>
        <move id="larm1" angle="46.45868211012546"/>
        <move id="rarm1" angle="46.45868211012546"/>
        <move id="larm2" angle="6.655155745965121"/>
        <move id="rarm2" angle="-6.655155745965121"/>
        <move id="larm3" angle="8.252130334881858"/>
        <move id="rarm3" angle="-8.252130334881858"/>
        <move id="larm4" angle="-55.68325438993443"/>
        <move id="rarm4" angle="55.68325438993443"/>
    </slot>
    <slot delta="0.19872607437291673">
        <move id="lleg1" angle="-71.61962810198219"/>
        <move id="rleg1" angle="-71.61962810198219"/>
        <move id="lleg2" angle="44.47148785735541"/>
        <move id="rleg2" angle="-44.47148785735541"/>
        <move id="lleg3" angle="25.73867338228401"/>
        <move id="rleg3" angle="25.73867338228401"/>
        <move id="lleg4" angle="-65.68903499663244"/>
        <move id="rleg4" angle="-65.68903499663244"/>
        <move id="lleg5" angle="-6.154343637079126"/>
        <move id="rleg5" angle="-6.154343637079126"/>
        <move id="lleg6" angle="-23.955615309874567"/>
        <move id="rleg6" angle="23.955615309874567"/>
        <move id="larm1" angle="108.23741290320946"/>
        <move id="rarm1" angle="108.23741290320946"/>
        <move id="larm2" angle="21.63559336137729"/>
        <move id="rarm2" angle="-21.63559336137729"/>
        <move id="larm3" angle="41.673892346046834"/>
        <move id="rarm3" angle="-41.673892346046834"/>
        <move id="larm4" angle="-70.81380951840805"/>
        <move id="rarm4" angle="70.81380951840805"/>
    </slot>
    <slot delta="0.17801735107330346">
        <move id="lleg1" angle="0.9977623936443258"/>
        <move id="rleg1" angle="0.9977623936443258"/>
        <move id="lleg2" angle="6.735079732281754"/>
        <move id="rleg2" angle="-6.735079732281754"/>
        <move id="lleg3" angle="9.626313575767231"/>
        <move id="rleg3" angle="9.626313575767231"/>
        <move id="lleg4" angle="-40.465674859807706"/>
        <move id="rleg4" angle="-40.465674859807706"/>
        <move id="lleg5" angle="17.27199061491318"/>
        <move id="rleg5" angle="17.27199061491318"/>
        <move id="lleg6" angle="-19.857527926275107"/>
        <move id="rleg6" angle="19.857527926275107"/>
        <move id="larm1" angle="-0.11862433775430503"/>
        <move id="rarm1" angle="-0.11862433775430503"/>
        <move id="larm2" angle="58.343243620657134"/>
        <move id="rarm2" angle="-58.343243620657134"/>
        <move id="larm3" angle="78.78997114581911"/>
        <move id="rarm3" angle="-78.78997114581911"/>
        <move id="larm4" angle="-43.52110884957078"/>
        <move id="rarm4" angle="43.52110884957078"/>
    </slot>
</behavior>
