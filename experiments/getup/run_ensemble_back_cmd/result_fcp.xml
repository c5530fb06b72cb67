<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="ensemble" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.4983683808582321">
        <move id="2" angle="-22.07687249561875"/>
        <move id="3" angle="-22.07687249561875"/>
        <move id="4" angle="15.686568037783221"/>
        <move id="5" angle="15.686568037783221"/>
        <move id="6" angle="63.40784655656802"/>
        <move id="7" angle="63.40784655656802"/>
        <move id="8" angle="-0.8266344913729071"/>
        <move id="9" angle="-0.8266344913729071"/>
        <move id="10" angle="54.96304361717891"/>
        <move id="11" angle="54.96304361717891"/>
        <move id="12" angle="-10.899914605820166"/>
        <move id="13" angle="-10.899914605820166"/>
        <move id="14" angle="101.95381464729871"/>
        <move id="15" angle="101.95381464729871"/>
        <move id="16" angle="27.779968734154053"/>
        <move id="17" angle="27.779968734154053"/>
        <move id="18" angle="-64.65781947553347"/>
        <move id="19" angle="-64.65781947553347"/>
        <move id="20" angle="87.61708461570325"/>
        <move id="21" angle="87.61708461570325"/>
    </slot>
    <slot delta="0.10770122297606867">
        <move id="2" angle="-76.4733692132748"/>
        <move id="3" angle="-76.4733692132748"/>
        <move id="4" angle="41.62733733055747"/>
        <move id="5" angle="41.62733733055747"/>
        <move id="6" angle="57.832429962781575"/>
        <move id="7" angle="57.832429962781575"/>
        <move id="8" angle="-14.62231659134078"/>
        <move id="9" angle="-14.62231659134078"/>
        <move id="10" angle="-19.953933414309045"/>
        <move id="11" angle="-19.953933414309045"/>
        <move id="12" angle="-15.246057254967562"/>
        <move id="13" angle="-15.246057254967562"/>
        <move id="14" angle="-46.64379197513435"/>
        <move id="15" angle="-46.64379197513435"/>
        <move id="16" angle="45.58079175393481"/>
        <move id="17" angle="45.58079175393481"/>
        <move id="18" angle="11.427503781142551"/>
        <move id="19" angle="11.427503781142551"/>
        <move id="20" angle="56.03781708650773"/>
        <move id="21" angle="56.03781708650773"/>
    </slot>
    <slot delta="0.09349655482284863">
        <move id="2" angle="-85.02006828657336"/>
        <move id="3" angle="-85.02006828657336"/>
        <move id="4" angle="31.101376945975346"/>
        <move id="5" angle="31.101376945975346"/>
        <move id="6" angle="73.20236629310315"/>
        <move id="7" angle="73.20236629310315"/>
        <move id="8" angle="-121.14428028983858"/>
        <move id="9" angle="-121.14428028983858"/>
        <move id="10" angle="-21.310287702921006"/>
        <move id="11" angle="-21.310287702921006"/>
        <move id="12" angle="-8.748801782935034"/>
        <move id="13" angle="-8.748801782935034"/>
        <move id="14" angle="37.33329263867661"/>
        <move id="15" angle="37.33329263867661"/>
        <move id="16" angle="21.476690373267704"/>
        <move id="17" angle="21.476690373267704"/>
        <move id="18" angle="11.731035470543523"/>
        <move id="19" angle="11.731035470543523"/>
        <move id="20" angle="69.78147094664726"/>
        <move id="21" angle="69.78147094664726"/>
    </slot>
    <slot delta="0.11877395467970527">
        <move id="2" angle="-69.00983080660795"/>
        <move id="3" angle="-69.00983080660795"/>
        <move id="4" angle="42.69997770074326"/>
        <move id="5" angle="42.69997770074326"/>
        <move id="6" angle="19.84867324924343"/>
        <move id="7" angle="19.84867324924343"/>
        <move id="8" angle="-64.63266272084408"/>
        <move id="9" angle="-64.63266272084408"/>
        <move id="10" angle="-31.01206421390246"/>
        <move id="11" angle="-31.01206421390246"/>
        <move id="12" angle="-13.278935384421416"/>
        <move id="13" angle="-13.278935384421416"/>
        <move id="14" angle="118.53620993306376"/>
        <move id="15" angle="118.53620993306376"/>
        <move id="16" angle="7.329121985596085"/>
        <move id="17" angle="7.329121985596085"/>
        <move id="18" angle="-40.2519857576051"/>
        <move id="19" angle="-40.2519857576051"/>
        <move id="20" angle="81.38032848751314"/>
        <move id="21" angle="81.38032848751314"/>
    </slot>
    <slot delta="0.208933145393255">
        <move id="2" angle="-12.28373388473106"/>
        <move id="3" angle="-12.28373388473106"/>
        <move id="4" angle="20.365022877661183"/>
        <move id="5" angle="20.365022877661183"/>
        <move id="6" angle="9.091654404470294"/>
        <move id="7" angle="9.091654404470294"/>
        <move id="8" angle="-52.01190158796661"/>
        <move id="9" angle="-52.01190158796661"/>
        <move id="10" angle="24.297277375515005"/>
        <move id="11" angle="24.297277375515005"/>
        <move id="12" angle="-35.391003136304754"/>
        <move id="13" angle="-35.391003136304754"/>
        <move id="14" angle="5.367648233876192"/>
        <move id="15" angle="5.367648233876192"/>
        <move id="16" angle="42.83992623102976"/>
        <move id="17" angle="42.83992623102976"/>
        <move id="18" angle="-51.35621027615405"/>
        <move id="19" angle="-51.35621027615405"/>
        <move id="20" angle="44.053564273892704"/>
        <move id="21" angle="44.053564273892704"/>
    </slot>
</behavior>
