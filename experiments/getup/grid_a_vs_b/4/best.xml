<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.21228522317156923">
        <move id="lleg1" angle="-49.763211857669354"/>
        <move id="rleg1" angle="-88.6626387047868"/>
        <move id="lleg2" angle="44.83125551756315"/>
        <move id="rleg2" angle="-13.642656826855347"/>
        <move id="lleg3" angle="-14.307280114026625"/>
        <move id="rleg3" angle="96.94443188430789"/>
        <move id="lleg4" angle="-8.141680802785956"/>
        <move id="rleg4" angle="-22.877620198339883"/>
        <move id="lleg5" angle="-9.837587886531395"/>
        <move id="rleg5" angle="-9.443574695689293"/>
        <move id="lleg6" angle="-43.811072865572314"/>
        <move id="rleg6" angle="-6.733054821540389"/>
        <move id="larm1" angle="-24.314882468294144"/>
        <move id="rarm1" angle="26.70839978954031"/>
        <move id="larm2" angle="45.57679139459132"/>
        <move id="rarm2" angle="-29.26641231375308"/>
        <move id="larm3" angle="10.948994819913636"/>
        <move id="rarm3" angle="-78.87684858682928"/>
        <move id="larm4" angle="-48.310730882238886"/>
        <move id="rarm4" angle="26.73413995045635"/>
    </slot>
    <slot delta="0.18908957409959076">
        <move id="lleg1" angle="-63.104394997737785"/>
        <move id="rleg1" angle="-63.042093468301594"/>
        <move id="lleg2" angle="27.024439699783862"/>
        <move id="rleg2" angle="13.011219795504651"/>
        <move id="lleg3" angle="49.50432483770207"/>
        <move id="rleg3" angle="3.326169418397864"/>
        <move id="lleg4" angle="-85.77352230685962"/>
        <move id="rleg4" angle="-128.3474927925613"/>
        <move id="lleg5" angle="22.286884517064777"/>
        <move id="rleg5" angle="43.876699424710196"/>
        <move id="lleg6" angle="13.920065798098214"/>
        <move id="rleg6" angle="24.26234897650594"/>
        <move id="larm1" angle="-66.97178476949287"/>
        <move id="rarm1" angle="-5.71015160443514"/>
        <move id="larm2" angle="41.75442298079742"/>
        <move id="rarm2" angle="-60.60021397675225"/>
        <move id="larm3" angle="49.889166002711605"/>
        <move id="rarm3" angle="22.125713090708686"/>
        <move id="larm4" angle="-78.08916159382568"/>
        <move id="rarm4" angle="34.43741279761044"/>
    </slot>
    <slot delta="0.1605040269931487">
        <move id="lleg1" angle="-62.26112993960625"/>
        <move id="rleg1" angle="-23.877935961968404"/>
        <move id="lleg2" angle="43.96314663520151"/>
        <move id="rleg2" angle="-23.54615592843403"/>
        <move id="lleg3" angle="34.25013551614118"/>
        <move id="rleg3" angle="47.855729884043924"/>
        <move id="lleg4" angle="-23.212797149916554"/>
        <move id="rleg4" angle="-129.80941540041442"/>
        <move id="lleg5" angle="46.99668861568355"/>
        <move id="rleg5" angle="-30.48587392442804"/>
        <move id="lleg6" angle="-44.532448958961574"/>
        <move id="rleg6" angle="-5.996111233842235"/>
        <move id="larm1" angle="105.02265223828736"/>
        <move id="rarm1" angle="94.67912339670137"/>
        <move id="larm2" angle="73.83141041456558"/>
        <move id="rarm2" angle="-8.748119269653358"/>
        <move id="larm3" angle="11.144089174434455"/>
        <move id="rarm3" angle="70.86241545600124"/>
        <move id="larm4" angle="-14.13103867438754"/>
        <move id="rarm4" angle="10.781645134104279"/>
    </slot>
    <slot delta="0.26083808112190354">
        <move id="lleg1" angle="-1.311364665324632"/>
        <move id="rleg1" angle="-69.19300314138238"/>
        <move id="lleg2" angle="34.590079812658814"/>
        <move id="rleg2" angle="4.694012296686289"/>
        <move id="lleg3" angle="67.2867383570788"/>
        <move id="rleg3" angle="-7.3171277898572065"/>
        <move id="lleg4" angle="-19.797356015343055"/>
        <move id="rleg4" angle="-40.632977841267646"/>
        <move id="lleg5" angle="-30.478036737970633"/>
        <move id="rleg5" angle="3.853188899675274"/>
        <move id="lleg6" angle="-6.22796349218946"/>
        <move id="rleg6" angle="2.727652097088715"/>
        <move id="larm1" angle="-22.095107452778905"/>
        <move id="rarm1" angle="-10.902844690695318"/>
        <move id="larm2" angle="86.91339578973603"/>
        <move id="rarm2" angle="-63.5622707358681"/>
        <move id="larm3" angle="11.459427125273251"/>
        <move id="rarm3" angle="9.365792592243437"/>
        <move id="larm4" angle="-82.22500067026533"/>
        <move id="rarm4" angle="34.746736728622764"/>
    </slot>
    <slot delta="0.1365026992193113">
        <move id="lleg1" angle="-18.22689253004681"/>
        <move id="rleg1" angle="-89.44571824354023"/>
        <move id="lleg2" angle="-2.8209117594061937"/>
        <move id="rleg2" angle="-19.26294288187764"/>
        <move id="lleg3" angle="58.54346738503686"/>
        <move id="rleg3" angle="-19.364909574785404"/>
        <move id="lleg4" angle="-50.922992684516885"/>
        <move id="rleg4" angle="0.546228998288143"/>
        <move id="lleg5" angle="55.42689681829778"/>
        <move id="rleg5" angle="49.60752616265867"/>
        <move id="lleg6" angle="24.08526857557962"/>
        <move id="rleg6" angle="6.062743127454841"/>
        <move id="larm1" angle="117.8005517766607"/>
        <move id="rarm1" angle="-63.78634253469708"/>
        <move id="larm2" angle="23.216354916202942"/>
        <move id="rarm2" angle="-56.98557402127172"/>
        <move id="larm3" angle="41.39966988800849"/>
        <move id="rarm3" angle="-34.91074310866533"/>
        <move id="larm4" angle="-52.0820370795729"/>
        <move id="rarm4" angle="73.64283363897454"/>
    </slot>
    <slot delta="0.24624318282493818">
        <move id="lleg1" angle="-59.079680107384924"/>
        <move id="rleg1" angle="-26.139504600435124"/>
        <move id="lleg2" angle="40.749693645924026"/>
        <move id="rleg2" angle="24.07689740977669"/>
        <move id="lleg3" angle="90.72168472780079"/>
        <move id="rleg3" angle="-11.475439212882096"/>
        <move id="lleg4" angle="-115.82646469466742"/>
        <move id="rleg4" angle="-1.9453872032219124"/>
        <move id="lleg5" angle="-44.96376480239499"/>
        <move id="rleg5" angle="6.856248818000289"/>
        <move id="lleg6" angle="-9.930097203106932"/>
        <move id="rleg6" angle="37.26611216313465"/>
        <move id="larm1" angle="54.64177331672893"/>
        <move id="rarm1" angle="-34.16724060307679"/>
        <move id="larm2" angle="78.960211276341"/>
        <move id="rarm2" angle="-56.41807079356505"/>
        <move id="larm3" angle="71.783373940928"/>
        <move id="rarm3" angle="12.55757378929799"/>
        <move id="larm4" angle="-87.8742113357035"/>
        <move id="rarm4" angle="89.27311810975716"/>
    </slot>
    <slot delta="0.17689861171870985">
        <move id="lleg1" angle="-84.14550727273514"/>
        <move id="rleg1" angle="-41.458343884843906"/>
        <move id="lleg2" angle="12.574821057547545"/>
        <move id="rleg2" angle="-41.88288386993694"/>
        <move id="lleg3" angle="97.87507694073422"/>
        <move id="rleg3" angle="-24.980411563428987"/>
        <move id="lleg4" angle="-102.98779032016841"/>
        <move id="rleg4" angle="-103.38969810536533"/>
        <move id="lleg5" angle="54.65723056945281"/>
        <move id="rleg5" angle="24.094746920646656"/>
        <move id="lleg6" angle="21.77085757341119"/>
        <move id="rleg6" angle="20.017121527118924"/>
        <move id="larm1" angle="105.90626535088624"/>
        <move id="rarm1" angle="-8.156874311144108"/>
        <move id="larm2" angle="22.43628296744828"/>
        <move id="rarm2" angle="-12.38441836131669"/>
        <move id="larm3" angle="-25.821524223556736"/>
        <move id="rarm3" angle="106.17114981116374"/>
        <move id="larm4" angle="-23.55804021006533"/>
        <move id="rarm4" angle="7.3823501620626"/>
    </slot>
    <slot delta="0.10986511805971552">
        <move id="lleg1" angle="-60.200530700202556"/>
        <move id="rleg1" angle="-22.81834626800223"/>
        <move id="lleg2" angle="-24.111853402065705"/>
        <move id="rleg2" angle="-34.6951488600202"/>
        <move id="lleg3" angle="31.637139688511198"/>
        <move id="rleg3" angle="16.937671370392202"/>
        <move id="lleg4" angle="-13.759307032886767"/>
        <move id="rleg4" angle="-73.23977523365521"/>
        <move id="lleg5" angle="-20.869070331759815"/>
        <move id="rleg5" angle="-44.87509326849574"/>
        <move id="lleg6" angle="10.466043758260739"/>
        <move id="rleg6" angle="-11.106698510029762"/>
        <move id="larm1" angle="107.74422807667868"/>
        <move id="rarm1" angle="88.45642697070123"/>
        <move id="larm2" angle="15.942737531969481"/>
        <move id="rarm2" angle="-84.91080540218395"/>
        <move id="larm3" angle="-94.50381164035868"/>
        <move id="rarm3" angle="-60.87637771450797"/>
        <move id="larm4" angle="-78.34980897320582"/>
        <move id="rarm4" angle="31.918774258178516"/>
    </slot>
    <slot delta="0.2999932703945928">
        <move id="lleg1" angle="-44.809094908783585"/>
        <move id="rleg1" angle="-73.2880156098885"/>
        <move id="lleg2" angle="25.979394200172806"/>
        <move id="rleg2" angle="-1.203043725010268"/>
        <move id="lleg3" angle="92.45381542755591"/>
        <move id="rleg3" angle="59.50438797136928"/>
        <move id="lleg4" angle="-126.26973826782901"/>
        <move id="rleg4" angle="-123.12365425410215"/>
        <move id="lleg5" angle="70.58484101500073"/>
        <move id="rleg5" angle="27.300396545130766"/>
        <move id="lleg6" angle="-19.9189577013101"/>
        <move id="rleg6" angle="6.825131193685522"/>
        <move id="larm1" angle="108.33535242400076"/>
        <move id="rarm1" angle="47.209784056947754"/>
        <move id="larm2" angle="20.89860070092321"/>
        <move id="rarm2" angle="0.40502367839783915"/>
        <move id="larm3" angle="114.06268831751747"/>
        <move id="rarm3" angle="-57.54215640554131"/>
        <move id="larm4" angle="0.8295996679238016"/>
        <move id="rarm4" angle="70.94486820176387"/>
    </slot>
    <slot delta="0.1406504606079867">
        <move id="lleg1" angle="-41.84095410764579"/>
        <move id="rleg1" angle="-69.22774531622494"/>
        <move id="lleg2" angle="44.88126771068653"/>
        <move id="rleg2" angle="-42.56971396582045"/>
        <move id="lleg3" angle="-24.711779812402487"/>
        <move id="rleg3" angle="27.767338089872993"/>
        <move id="lleg4" angle="-107.0330267122844"/>
        <move id="rleg4" angle="-93.68266974245637"/>
        <move id="lleg5" angle="-44.399704684531955"/>
        <move id="rleg5" angle="-21.252493295254023"/>
        <move id="lleg6" angle="-40.00931304888327"/>
        <move id="rleg6" angle="1.6458284375123284"/>
        <move id="larm1" angle="32.16097526035294"/>
        <move id="rarm1" angle="70.09121416406914"/>
        <move id="larm2" angle="4.6750287852844545"/>
        <move id="rarm2" angle="-83.03975239294012"/>
        <move id="larm3" angle="28.92924151946805"/>
        <move id="rarm3" angle="90.39736072429879"/>
        <move id="larm4" angle="-58.94450071456966"/>
        <move id="rarm4" angle="73.61056975425446"/>
    </slot>
</behavior>
