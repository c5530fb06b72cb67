<?xml version="1.0" encoding="utf-8"?>
<behavior name="fav" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.39211950920153715">
        <move id="lleg1" angle="-11.98965363921589"/>
        <move id="rleg1" angle="-11.98965363921589"/>
        <move id="lleg2" angle="10.84610080540443"/>
        <move id="rleg2" angle="-10.84610080540443"/>
        <move id="lleg3" angle="68.6467441740582"/>
        <move id="rleg3" angle="68.6467441740582"/>
        <move id="lleg4" angle="0.9578669477183475"/>
        <move id="rleg4" angle="0.9578669477183475"/>
        <move id="lleg5" angle="73.67317979278157"/>
        <move id="rleg5" angle="73.67317979278157"/>
        <move id="lleg6" angle="-29.277361499291608"/>
        <move id="rleg6" angle="29.277361499291608"/>
        <move id="larm1" angle="45.18798741085071"/>
        <move id="rarm1" angle="45.18798741085071"/>
        <move id="larm2" angle="75.18178555132982"/>
        <move id="rarm2" angle="-75.18178555132982"/>
        <move id="larm3" angle="25.08979539373599"/>
        <move id="rarm3" angle="-25.08979539373599"/>
        <move id="larm4" angle="-28.446523606143202"/>
        <move id="rarm4" angle="28.446523606143202"/>
    </slot>
    <slot delta="0.11709562993014602">
        <move id="lleg1" angle="-59.201193997687625"/>
        <move id="rleg1" angle="-59.201193997687625"/>
        <move id="lleg2" angle="40.62897415979396"/>
        <move id="rleg2" angle="-40.62897415979396"/>
        <move id="lleg3" angle="53.668135133841105"/>
        <move id="rleg3" angle="53.668135133841105"/>
        <move id="lleg4" angle="-20.982505299150134"/>
        <move id="rleg4" angle="-20.982505299150134"/>
        <move id="lleg5" angle="-4.08677334658859"/>
        <move id="rleg5" angle="-4.08677334658859"/>
        <move id="lleg6" angle="-10.017411949092299"/>
        <move id="rleg6" angle="10.017411949092299"/>
        <move id="larm1" angle="-13.664921924689295"/>
        <move id="rarm1" angle="-13.664921924689295"/>
        <move id="larm2" angle="35.374314668782375"/>
        <move id="rarm2" angle="-35.374314668782375"/>
        <move id="larm3" angle="-47.72083441915976"/>
        <move id="rarm3" angle="47.72083441915976"/>
        <move id="larm4" angle="-82.60883087988834"/>
        <move id="rarm4" angle="82.60883087988834"/>
    </slot>
    <slot delta="0.10866983966983107">
        <move id="lleg1" angle="-89.11793982579759"/>
        <move id="rleg1" angle="-89.11793982579759"/>
        <move id="lleg2" angle="33.1318003651657"/>
        <move id="rleg2" angle="-33.1318003651657"/>
        <move id="lleg3" angle="82.03321734719566"/>
        <move id="rleg3" angle="82.03321734719566"/>
        <move id="lleg4" angle="-129.76433100233294"/>
        <move id="rleg4" angle="-129.76433100233294"/>
        <move id="lleg5" angle="-2.9695882279229915"/>
        <move id="rleg5" angle="-2.9695882279229915"/>
        <move id="lleg6" angle="-2.684082754007271"/>
        <move id="rleg6" angle="2.684082754007271"/>
        <move id="larm1" angle="71.46035458205289"/>
        <move id="rarm1" angle="71.46035458205289"/>
        <move id="larm2" angle="6.194912769103278"/>
        <move id="rarm2" angle="-6.194912769103278"/>
        <move id="larm3" angle="-12.604557155457378"/>
        <move id="rarm3" angle="12.604557155457378"/>
        <move id="larm4" angle="0.3907173931427774"/>
        <move id="rarm4" angle="-0.3907173931427774"/>
    </slot>
    <slot delta="0.09248087725149132">
        <move id="lleg1" angle="-69.48530561743416"/>
        <move id="rleg1" angle="-69.48530561743416"/>
        <move id="lleg2" angle="42.0077383115846"/>
        <move id="rleg2" angle="-42.0077383115846"/>
        <move id="lleg3" angle="24.670970562180273"/>
        <move id="rleg3" angle="24.670970562180273"/>
        <move id="lleg4" angle="-63.15602587569845"/>
        <move id="rleg4" angle="-63.15602587569845"/>
        <move id="lleg5" angle="-4.154506615561978"/>
        <move id="rleg5" angle="-4.154506615561978"/>
        <move id="lleg6" angle="-35.30521355354864"/>
        <move id="rleg6" angle="35.30521355354864"/>
        <move id="larm1" angle="117.36187756163979"/>
        <move id="rarm1" angle="117.36187756163979"/>
        <move id="larm2" angle="81.23654138859347"/>
        <move id="rarm2" angle="-81.23654138859347"/>
        <move id="larm3" angle="105.24185246314588"/>
        <move id="rarm3" angle="-105.24185246314588"/>
        <move id="larm4" angle="-21.313411041560627"/>
        <move id="rarm4" angle="21.313411041560627"/>
    </slot>
    <slot delta="0.06961862976764556">
        <move id="lleg1" angle="-52.278473207085305"/>
        <move id="rleg1" angle="-52.278473207085305"/>
        <move id="lleg2" angle="21.399451858617688"/>
        <move id="rleg2" angle="-21.399451858617688"/>
        <move id="lleg3" angle="18.430691267423427"/>
        <move id="rleg3" angle="18.430691267423427"/>
        <move id="lleg4" angle="-27.285143611156954"/>
        <move id="rleg4" angle="-27.285143611156954"/>
        <move id="lleg5" angle="-0.904626289275317"/>
        <move id="rleg5" angle="-0.904626289275317"/>
        <move id="lleg6" angle="-19.531027345968404"/>
        <move id="rleg6" angle="19.531027345968404"/>
        <move id="larm1" angle="14.637381155052843"/>
        <move id="rarm1" angle="14.637381155052843"/>
        <move id="larm2" angle="74.43752791467985"/>
        <move id="rarm2" angle="-74.43752791467985"/>
        <move id="larm3" angle="-23.777189228023133"/>
        <move id="rarm3" angle="23.777189228023133"/>
        <move id="larm4" angle="-68.16817343900982"/>
        <move id="rarm4" angle="68.16817343900982"/>
    </slot>
</behavior>
