<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES get-up (pycma mean)" auto_head="0" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="direct" behaviour.profile="sinusoidal">
    <slot delta="0.48027761701995647">
        <move id="2" angle="-4.66353354759454"/>
        <move id="3" angle="-4.66353354759454"/>
        <move id="4" angle="5.792567936791084"/>
        <move id="5" angle="5.792567936791084"/>
        <move id="6" angle="64.99485829713204"/>
        <move id="7" angle="64.99485829713204"/>
        <move id="8" angle="-4.1837392838237975"/>
        <move id="9" angle="-4.1837392838237975"/>
        <move id="10" angle="73.33270017383784"/>
        <move id="11" angle="73.33270017383784"/>
        <move id="12" angle="-27.812462771761016"/>
        <move id="13" angle="-27.812462771761016"/>
        <move id="14" angle="41.97392993002616"/>
        <move id="15" angle="41.97392993002616"/>
        <move id="16" angle="82.34926507522934"/>
        <move id="17" angle="82.34926507522934"/>
        <move id="18" angle="-15.585650141637743"/>
        <move id="19" angle="-15.585650141637743"/>
        <move id="20" angle="26.367129697343515"/>
        <move id="21" angle="26.367129697343515"/>
    </slot>
    <slot delta="0.1445807821405553">
        <move id="2" angle="-66.52193466383576"/>
        <move id="3" angle="-66.52193466383576"/>
        <move id="4" angle="44.967565268720534"/>
        <move id="5" angle="44.967565268720534"/>
        <move id="6" angle="55.806356935572126"/>
        <move id="7" angle="55.806356935572126"/>
        <move id="8" angle="-31.007696594262"/>
        <move id="9" angle="-31.007696594262"/>
        <move id="10" angle="-7.4545174380140296"/>
        <move id="11" angle="-7.4545174380140296"/>
        <move id="12" angle="-11.662800758002696"/>
        <move id="13" angle="-11.662800758002696"/>
        <move id="14" angle="-21.399301977579555"/>
        <move id="15" angle="-21.399301977579555"/>
        <move id="16" angle="43.70944586762535"/>
        <move id="17" angle="43.70944586762535"/>
        <move id="18" angle="51.719524991874565"/>
        <move id="19" angle="51.719524991874565"/>
        <move id="20" angle="88.09172034073417"/>
        <move id="21" angle="88.09172034073417"/>
    </slot>
    <slot delta="0.061947999644569166">
        <move id="2" angle="-87.55115300267903"/>
        <move id="3" angle="-87.55115300267903"/>
        <move id="4" angle="42.7946497330565"/>
        <move id="5" angle="42.7946497330565"/>
        <move id="6" angle="83.29068423642524"/>
        <move id="7" angle="83.29068423642524"/>
        <move id="8" angle="-129.9737649073755"/>
        <move id="9" angle="-129.9737649073755"/>
        <move id="10" angle="4.817803335523877"/>
        <move id="11" angle="4.817803335523877"/>
        <move id="12" angle="1.394905129026938"/>
        <move id="13" angle="1.394905129026938"/>
        <move id="14" angle="81.16818221340425"/>
        <move id="15" angle="81.16818221340425"/>
        <move id="16" angle="4.2656058076662555"/>
        <move id="17" angle="4.2656058076662555"/>
        <move id="18" angle="14.677634876827184"/>
        <move id="19" angle="14.677634876827184"/>
        <move id="20" angle="-0.9500687023156758"/>
        <move id="21" angle="-0.9500687023156758"/>
    </slot>
    <slot delta="0.08533622995046139">
        <move id="2" angle="-63.236049345711606"/>
        <move id="3" angle="-63.236049345711606"/>
        <move id="4" angle="44.34200291446423"/>
        <move id="5" angle="44.34200291446423"/>
        <move id="6" angle="27.95961481385035"/>
        <move id="7" angle="27.95961481385035"/>
        <move id="8" angle="-72.56649006004784"/>
        <move id="9" angle="-72.56649006004784"/>
        <move id="10" angle="-11.965447784314968"/>
        <move id="11" angle="-11.965447784314968"/>
        <move id="12" angle="-39.14224238181016"/>
        <move id="13" angle="-39.14224238181016"/>
        <move id="14" angle="117.4617624610499"/>
        <move id="15" angle="117.4617624610499"/>
        <move id="16" angle="73.64633526192856"/>
        <move id="17" angle="73.64633526192856"/>
        <move id="18" angle="-111.42336898879641"/>
        <move id="19" angle="-111.42336898879641"/>
        <move id="20" angle="20.876320221429324"/>
        <move id="21" angle="20.876320221429324"/>
    </slot>
    <slot delta="0.3738345028980618">
        <move id="2" angle="-42.94542210418565"/>
        <move id="3" angle="-42.94542210418565"/>
        <move id="4" angle="14.565097044672711"/>
        <move id="5" angle="14.565097044672711"/>
        <move id="6" angle="18.285611735838714"/>
        <move id="7" angle="18.285611735838714"/>
        <move id="8" angle="-31.55760078712767"/>
        <move id="9" angle="-31.55760078712767"/>
        <move id="10" angle="-4.563706208411837"/>
        <move id="11" angle="-4.563706208411837"/>
        <move id="12" angle="-28.582317597636084"/>
        <move id="13" angle="-28.582317597636084"/>
        <move id="14" angle="13.548245090323618"/>
        <move id="15" angle="13.548245090323618"/>
        <move id="16" angle="59.55657384985591"/>
        <move id="17" angle="59.55657384985591"/>
        <move id="18" angle="12.287266078947141"/>
        <move id="19" angle="12.287266078947141"/>
        <move id="20" angle="62.29903801698021"/>
        <move id="21" angle="62.29903801698021"/>
    </slot>
</behavior>
