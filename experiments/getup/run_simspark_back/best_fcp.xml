<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="simspark" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4141933801640743">
        <move id="2" angle="-32.13581764716988"/>
        <move id="3" angle="-32.13581764716988"/>
        <move id="4" angle="22.146009243853236"/>
        <move id="5" angle="22.146009243853236"/>
        <move id="6" angle="69.21720037135343"/>
        <move id="7" angle="69.21720037135343"/>
        <move id="8" angle="-2.9713015731278674"/>
        <move id="9" angle="-2.9713015731278674"/>
        <move id="10" angle="43.45912561013335"/>
        <move id="11" angle="43.45912561013335"/>
        <move id="12" angle="-23.255030209051423"/>
        <move id="13" angle="-23.255030209051423"/>
        <move id="14" angle="89.10612772283721"/>
        <move id="15" angle="89.10612772283721"/>
        <move id="16" angle="53.846257890907594"/>
        <move id="17" angle="53.846257890907594"/>
        <move id="18" angle="-59.46164665293749"/>
        <move id="19" angle="-59.46164665293749"/>
        <move id="20" angle="72.94605819398026"/>
        <move id="21" angle="72.94605819398026"/>
    </slot>
    <slot delta="0.11615319536322487">
        <move id="2" angle="-86.1680203278571"/>
        <move id="3" angle="-86.1680203278571"/>
        <move id="4" angle="36.17491085935913"/>
        <move id="5" angle="36.17491085935913"/>
        <move id="6" angle="58.710060892826064"/>
        <move id="7" angle="58.710060892826064"/>
        <move id="8" angle="-2.1222596813172103"/>
        <move id="9" angle="-2.1222596813172103"/>
        <move id="10" angle="-3.2764199866395742"/>
        <move id="11" angle="-3.2764199866395742"/>
        <move id="12" angle="-13.215810160394083"/>
        <move id="13" angle="-13.215810160394083"/>
        <move id="14" angle="-16.3816040170774"/>
        <move id="15" angle="-16.3816040170774"/>
        <move id="16" angle="35.292277825410636"/>
        <move id="17" angle="35.292277825410636"/>
        <move id="18" angle="-13.242872910075583"/>
        <move id="19" angle="-13.242872910075583"/>
        <move id="20" angle="53.718629767906165"/>
        <move id="21" angle="53.718629767906165"/>
    </slot>
    <slot delta="0.19307049898662776">
        <move id="2" angle="-87.223561612992"/>
        <move id="3" angle="-87.223561612992"/>
        <move id="4" angle="18.451338245012078"/>
        <move id="5" angle="18.451338245012078"/>
        <move id="6" angle="61.03762538197873"/>
        <move id="7" angle="61.03762538197873"/>
        <move id="8" angle="-119.63124340452315"/>
        <move id="9" angle="-119.63124340452315"/>
        <move id="10" angle="-41.40411884396136"/>
        <move id="11" angle="-41.40411884396136"/>
        <move id="12" angle="8.826854442834811"/>
        <move id="13" angle="8.826854442834811"/>
        <move id="14" angle="46.45868211012546"/>
        <move id="15" angle="46.45868211012546"/>
        <move id="16" angle="6.655155745965121"/>
        <move id="17" angle="6.655155745965121"/>
        <move id="18" angle="-8.252130334881858"/>
        <move id="19" angle="-8.252130334881858"/>
        <move id="20" angle="55.68325438993443"/>
        <move id="21" angle="55.68325438993443"/>
    </slot>
    <slot delta="0.19872607437291673">
        <move id="2" angle="-71.61962810198219"/>
        <move id="3" angle="-71.61962810198219"/>
        <move id="4" angle="44.47148785735541"/>
        <move id="5" angle="44.47148785735541"/>
        <move id="6" angle="25.73867338228401"/>
        <move id="7" angle="25.73867338228401"/>
        <move id="8" angle="-65.68903499663244"/>
        <move id="9" angle="-65.68903499663244"/>
        <move id="10" angle="-6.154343637079126"/>
        <move id="11" angle="-6.154343637079126"/>
        <move id="12" angle="-23.955615309874567"/>
        <move id="13" angle="-23.955615309874567"/>
        <move id="14" angle="108.23741290320946"/>
        <move id="15" angle="108.23741290320946"/>
        <move id="16" angle="21.63559336137729"/>
        <move id="17" angle="21.63559336137729"/>
        <move id="18" angle="-41.673892346046834"/>
        <move id="19" angle="-41.673892346046834"/>
        <move id="20" angle="70.81380951840805"/>
        <move id="21" angle="70.81380951840805"/>
    </slot>
    <slot delta="0.17801735107330346">
        <move id="2" angle="0.9977623936443258"/>
        <move id="3" angle="0.9977623936443258"/>
        <move id="4" angle="6.735079732281754"/>
        <move id="5" angle="6.735079732281754"/>
        <move id="6" angle="9.626313575767231"/>
        <move id="7" angle="9.626313575767231"/>
        <move id="8" angle="-40.465674859807706"/>
        <move id="9" angle="-40.465674859807706"/>
        <move id="10" angle="17.27199061491318"/>
        <move id="11" angle="17.27199061491318"/>
        <move id="12" angle="-19.857527926275107"/>
        <move id="13" angle="-19.857527926275107"/>
        <move id="14" angle="-0.11862433775430503"/>
        <move id="15" angle="-0.11862433775430503"/>
        <move id="16" angle="58.343243620657134"/>
        <move id="17" angle="58.343243620657134"/>
        <move id="18" angle="-78.78997114581911"/>
        <move id="19" angle="-78.78997114581911"/>
        <move id="20" angle="43.52110884957078"/>
        <move id="21" angle="43.52110884957078"/>
    </slot>
</behavior>
