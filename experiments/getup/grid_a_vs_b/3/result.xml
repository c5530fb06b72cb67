<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.26530320817971287">
        <move id="lleg1" angle="-1.1085297258879905"/>
        <move id="rleg1" angle="-87.79275951316318"/>
        <move id="lleg2" angle="22.289786659301775"/>
        <move id="rleg2" angle="-19.400478139681184"/>
        <move id="lleg3" angle="99.54867049881314"/>
        <move id="rleg3" angle="-12.38212799704872"/>
        <move id="lleg4" angle="-20.400802852333598"/>
        <move id="rleg4" angle="-28.13421235589928"/>
        <move id="lleg5" angle="-13.761103440951342"/>
        <move id="rleg5" angle="59.00118255579741"/>
        <move id="lleg6" angle="-14.678450507543687"/>
        <move id="rleg6" angle="19.834018679021646"/>
        <move id="larm1" angle="53.81590866446267"/>
        <move id="rarm1" angle="29.450534030850932"/>
        <move id="larm2" angle="26.038461054074595"/>
        <move id="rarm2" angle="-7.734723878880004"/>
        <move id="larm3" angle="77.89976033666231"/>
        <move id="rarm3" angle="70.31183000656519"/>
        <move id="larm4" angle="-42.87194890097433"/>
        <move id="rarm4" angle="17.02953323772345"/>
    </slot>
    <slot delta="0.27452269109563876">
        <move id="lleg1" angle="-28.61663394127261"/>
        <move id="rleg1" angle="-27.034804276524994"/>
        <move id="lleg2" angle="0.592778949932768"/>
        <move id="rleg2" angle="-42.95848554835928"/>
        <move id="lleg3" angle="13.83841475002626"/>
        <move id="rleg3" angle="-7.269924362227606"/>
        <move id="lleg4" angle="-24.68275105235186"/>
        <move id="rleg4" angle="-50.615344545783415"/>
        <move id="lleg5" angle="19.115889090363837"/>
        <move id="rleg5" angle="-27.47423434135204"/>
        <move id="lleg6" angle="-0.7155421127933366"/>
        <move id="rleg6" angle="1.3394291475920035"/>
        <move id="larm1" angle="-65.05444742279937"/>
        <move id="rarm1" angle="18.583342174054067"/>
        <move id="larm2" angle="89.84685178570555"/>
        <move id="rarm2" angle="-83.52990557790295"/>
        <move id="larm3" angle="95.95776396701974"/>
        <move id="rarm3" angle="-114.53017941239752"/>
        <move id="larm4" angle="-34.12883260253991"/>
        <move id="rarm4" angle="77.28334052035692"/>
    </slot>
    <slot delta="0.2091200232757546">
        <move id="lleg1" angle="-61.57941586524406"/>
        <move id="rleg1" angle="-51.17249059898416"/>
        <move id="lleg2" angle="13.767977816010642"/>
        <move id="rleg2" angle="-37.677362157441515"/>
        <move id="lleg3" angle="33.518906522830335"/>
        <move id="rleg3" angle="98.75315878997743"/>
        <move id="lleg4" angle="-73.11711128327248"/>
        <move id="rleg4" angle="-34.824194909233526"/>
        <move id="lleg5" angle="-24.574598751696687"/>
        <move id="rleg5" angle="48.36553825158602"/>
        <move id="lleg6" angle="-4.872605041839172"/>
        <move id="rleg6" angle="5.461799265798469"/>
        <move id="larm1" angle="8.034976295062862"/>
        <move id="rarm1" angle="72.7436171159464"/>
        <move id="larm2" angle="2.5977520972441335"/>
        <move id="rarm2" angle="-38.537581094411145"/>
        <move id="larm3" angle="70.92467279386877"/>
        <move id="rarm3" angle="98.23715666869178"/>
        <move id="larm4" angle="-45.43772768605675"/>
        <move id="rarm4" angle="60.424410232532296"/>
    </slot>
    <slot delta="0.22812995040277537">
        <move id="lleg1" angle="-22.751355710032044"/>
        <move id="rleg1" angle="-81.827921407688"/>
        <move id="lleg2" angle="-1.490150749195788"/>
        <move id="rleg2" angle="-0.9513235053434457"/>
        <move id="lleg3" angle="94.57916517030588"/>
        <move id="rleg3" angle="-22.53902683629333"/>
        <move id="lleg4" angle="-63.57656645256213"/>
        <move id="rleg4" angle="-8.822618034303517"/>
        <move id="lleg5" angle="20.298805436414426"/>
        <move id="rleg5" angle="26.933165525843194"/>
        <move id="lleg6" angle="-39.261387886041135"/>
        <move id="rleg6" angle="-16.34000722216021"/>
        <move id="larm1" angle="88.91855773823248"/>
        <move id="rarm1" angle="118.8885235360698"/>
        <move id="larm2" angle="25.624271165397698"/>
        <move id="rarm2" angle="-21.650014449823544"/>
        <move id="larm3" angle="119.80662159934433"/>
        <move id="rarm3" angle="90.2548854285639"/>
        <move id="larm4" angle="-49.07528928812273"/>
        <move id="rarm4" angle="49.46613883441819"/>
    </slot>
    <slot delta="0.18946438370506555">
        <move id="lleg1" angle="-23.252349419527334"/>
        <move id="rleg1" angle="-79.37267312918"/>
        <move id="lleg2" angle="-23.321513389008366"/>
        <move id="rleg2" angle="-28.813992942780274"/>
        <move id="lleg3" angle="18.86749330496457"/>
        <move id="rleg3" angle="86.55210047481533"/>
        <move id="lleg4" angle="-96.79924380702573"/>
        <move id="rleg4" angle="-97.8546453603749"/>
        <move id="lleg5" angle="6.467138011648068"/>
        <move id="rleg5" angle="10.746692505145681"/>
        <move id="lleg6" angle="-30.457519773548718"/>
        <move id="rleg6" angle="-19.838816564728713"/>
        <move id="larm1" angle="91.39327945099338"/>
        <move id="rarm1" angle="-93.86138814502999"/>
        <move id="larm2" angle="9.225073119332354"/>
        <move id="rarm2" angle="-20.168932769014745"/>
        <move id="larm3" angle="-59.233194662366216"/>
        <move id="rarm3" angle="3.8165883518006183"/>
        <move id="larm4" angle="-62.73495137869871"/>
        <move id="rarm4" angle="10.443933629757526"/>
    </slot>
    <slot delta="0.2936153114279545">
        <move id="lleg1" angle="-56.13801908182242"/>
        <move id="rleg1" angle="-73.92088993640739"/>
        <move id="lleg2" angle="44.997783544896095"/>
        <move id="rleg2" angle="13.409221932005693"/>
        <move id="lleg3" angle="89.01349579869833"/>
        <move id="rleg3" angle="6.859167634353092"/>
        <move id="lleg4" angle="-117.58871833807538"/>
        <move id="rleg4" angle="-27.67078761010805"/>
        <move id="lleg5" angle="23.77218374148123"/>
        <move id="rleg5" angle="-37.86147131373923"/>
        <move id="lleg6" angle="-33.460432156982094"/>
        <move id="rleg6" angle="-1.800011624143778"/>
        <move id="larm1" angle="-119.11273170851861"/>
        <move id="rarm1" angle="72.34141104436206"/>
        <move id="larm2" angle="72.20378377168018"/>
        <move id="rarm2" angle="-48.795644665398875"/>
        <move id="larm3" angle="-11.407820529747283"/>
        <move id="rarm3" angle="20.56058506131292"/>
        <move id="larm4" angle="-59.33071004619444"/>
        <move id="rarm4" angle="30.005126808198497"/>
    </slot>
    <slot delta="0.11775638217738524">
        <move id="lleg1" angle="-4.049152566214673"/>
        <move id="rleg1" angle="-54.25742402042013"/>
        <move id="lleg2" angle="38.79337500247688"/>
        <move id="rleg2" angle="6.49029632165017"/>
        <move id="lleg3" angle="98.27605482119445"/>
        <move id="rleg3" angle="71.74398774983797"/>
        <move id="lleg4" angle="-76.7037878557501"/>
        <move id="rleg4" angle="-2.1284286995010717"/>
        <move id="lleg5" angle="3.682669532208905"/>
        <move id="rleg5" angle="48.23574392307526"/>
        <move id="lleg6" angle="-41.971931569503184"/>
        <move id="rleg6" angle="35.56945234962778"/>
        <move id="larm1" angle="106.71474898812475"/>
        <move id="rarm1" angle="116.62205623874631"/>
        <move id="larm2" angle="67.37043292406383"/>
        <move id="rarm2" angle="-87.25663507205711"/>
        <move id="larm3" angle="64.67322246360534"/>
        <move id="rarm3" angle="30.99913523229968"/>
        <move id="larm4" angle="-47.57158758484334"/>
        <move id="rarm4" angle="89.24367835956622"/>
    </slot>
    <slot delta="0.17970165834677476">
        <move id="lleg1" angle="-40.699822487106715"/>
        <move id="rleg1" angle="-82.08947960264553"/>
        <move id="lleg2" angle="20.480295234268304"/>
        <move id="rleg2" angle="24.99960577910585"/>
        <move id="lleg3" angle="-7.81582119937746"/>
        <move id="rleg3" angle="34.74460132678555"/>
        <move id="lleg4" angle="-46.1901438082558"/>
        <move id="rleg4" angle="-71.88411718712179"/>
        <move id="lleg5" angle="33.07957786791974"/>
        <move id="rleg5" angle="47.92754436912857"/>
        <move id="lleg6" angle="13.191081594955946"/>
        <move id="rleg6" angle="2.1889679781881135"/>
        <move id="larm1" angle="119.90134010917258"/>
        <move id="rarm1" angle="85.02945306762864"/>
        <move id="larm2" angle="26.14290192240926"/>
        <move id="rarm2" angle="-91.86988126829999"/>
        <move id="larm3" angle="11.038484623549962"/>
        <move id="rarm3" angle="-96.71170146798626"/>
        <move id="larm4" angle="-52.93126964496725"/>
        <move id="rarm4" angle="6.768937040648401"/>
    </slot>
    <slot delta="0.2226143873935736">
        <move id="lleg1" angle="-48.64092725436493"/>
        <move id="rleg1" angle="-86.67249733096926"/>
        <move id="lleg2" angle="32.19505763270918"/>
        <move id="rleg2" angle="12.08708304709917"/>
        <move id="lleg3" angle="77.37602035305031"/>
        <move id="rleg3" angle="50.478885242336176"/>
        <move id="lleg4" angle="-129.99992313168653"/>
        <move id="rleg4" angle="-72.38196525562464"/>
        <move id="lleg5" angle="-16.72961174355242"/>
        <move id="rleg5" angle="0.2894172675781732"/>
        <move id="lleg6" angle="-22.922087146144154"/>
        <move id="rleg6" angle="-9.008118778464736"/>
        <move id="larm1" angle="92.36026769117352"/>
        <move id="rarm1" angle="27.22404521535826"/>
        <move id="larm2" angle="25.917913713209472"/>
        <move id="rarm2" angle="-29.725520773580158"/>
        <move id="larm3" angle="-69.2494574177853"/>
        <move id="rarm3" angle="-2.809089977428357"/>
        <move id="larm4" angle="-35.41444981621525"/>
        <move id="rarm4" angle="45.489934475988356"/>
    </slot>
    <slot delta="0.2575009790547843">
        <move id="lleg1" angle="-21.144340527903594"/>
        <move id="rleg1" angle="-82.01764155662504"/>
        <move id="lleg2" angle="13.5142880157521"/>
        <move id="rleg2" angle="-36.55177839371977"/>
        <move id="lleg3" angle="49.772113940758686"/>
        <move id="rleg3" angle="61.0849347867013"/>
        <move id="lleg4" angle="-32.695587453364965"/>
        <move id="rleg4" angle="-53.29753913225639"/>
        <move id="lleg5" angle="-43.98019845701249"/>
        <move id="rleg5" angle="-44.88938935653898"/>
        <move id="lleg6" angle="10.662133357248393"/>
        <move id="rleg6" angle="22.384198002339026"/>
        <move id="larm1" angle="-75.56004794491744"/>
        <move id="rarm1" angle="76.14532343888165"/>
        <move id="larm2" angle="71.31566223852909"/>
        <move id="rarm2" angle="-25.022036008168953"/>
        <move id="larm3" angle="-119.25588671523714"/>
        <move id="rarm3" angle="119.96228426715824"/>
        <move id="larm4" angle="-54.64974599136387"/>
        <move id="rarm4" angle="46.05912346107518"/>
    </slot>
</behavior>
