<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.18267722012962345">
        <move id="lleg1" angle="-60.164977867018365"/>
        <move id="rleg1" angle="-8.037604786256153"/>
        <move id="lleg2" angle="2.3178405557412916"/>
        <move id="rleg2" angle="-37.07458486730197"/>
        <move id="lleg3" angle="19.039528283208753"/>
        <move id="rleg3" angle="-19.862070711147453"/>
        <move id="lleg4" angle="-49.486077017804305"/>
        <move id="rleg4" angle="-66.70860748765243"/>
        <move id="lleg5" angle="16.001247303294377"/>
        <move id="rleg5" angle="43.64791153799007"/>
        <move id="lleg6" angle="-3.1801745900059615"/>
        <move id="rleg6" angle="-0.7410190146041664"/>
        <move id="larm1" angle="-107.54743175541225"/>
        <move id="rarm1" angle="-117.26913446523088"/>
        <move id="larm2" angle="66.01233595973184"/>
        <move id="rarm2" angle="-64.16865631276212"/>
        <move id="larm3" angle="-118.822707874016"/>
        <move id="rarm3" angle="-44.690398206264945"/>
        <move id="larm4" angle="-16.086154310107645"/>
        <move id="rarm4" angle="46.83398417803415"/>
    </slot>
    <slot delta="0.15052211958756662">
        <move id="lleg1" angle="-42.918180866331305"/>
        <move id="rleg1" angle="-35.17566683005439"/>
        <move id="lleg2" angle="42.14517765743847"/>
        <move id="rleg2" angle="-20.24939624649681"/>
        <move id="lleg3" angle="27.811396813381805"/>
        <move id="rleg3" angle="28.797821996167897"/>
        <move id="lleg4" angle="-106.0342108537115"/>
        <move id="rleg4" angle="-107.40534935045528"/>
        <move id="lleg5" angle="43.60423444260945"/>
        <move id="rleg5" angle="-1.7712196394630695"/>
        <move id="lleg6" angle="22.005296159519958"/>
        <move id="rleg6" angle="-14.220725256198367"/>
        <move id="larm1" angle="18.081252757166496"/>
        <move id="rarm1" angle="82.55187734008378"/>
        <move id="larm2" angle="60.1858734147076"/>
        <move id="rarm2" angle="-75.78794439509336"/>
        <move id="larm3" angle="84.79696625297392"/>
        <move id="rarm3" angle="50.47253629993456"/>
        <move id="larm4" angle="-7.1857781380967936"/>
        <move id="rarm4" angle="8.710679093940438"/>
    </slot>
    <slot delta="0.15679469974015042">
        <move id="lleg1" angle="-87.08833933098676"/>
        <move id="rleg1" angle="-42.421204975826306"/>
        <move id="lleg2" angle="35.859206966377045"/>
        <move id="rleg2" angle="-42.52609881421243"/>
        <move id="lleg3" angle="22.498337973529566"/>
        <move id="rleg3" angle="8.075130004544107"/>
        <move id="lleg4" angle="-122.48885835054311"/>
        <move id="rleg4" angle="-32.66162827864116"/>
        <move id="lleg5" angle="74.24398417498958"/>
        <move id="rleg5" angle="17.584944469516813"/>
        <move id="lleg6" angle="-12.268286054340393"/>
        <move id="rleg6" angle="-12.007342514580875"/>
        <move id="larm1" angle="-61.889165596033216"/>
        <move id="rarm1" angle="57.399638382084575"/>
        <move id="larm2" angle="94.39582608735147"/>
        <move id="rarm2" angle="-39.38810811395096"/>
        <move id="larm3" angle="14.43487579367796"/>
        <move id="rarm3" angle="68.03304167641512"/>
        <move id="larm4" angle="-87.35401152199832"/>
        <move id="rarm4" angle="47.86065990283822"/>
    </slot>
    <slot delta="0.29996736042932276">
        <move id="lleg1" angle="-87.30787044336986"/>
        <move id="rleg1" angle="-41.294433547427765"/>
        <move id="lleg2" angle="44.35809517434535"/>
        <move id="rleg2" angle="-38.290738246971685"/>
        <move id="lleg3" angle="47.822751969931915"/>
        <move id="rleg3" angle="14.890594256625128"/>
        <move id="lleg4" angle="-92.45285694850926"/>
        <move id="rleg4" angle="0.20202116811461224"/>
        <move id="lleg5" angle="-37.84153859590128"/>
        <move id="rleg5" angle="30.960054579113105"/>
        <move id="lleg6" angle="-10.991760854016526"/>
        <move id="rleg6" angle="-24.71192424865473"/>
        <move id="larm1" angle="94.4213619702566"/>
        <move id="rarm1" angle="49.17801810518564"/>
        <move id="larm2" angle="58.02749510706607"/>
        <move id="rarm2" angle="-69.70137680655623"/>
        <move id="larm3" angle="86.58304867394129"/>
        <move id="rarm3" angle="-90.05378570667504"/>
        <move id="larm4" angle="-31.782479567510556"/>
        <move id="rarm4" angle="89.78877483234373"/>
    </slot>
    <slot delta="0.26008149035659456">
        <move id="lleg1" angle="-88.77209307360987"/>
        <move id="rleg1" angle="-81.8241280979172"/>
        <move id="lleg2" angle="-21.012586214310062"/>
        <move id="rleg2" angle="-36.33176268713202"/>
        <move id="lleg3" angle="81.98548860482613"/>
        <move id="rleg3" angle="1.0190972570558117"/>
        <move id="lleg4" angle="-110.99645442988196"/>
        <move id="rleg4" angle="-3.767098225581492"/>
        <move id="lleg5" angle="3.8443816506854134"/>
        <move id="rleg5" angle="18.099871964348964"/>
        <move id="lleg6" angle="24.068778782526053"/>
        <move id="rleg6" angle="-12.211781222971556"/>
        <move id="larm1" angle="-10.759995421515839"/>
        <move id="rarm1" angle="89.51788004307492"/>
        <move id="larm2" angle="93.12202899227171"/>
        <move id="rarm2" angle="-34.34421553730992"/>
        <move id="larm3" angle="54.965538890508626"/>
        <move id="rarm3" angle="47.3363306264295"/>
        <move id="larm4" angle="0.6906474768014874"/>
        <move id="rarm4" angle="1.3141459600749958"/>
    </slot>
    <slot delta="0.21748774038877042">
        <move id="lleg1" angle="-9.058719316064469"/>
        <move id="rleg1" angle="-8.497149561839095"/>
        <move id="lleg2" angle="7.698655968668575"/>
        <move id="rleg2" angle="-14.58685868217298"/>
        <move id="lleg3" angle="90.28655147392399"/>
        <move id="rleg3" angle="6.66488676346664"/>
        <move id="lleg4" angle="-112.29228391240187"/>
        <move id="rleg4" angle="-100.5538161431484"/>
        <move id="lleg5" angle="34.31940883837447"/>
        <move id="rleg5" angle="26.58662787196559"/>
        <move id="lleg6" angle="-40.01656349083687"/>
        <move id="rleg6" angle="-22.765838303903227"/>
        <move id="larm1" angle="-31.579866595048344"/>
        <move id="rarm1" angle="-119.71739601295093"/>
        <move id="larm2" angle="59.716421200142875"/>
        <move id="rarm2" angle="-90.47070044832401"/>
        <move id="larm3" angle="113.28285100948536"/>
        <move id="rarm3" angle="-48.20846371450514"/>
        <move id="larm4" angle="-28.480257471213832"/>
        <move id="rarm4" angle="49.367990994808785"/>
    </slot>
    <slot delta="0.2999978808206839">
        <move id="lleg1" angle="-15.116226484462729"/>
        <move id="rleg1" angle="-21.493944214154922"/>
        <move id="lleg2" angle="13.163760189034534"/>
        <move id="rleg2" angle="-8.956449612657934"/>
        <move id="lleg3" angle="84.70319826096934"/>
        <move id="rleg3" angle="6.067523269142875"/>
        <move id="lleg4" angle="-79.23392263354128"/>
        <move id="rleg4" angle="-0.4524435990155382"/>
        <move id="lleg5" angle="74.95517439957469"/>
        <move id="rleg5" angle="-42.00518548709496"/>
        <move id="lleg6" angle="5.949686650453756"/>
        <move id="rleg6" angle="-23.72811037676844"/>
        <move id="larm1" angle="81.44517944963293"/>
        <move id="rarm1" angle="0.7483537845656372"/>
        <move id="larm2" angle="92.03299245836679"/>
        <move id="rarm2" angle="0.9769637133683489"/>
        <move id="larm3" angle="-118.7381440024865"/>
        <move id="rarm3" angle="-45.150084725506915"/>
        <move id="larm4" angle="-49.60691742461046"/>
        <move id="rarm4" angle="1.6846388082630694"/>
    </slot>
    <slot delta="0.2341657009918641">
        <move id="lleg1" angle="-25.323911451858336"/>
        <move id="rleg1" angle="-72.56688493708644"/>
        <move id="lleg2" angle="42.41587584852596"/>
        <move id="rleg2" angle="2.5039233922698685"/>
        <move id="lleg3" angle="-18.934281164248965"/>
        <move id="rleg3" angle="0.7417368454106104"/>
        <move id="lleg4" angle="0.4701549910447511"/>
        <move id="rleg4" angle="-74.08754819170173"/>
        <move id="lleg5" angle="-44.35367379984008"/>
        <move id="rleg5" angle="-13.361360326264894"/>
        <move id="lleg6" angle="4.963269541510655"/>
        <move id="rleg6" angle="1.2924156860098286"/>
        <move id="larm1" angle="93.48978421480435"/>
        <move id="rarm1" angle="119.99174434921137"/>
        <move id="larm2" angle="40.92640555629049"/>
        <move id="rarm2" angle="-46.061667610634245"/>
        <move id="larm3" angle="-58.360967697125616"/>
        <move id="rarm3" angle="14.375119548622862"/>
        <move id="larm4" angle="-33.97938960911784"/>
        <move id="rarm4" angle="44.879489142508945"/>
    </slot>
    <slot delta="0.14806761662549572">
        <move id="lleg1" angle="-83.38816224339757"/>
        <move id="rleg1" angle="-86.10701921778757"/>
        <move id="lleg2" angle="-18.663801083840355"/>
        <move id="rleg2" angle="1.9412688289927829"/>
        <move id="lleg3" angle="15.122582006236932"/>
        <move id="rleg3" angle="57.99214300603923"/>
        <move id="lleg4" angle="-46.63239949585012"/>
        <move id="rleg4" angle="-89.62315336809723"/>
        <move id="lleg5" angle="-17.062715706920528"/>
        <move id="rleg5" angle="2.566032780925994"/>
        <move id="lleg6" angle="-15.906840894877643"/>
        <move id="rleg6" angle="9.077218651721857"/>
        <move id="larm1" angle="95.03966855651363"/>
        <move id="rarm1" angle="69.24767489174597"/>
        <move id="larm2" angle="49.95588886738358"/>
        <move id="rarm2" angle="-50.52342239573067"/>
        <move id="larm3" angle="-81.8636644098265"/>
        <move id="rarm3" angle="47.40331539983556"/>
        <move id="larm4" angle="-80.02598914744591"/>
        <move id="rarm4" angle="-0.41988889219460035"/>
    </slot>
    <slot delta="0.28473996263293655">
        <move id="lleg1" angle="-63.21084455369779"/>
        <move id="rleg1" angle="-17.84789286942116"/>
        <move id="lleg2" angle="41.22593525662275"/>
        <move id="rleg2" angle="-15.19010660576918"/>
        <move id="lleg3" angle="34.63238031016105"/>
        <move id="rleg3" angle="97.83305326398865"/>
        <move id="lleg4" angle="-80.5029741592788"/>
        <move id="rleg4" angle="-29.72608527626778"/>
        <move id="lleg5" angle="-25.34671300809891"/>
        <move id="rleg5" angle="-9.788569171084106"/>
        <move id="lleg6" angle="-44.894911340590504"/>
        <move id="rleg6" angle="-7.580903292733762"/>
        <move id="larm1" angle="18.886689146775055"/>
        <move id="rarm1" angle="-10.028265325683165"/>
        <move id="larm2" angle="50.31534060382914"/>
        <move id="rarm2" angle="-53.73868931827161"/>
        <move id="larm3" angle="-105.53263455392742"/>
        <move id="rarm3" angle="-81.59157605156591"/>
        <move id="larm4" angle="-34.93994474111462"/>
        <move id="rarm4" angle="39.13724525516841"/>
    </slot>
</behavior>
