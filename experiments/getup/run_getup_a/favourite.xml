<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.48027761701995647">
        <move id="lleg1" angle="-4.66353354759454"/>
        <move id="rleg1" angle="-4.66353354759454"/>
        <move id="lleg2" angle="5.792567936791084"/>
        <move id="rleg2" angle="-5.792567936791084"/>
        <move id="lleg3" angle="64.99485829713204"/>
        <move id="rleg3" angle="64.99485829713204"/>
        <move id="lleg4" angle="-4.1837392838237975"/>
        <move id="rleg4" angle="-4.1837392838237975"/>
        <move id="lleg5" angle="73.33270017383784"/>
        <move id="rleg5" angle="73.33270017383784"/>
        <move id="lleg6" angle="-27.812462771761016"/>
        <move id="rleg6" angle="27.812462771761016"/>
        <move id="larm1" angle="41.97392993002616"/>
        <move id="rarm1" angle="41.97392993002616"/>
        <move id="larm2" angle="82.34926507522934"/>
        <move id="rarm2" angle="-82.34926507522934"/>
        <move id="larm3" angle="15.585650141637743"/>
        <move id="rarm3" angle="-15.585650141637743"/>
        <move id="larm4" angle="-26.367129697343515"/>
        <move id="rarm4" angle="26.367129697343515"/>
    </slot>
    <slot delta="0.1445807821405553">
        <move id="lleg1" angle="-66.52193466383576"/>
        <move id="rleg1" angle="-66.52193466383576"/>
        <move id="lleg2" angle="44.967565268720534"/>
        <move id="rleg2" angle="-44.967565268720534"/>
        <move id="lleg3" angle="55.806356935572126"/>
        <move id="rleg3" angle="55.806356935572126"/>
        <move id="lleg4" angle="-31.007696594262"/>
        <move id="rleg4" angle="-31.007696594262"/>
        <move id="lleg5" angle="-7.4545174380140296"/>
        <move id="rleg5" angle="-7.4545174380140296"/>
        <move id="lleg6" angle="-11.662800758002696"/>
        <move id="rleg6" angle="11.662800758002696"/>
        <move id="larm1" angle="-21.399301977579555"/>
        <move id="rarm1" angle="-21.399301977579555"/>
        <move id="larm2" angle="43.70944586762535"/>
        <move id="rarm2" angle="-43.70944586762535"/>
        <move id="larm3" angle="-51.719524991874565"/>
        <move id="rarm3" angle="51.719524991874565"/>
        <move id="larm4" angle="-88.09172034073417"/>
        <move id="rarm4" angle="88.09172034073417"/>
    </slot>
    <slot delta="0.061947999644569166">
        <move id="lleg1" angle="-87.55115300267903"/>
        <move id="rleg1" angle="-87.55115300267903"/>
        <move id="lleg2" angle="42.7946497330565"/>
        <move id="rleg2" angle="-42.7946497330565"/>
        <move id="lleg3" angle="83.29068423642524"/>
        <move id="rleg3" angle="83.29068423642524"/>
        <move id="lleg4" angle="-129.9737649073755"/>
        <move id="rleg4" angle="-129.9737649073755"/>
        <move id="lleg5" angle="4.817803335523877"/>
        <move id="rleg5" angle="4.817803335523877"/>
        <move id="lleg6" angle="1.394905129026938"/>
        <move id="rleg6" angle="-1.394905129026938"/>
        <move id="larm1" angle="81.16818221340425"/>
        <move id="rarm1" angle="81.16818221340425"/>
        <move id="larm2" angle="4.2656058076662555"/>
        <move id="rarm2" angle="-4.2656058076662555"/>
        <move id="larm3" angle="-14.677634876827184"/>
        <move id="rarm3" angle="14.677634876827184"/>
        <move id="larm4" angle="0.9500687023156758"/>
        <move id="rarm4" angle="-0.9500687023156758"/>
    </slot>
    <slot delta="0.08533622995046139">
        <move id="lleg1" angle="-63.236049345711606"/>
        <move id="rleg1" angle="-63.236049345711606"/>
        <move id="lleg2" angle="44.34200291446423"/>
        <move id="rleg2" angle="-44.34200291446423"/>
        <move id="lleg3" angle="27.95961481385035"/>
        <move id="rleg3" angle="27.95961481385035"/>
        <move id="lleg4" angle="-72.56649006004784"/>
        <move id="rleg4" angle="-72.56649006004784"/>
        <move id="lleg5" angle="-11.965447784314968"/>
        <move id="rleg5" angle="-11.965447784314968"/>
        <move id="lleg6" angle="-39.14224238181016"/>
        <move id="rleg6" angle="39.14224238181016"/>
        <move id="larm1" angle="117.4617624610499"/>
        <move id="rarm1" angle="117.4617624610499"/>
        <move id="larm2" angle="73.64633526192856"/>
        <move id="rarm2" angle="-73.64633526192856"/>
        <move id="larm3" angle="111.42336898879641"/>
        <move id="rarm3" angle="-111.42336898879641"/>
        <move id="larm4" angle="-20.876320221429324"/>
        <move id="rarm4" angle="20.876320221429324"/>
    </slot>
    <slot delta="0.3738345028980618">
        <move id="lleg1" angle="-42.94542210418565"/>
        <move id="rleg1" angle="-42.94542210418565"/>
        <move id="lleg2" angle="14.565097044672711"/>
        <move id="rleg2" angle="-14.565097044672711"/>
        <move id="lleg3" angle="18.285611735838714"/>
        <move id="rleg3" angle="18.285611735838714"/>
        <move id="lleg4" angle="-31.55760078712767"/>
        <move id="rleg4" angle="-31.55760078712767"/>
        <move id="lleg5" angle="-4.563706208411837"/>
        <move id="rleg5" angle="-4.563706208411837"/>
        <move id="lleg6" angle="-28.582317597636084"/>
        <move id="rleg6" angle="28.582317597636084"/>
        <move id="larm1" angle="13.548245090323618"/>
        <move id="rarm1" angle="13.548245090323618"/>
        <move id="larm2" angle="59.55657384985591"/>
        <move id="rarm2" angle="-59.55657384985591"/>
        <move id="larm3" angle="-12.287266078947141"/>
        <move id="rarm3" angle="12.287266078947141"/>
        <move id="larm4" angle="-62.29903801698021"/>
        <move id="rarm4" angle="62.29903801698021"/>
    </slot>
</behavior>
