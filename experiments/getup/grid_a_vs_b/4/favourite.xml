<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.2999336319563686">
        <move id="lleg1" angle="-62.71109230806718"/>
        <move id="rleg1" angle="-63.830369673582744"/>
        <move id="lleg2" angle="-24.962173944286572"/>
        <move id="rleg2" angle="-43.720910783764346"/>
        <move id="lleg3" angle="-16.806786399816666"/>
        <move id="rleg3" angle="78.75546198208025"/>
        <move id="lleg4" angle="-19.244210255161164"/>
        <move id="rleg4" angle="-101.95450762971458"/>
        <move id="lleg5" angle="66.85168200610411"/>
        <move id="rleg5" angle="-41.65490797419304"/>
        <move id="lleg6" angle="-28.56937039089704"/>
        <move id="rleg6" angle="3.590945229734068"/>
        <move id="larm1" angle="-7.190978648618639"/>
        <move id="rarm1" angle="104.60696961265181"/>
        <move id="larm2" angle="27.521474216805153"/>
        <move id="rarm2" angle="-27.81974604133822"/>
        <move id="larm3" angle="-112.36553000770344"/>
        <move id="rarm3" angle="8.684902713264435"/>
        <move id="larm4" angle="-76.64444254729155"/>
        <move id="rarm4" angle="33.157387490883075"/>
    </slot>
    <slot delta="0.21262411533594566">
        <move id="lleg1" angle="-14.567448448807156"/>
        <move id="rleg1" angle="-74.70282651853064"/>
        <move id="lleg2" angle="-11.74507358502883"/>
        <move id="rleg2" angle="-32.63971678756077"/>
        <move id="lleg3" angle="57.02582984217868"/>
        <move id="rleg3" angle="54.36190769090011"/>
        <move id="lleg4" angle="-33.79632267951553"/>
        <move id="rleg4" angle="-119.55818763570178"/>
        <move id="lleg5" angle="-20.793112871703105"/>
        <move id="rleg5" angle="-43.82326009492478"/>
        <move id="lleg6" angle="18.052781955045447"/>
        <move id="rleg6" angle="-24.864739296524686"/>
        <move id="larm1" angle="110.840093935496"/>
        <move id="rarm1" angle="-105.89246485579127"/>
        <move id="larm2" angle="7.446900465271547"/>
        <move id="rarm2" angle="-78.06656878336005"/>
        <move id="larm3" angle="119.39947990259459"/>
        <move id="rarm3" angle="-119.3619949021979"/>
        <move id="larm4" angle="-15.809981490150022"/>
        <move id="rarm4" angle="26.080275649962385"/>
    </slot>
    <slot delta="0.25729289521710225">
        <move id="lleg1" angle="-21.64606399848023"/>
        <move id="rleg1" angle="-74.78227019927402"/>
        <move id="lleg2" angle="16.084485542658058"/>
        <move id="rleg2" angle="-9.951939572599883"/>
        <move id="lleg3" angle="94.98471138094354"/>
        <move id="rleg3" angle="56.38344712458232"/>
        <move id="lleg4" angle="-125.34901250659809"/>
        <move id="rleg4" angle="-91.16740221849145"/>
        <move id="lleg5" angle="-7.066783855767731"/>
        <move id="rleg5" angle="-34.5921980994562"/>
        <move id="lleg6" angle="-11.919716517821143"/>
        <move id="rleg6" angle="34.414377058139465"/>
        <move id="larm1" angle="88.41146630030751"/>
        <move id="rarm1" angle="116.56792782073789"/>
        <move id="larm2" angle="66.36893233529177"/>
        <move id="rarm2" angle="-75.21542387759295"/>
        <move id="larm3" angle="-45.64608930597949"/>
        <move id="rarm3" angle="45.200147185672606"/>
        <move id="larm4" angle="-28.227031263501885"/>
        <move id="rarm4" angle="1.751800865044622"/>
    </slot>
    <slot delta="0.24751885956556405">
        <move id="lleg1" angle="0.9828128028987777"/>
        <move id="rleg1" angle="-45.11650829521876"/>
        <move id="lleg2" angle="16.2541786083274"/>
        <move id="rleg2" angle="-11.264034898633746"/>
        <move id="lleg3" angle="41.69741313848546"/>
        <move id="rleg3" angle="44.973164258107076"/>
        <move id="lleg4" angle="-26.449557885171174"/>
        <move id="rleg4" angle="-95.79887888557451"/>
        <move id="lleg5" angle="-29.84223047736551"/>
        <move id="rleg5" angle="13.379910604175173"/>
        <move id="lleg6" angle="-16.80263605116164"/>
        <move id="rleg6" angle="-12.716415312725607"/>
        <move id="larm1" angle="107.13005761469118"/>
        <move id="rarm1" angle="41.00974461384358"/>
        <move id="larm2" angle="86.79703398482789"/>
        <move id="rarm2" angle="-27.227041529501975"/>
        <move id="larm3" angle="48.227792420998"/>
        <move id="rarm3" angle="27.940163052725055"/>
        <move id="larm4" angle="-59.27710819436648"/>
        <move id="rarm4" angle="6.911453141585312"/>
    </slot>
    <slot delta="0.2729501627711008">
        <move id="lleg1" angle="-33.81288896965587"/>
        <move id="rleg1" angle="-27.04848276326382"/>
        <move id="lleg2" angle="-3.8711302862503203"/>
        <move id="rleg2" angle="7.131006128470872"/>
        <move id="lleg3" angle="33.73708431006952"/>
        <move id="rleg3" angle="8.536113330848934"/>
        <move id="lleg4" angle="-20.796318059233286"/>
        <move id="rleg4" angle="-1.3454694887090284"/>
        <move id="lleg5" angle="28.9665542763058"/>
        <move id="rleg5" angle="-39.25044794363736"/>
        <move id="lleg6" angle="-22.85252853976595"/>
        <move id="rleg6" angle="-24.76181923663474"/>
        <move id="larm1" angle="85.8756336286532"/>
        <move id="rarm1" angle="32.643506750680686"/>
        <move id="larm2" angle="40.85091580678416"/>
        <move id="rarm2" angle="-77.86309786778656"/>
        <move id="larm3" angle="-114.31812886796911"/>
        <move id="rarm3" angle="-52.76709184684364"/>
        <move id="larm4" angle="-83.86392961230479"/>
        <move id="rarm4" angle="77.02935225727065"/>
    </slot>
    <slot delta="0.13256245809446895">
        <move id="lleg1" angle="-81.26646870877228"/>
        <move id="rleg1" angle="-15.706941892349477"/>
        <move id="lleg2" angle="21.817097312913084"/>
        <move id="rleg2" angle="-44.30929431097381"/>
        <move id="lleg3" angle="51.43221498628844"/>
        <move id="rleg3" angle="28.352756324894393"/>
        <move id="lleg4" angle="-14.935037021553725"/>
        <move id="rleg4" angle="-31.931810918350948"/>
        <move id="lleg5" angle="-14.662351371375951"/>
        <move id="rleg5" angle="-15.697723735473787"/>
        <move id="lleg6" angle="4.7952090531791995"/>
        <move id="rleg6" angle="26.709390380333687"/>
        <move id="larm1" angle="32.62138004641558"/>
        <move id="rarm1" angle="33.10589560350975"/>
        <move id="larm2" angle="60.44506313101222"/>
        <move id="rarm2" angle="-58.21529606460921"/>
        <move id="larm3" angle="-0.14752405825562676"/>
        <move id="rarm3" angle="59.33582800465099"/>
        <move id="larm4" angle="-59.76088469653509"/>
        <move id="rarm4" angle="47.55730461748447"/>
    </slot>
    <slot delta="0.29890888543378097">
        <move id="lleg1" angle="-24.572014274627918"/>
        <move id="rleg1" angle="-11.270757806319025"/>
        <move id="lleg2" angle="-15.04389034426944"/>
        <move id="rleg2" angle="-18.3368516389541"/>
        <move id="lleg3" angle="65.0890389037332"/>
        <move id="rleg3" angle="50.51961814127877"/>
        <move id="lleg4" angle="-128.44938210939682"/>
        <move id="rleg4" angle="-112.28826543689519"/>
        <move id="lleg5" angle="37.745636223276094"/>
        <move id="rleg5" angle="-26.37929116060498"/>
        <move id="lleg6" angle="-0.13084378913259798"/>
        <move id="rleg6" angle="-22.499406694690204"/>
        <move id="larm1" angle="-28.25445553462238"/>
        <move id="rarm1" angle="83.4853011630958"/>
        <move id="larm2" angle="32.69891422761883"/>
        <move id="rarm2" angle="0.8734081063200563"/>
        <move id="larm3" angle="87.85765129649432"/>
        <move id="rarm3" angle="41.380530151691474"/>
        <move id="larm4" angle="-4.291099382797526"/>
        <move id="rarm4" angle="15.754986097524792"/>
    </slot>
    <slot delta="0.23503079302395755">
        <move id="lleg1" angle="-67.31979847631894"/>
        <move id="rleg1" angle="-43.88291584285927"/>
        <move id="lleg2" angle="6.001608137809203"/>
        <move id="rleg2" angle="-39.73034959425983"/>
        <move id="lleg3" angle="38.77502935594587"/>
        <move id="rleg3" angle="2.5705400798195583"/>
        <move id="lleg4" angle="-77.64238044639627"/>
        <move id="rleg4" angle="-22.693187591923547"/>
        <move id="lleg5" angle="19.32115580057352"/>
        <move id="rleg5" angle="40.982212855333444"/>
        <move id="lleg6" angle="22.224156438741304"/>
        <move id="rleg6" angle="0.4574006242608277"/>
        <move id="larm1" angle="-119.45300948213888"/>
        <move id="rarm1" angle="-31.026693460030543"/>
        <move id="larm2" angle="71.64064440440029"/>
        <move id="rarm2" angle="-68.27589830313397"/>
        <move id="larm3" angle="-10.42942031002788"/>
        <move id="rarm3" angle="-41.80735724528037"/>
        <move id="larm4" angle="-32.23015529193428"/>
        <move id="rarm4" angle="20.190851394988336"/>
    </slot>
    <slot delta="0.273071139493717">
        <move id="lleg1" angle="-39.56032720529472"/>
        <move id="rleg1" angle="-9.410913333447894"/>
        <move id="lleg2" angle="-2.9579360146691016"/>
        <move id="rleg2" angle="-33.196267405765894"/>
        <move id="lleg3" angle="46.661481233718874"/>
        <move id="rleg3" angle="87.97812656176514"/>
        <move id="lleg4" angle="-85.9163156498"/>
        <move id="rleg4" angle="-73.8518258149218"/>
        <move id="lleg5" angle="-26.07529716682478"/>
        <move id="rleg5" angle="-40.59705029787533"/>
        <move id="lleg6" angle="4.650285924890454"/>
        <move id="rleg6" angle="27.23202706348512"/>
        <move id="larm1" angle="-110.95441260870079"/>
        <move id="rarm1" angle="102.00149144696344"/>
        <move id="larm2" angle="70.08883327503743"/>
        <move id="rarm2" angle="-37.182238209277145"/>
        <move id="larm3" angle="-28.518944152618317"/>
        <move id="rarm3" angle="-34.611980924705435"/>
        <move id="larm4" angle="-78.38841453113326"/>
        <move id="rarm4" angle="-0.6843337517670143"/>
    </slot>
    <slot delta="0.2488634200933845">
        <move id="lleg1" angle="-36.46054775160595"/>
        <move id="rleg1" angle="-85.04718078626897"/>
        <move id="lleg2" angle="-1.6120218461507996"/>
        <move id="rleg2" angle="-31.47308382943565"/>
        <move id="lleg3" angle="0.15653920311983072"/>
        <move id="rleg3" angle="75.49015972006474"/>
        <move id="lleg4" angle="-72.2778522138235"/>
        <move id="rleg4" angle="-72.97938293603686"/>
        <move id="lleg5" angle="-23.410631367514092"/>
        <move id="rleg5" angle="28.99474192688004"/>
        <move id="lleg6" angle="20.48889117019057"/>
        <move id="rleg6" angle="3.0245645400960335"/>
        <move id="larm1" angle="75.29724316634257"/>
        <move id="rarm1" angle="-119.9576926812945"/>
        <move id="larm2" angle="68.93849554626773"/>
        <move id="rarm2" angle="-60.70644316046372"/>
        <move id="larm3" angle="-39.80117052622333"/>
        <move id="rarm3" angle="45.890766406709545"/>
        <move id="larm4" angle="-78.34322428368822"/>
        <move id="rarm4" angle="61.373799819043846"/>
    </slot>
</behavior>
