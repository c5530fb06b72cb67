<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4983683808582321">
        <move id="lleg1" angle="-22.07687249561875"/>
        <move id="rleg1" angle="-22.07687249561875"/>
        <move id="lleg2" angle="15.686568037783221"/>
        <move id="rleg2" angle="-15.686568037783221"/>
        <move id="lleg3" angle="63.40784655656802"/>
        <move id="rleg3" angle="63.40784655656802"/>
        <move id="lleg4" angle="-0.8266344913729071"/>
        <move id="rleg4" angle="-0.8266344913729071"/>
        <move id="lleg5" angle="54.96304361717891"/>
        <move id="rleg5" angle="54.96304361717891"/>
        <move id="lleg6" angle="-10.899914605820166"/>
        <move id="rleg6" angle="10.899914605820166"/>
        <move id="larm1" angle="101.95381464729871"/>
        <move id="rarm1" angle="101.95381464729871"/>
        <move id="larm2" angle="27.779968734154053"/>
        <move id="rarm2" angle="-27.779968734154053"/>
        <move id="larm3" angle="64.65781947553347"/>
        <move id="rarm3" angle="-64.65781947553347"/>
        <move id="larm4" angle="-87.61708461570325"/>
        <move id="rarm4" angle="87.61708461570325"/>
    </slot>
    <slot delta="0.10770122297606867">
        <move id="lleg1" angle="-76.4733692132748"/>
        <move id="rleg1" angle="-76.4733692132748"/>
        <move id="lleg2" angle="41.62733733055747"/>
        <move id="rleg2" angle="-41.62733733055747"/>
        <move id="lleg3" angle="57.832429962781575"/>
        <move id="rleg3" angle="57.832429962781575"/>
        <move id="lleg4" angle="-14.62231659134078"/>
        <move id="rleg4" angle="-14.62231659134078"/>
        <move id="lleg5" angle="-19.953933414309045"/>
        <move id="rleg5" angle="-19.953933414309045"/>
        <move id="lleg6" angle="-15.246057254967562"/>
        <move id="rleg6" angle="15.246057254967562"/>
        <move id="larm1" angle="-46.64379197513435"/>
        <move id="rarm1" angle="-46.64379197513435"/>
        <move id="larm2" angle="45.58079175393481"/>
        <move id="rarm2" angle="-45.58079175393481"/>
        <move id="larm3" angle="-11.427503781142551"/>
        <move id="rarm3" angle="11.427503781142551"/>
        <move id="larm4" angle="-56.03781708650773"/>
        <move id="rarm4" angle="56.03781708650773"/>
    </slot>
    <slot delta="0.09349655482284863">
        <move id="lleg1" angle="-85.02006828657336"/>
        <move id="rleg1" angle="-85.02006828657336"/>
        <move id="lleg2" angle="31.101376945975346"/>
        <move id="rleg2" angle="-31.101376945975346"/>
        <move id="lleg3" angle="73.20236629310315"/>
        <move id="rleg3" angle="73.20236629310315"/>
        <move id="lleg4" angle="-121.14428028983858"/>
        <move id="rleg4" angle="-121.14428028983858"/>
        <move id="lleg5" angle="-21.310287702921006"/>
        <move id="rleg5" angle="-21.310287702921006"/>
        <move id="lleg6" angle="-8.748801782935034"/>
        <move id="rleg6" angle="8.748801782935034"/>
        <move id="larm1" angle="37.33329263867661"/>
        <move id="rarm1" angle="37.33329263867661"/>
        <move id="larm2" angle="21.476690373267704"/>
        <move id="rarm2" angle="-21.476690373267704"/>
        <move id="larm3" angle="-11.731035470543523"/>
        <move id="rarm3" angle="11.731035470543523"/>
        <move id="larm4" angle="-69.78147094664726"/>
        <move id="rarm4" angle="69.78147094664726"/>
    </slot>
    <slot delta="0.11877395467970527">
        <move id="lleg1" angle="-69.00983080660795"/>
        <move id="rleg1" angle="-69.00983080660795"/>
        <move id="lleg2" angle="42.69997770074326"/>
        <move id="rleg2" angle="-42.69997770074326"/>
        <move id="lleg3" angle="19.84867324924343"/>
        <move id="rleg3" angle="19.84867324924343"/>
        <move id="lleg4" angle="-64.63266272084408"/>
        <move id="rleg4" angle="-64.63266272084408"/>
        <move id="lleg5" angle="-31.01206421390246"/>
        <move id="rleg5" angle="-31.01206421390246"/>
        <move id="lleg6" angle="-13.278935384421416"/>
        <move id="rleg6" angle="13.278935384421416"/>
        <move id="larm1" angle="118.53620993306376"/>
        <move id="rarm1" angle="118.53620993306376"/>
        <move id="larm2" angle="7.329121985596085"/>
        <move id="rarm2" angle="-7.329121985596085"/>
        <move id="larm3" angle="40.2519857576051"/>
        <move id="rarm3" angle="-40.2519857576051"/>
        <move id="larm4" angle="-81.38032848751314"/>
        <move id="rarm4" angle="81.38032848751314"/>
    </slot>
    <slot delta="0.208933145393255">
        <move id="lleg1" angle="-12.28373388473106"/>
        <move id="rleg1" angle="-12.28373388473106"/>
        <move id="lleg2" angle="20.365022877661183"/>
        <move id="rleg2" angle="-20.365022877661183"/>
        <move id="lleg3" angle="9.091654404470294"/>
        <move id="rleg3" angle="9.091654404470294"/>
        <move id="lleg4" angle="-52.01190158796661"/>
        <move id="rleg4" angle="-52.01190158796661"/>
        <move id="lleg5" angle="24.297277375515005"/>
        <move id="rleg5" angle="24.297277375515005"/>
        <move id="lleg6" angle="-35.391003136304754"/>
        <move id="rleg6" angle="35.391003136304754"/>
        <move id="larm1" angle="5.367648233876192"/>
        <move id="rarm1" angle="5.367648233876192"/>
        <move id="larm2" angle="42.83992623102976"/>
        <move id="rarm2" angle="-42.83992623102976"/>
        <move id="larm3" angle="51.35621027615405"/>
        <move id="rarm3" angle="-51.35621027615405"/>
        <move id="larm4" angle="-44.053564273892704"/>
        <move id="rarm4" angle="44.053564273892704"/>
    </slot>
</behavior>
