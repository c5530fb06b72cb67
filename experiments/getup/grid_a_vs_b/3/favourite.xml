<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.29117668627742216">
        <move id="lleg1" angle="-18.317049086813668"/>
        <move id="rleg1" angle="-84.79083051938238"/>
        <move id="lleg2" angle="24.942092551316307"/>
        <move id="rleg2" angle="-21.587532614345175"/>
        <move id="lleg3" angle="-23.214956249774847"/>
        <move id="rleg3" angle="63.780737405952976"/>
        <move id="lleg4" angle="0.9405435128782926"/>
        <move id="rleg4" angle="-90.94046022202356"/>
        <move id="lleg5" angle="47.254375295853166"/>
        <move id="rleg5" angle="62.916306397069434"/>
        <move id="lleg6" angle="-44.997789061788396"/>
        <move id="rleg6" angle="18.824253285269236"/>
        <move id="larm1" angle="70.35939765627568"/>
        <move id="rarm1" angle="62.11960275942495"/>
        <move id="larm2" angle="25.127487322876643"/>
        <move id="rarm2" angle="-29.55811209715094"/>
        <move id="larm3" angle="-119.16853700649746"/>
        <move id="rarm3" angle="-39.55530564428413"/>
        <move id="larm4" angle="-14.970172785956123"/>
        <move id="rarm4" angle="42.89223573691414"/>
    </slot>
    <slot delta="0.06143660269537941">
        <move id="lleg1" angle="-9.139392273489662"/>
        <move id="rleg1" angle="-34.704008621011376"/>
        <move id="lleg2" angle="1.8610330353774778"/>
        <move id="rleg2" angle="-19.871478632915146"/>
        <move id="lleg3" angle="-17.80527953183597"/>
        <move id="rleg3" angle="56.94991709706393"/>
        <move id="lleg4" angle="-121.60044450921058"/>
        <move id="rleg4" angle="-90.81218028490926"/>
        <move id="lleg5" angle="66.22033441019569"/>
        <move id="rleg5" angle="-16.19504834045173"/>
        <move id="lleg6" angle="1.450093780733269"/>
        <move id="rleg6" angle="-16.98573045589813"/>
        <move id="larm1" angle="-25.80349323336847"/>
        <move id="rarm1" angle="30.63313829674364"/>
        <move id="larm2" angle="54.28567250664694"/>
        <move id="rarm2" angle="-70.0008223849445"/>
        <move id="larm3" angle="18.605130880113606"/>
        <move id="rarm3" angle="71.57605633449829"/>
        <move id="larm4" angle="-13.22699382977062"/>
        <move id="rarm4" angle="79.67577975957576"/>
    </slot>
    <slot delta="0.2993399602979815">
        <move id="lleg1" angle="-20.186033035154225"/>
        <move id="rleg1" angle="-73.28337134177691"/>
        <move id="lleg2" angle="21.556629881067835"/>
        <move id="rleg2" angle="18.657801893205388"/>
        <move id="lleg3" angle="23.46938226709772"/>
        <move id="rleg3" angle="74.6318078058721"/>
        <move id="lleg4" angle="-77.89549010239546"/>
        <move id="rleg4" angle="-110.26171663771163"/>
        <move id="lleg5" angle="-24.603001792751815"/>
        <move id="rleg5" angle="-22.14350510086739"/>
        <move id="lleg6" angle="11.819254624267394"/>
        <move id="rleg6" angle="33.00788465929991"/>
        <move id="larm1" angle="88.26262988684952"/>
        <move id="rarm1" angle="4.267664904409344"/>
        <move id="larm2" angle="64.49954915588712"/>
        <move id="rarm2" angle="-59.91809435709654"/>
        <move id="larm3" angle="-9.319151349942587"/>
        <move id="rarm3" angle="118.51751440941341"/>
        <move id="larm4" angle="-68.27503024374262"/>
        <move id="rarm4" angle="81.28357952204647"/>
    </slot>
    <slot delta="0.12847198086168557">
        <move id="lleg1" angle="-13.702281888926308"/>
        <move id="rleg1" angle="-79.83273243162964"/>
        <move id="lleg2" angle="26.43912312046919"/>
        <move id="rleg2" angle="-14.041279046350631"/>
        <move id="lleg3" angle="10.89473749957606"/>
        <move id="rleg3" angle="-3.4718387528297363"/>
        <move id="lleg4" angle="-14.292688895155905"/>
        <move id="rleg4" angle="-7.6707467852478"/>
        <move id="lleg5" angle="-5.53610401839186"/>
        <move id="rleg5" angle="-37.273925947651804"/>
        <move id="lleg6" angle="-34.167247880950086"/>
        <move id="rleg6" angle="3.312339633413149"/>
        <move id="larm1" angle="118.03693623387831"/>
        <move id="rarm1" angle="-60.71606695511712"/>
        <move id="larm2" angle="74.01294073945058"/>
        <move id="rarm2" angle="-39.282817371813444"/>
        <move id="larm3" angle="-90.20197520787485"/>
        <move id="rarm3" angle="117.95131649544395"/>
        <move id="larm4" angle="-89.90674179093517"/>
        <move id="rarm4" angle="63.18150471111514"/>
    </slot>
    <slot delta="0.0891982769602026">
        <move id="lleg1" angle="-30.01334843974658"/>
        <move id="rleg1" angle="-54.70339459764564"/>
        <move id="lleg2" angle="13.958014291722932"/>
        <move id="rleg2" angle="15.201588653908864"/>
        <move id="lleg3" angle="-11.162371137155981"/>
        <move id="rleg3" angle="91.71664302175631"/>
        <move id="lleg4" angle="-85.86217121945366"/>
        <move id="rleg4" angle="-115.63950934938873"/>
        <move id="lleg5" angle="-5.504610512162408"/>
        <move id="rleg5" angle="64.78933800034284"/>
        <move id="lleg6" angle="-16.19135463302163"/>
        <move id="rleg6" angle="10.696180879735259"/>
        <move id="larm1" angle="-107.43578987473971"/>
        <move id="rarm1" angle="0.08430893694809072"/>
        <move id="larm2" angle="34.85769723203637"/>
        <move id="rarm2" angle="-40.68325173274834"/>
        <move id="larm3" angle="-40.12332499376849"/>
        <move id="rarm3" angle="56.00533225214478"/>
        <move id="larm4" angle="-27.7099519707669"/>
        <move id="rarm4" angle="20.838842651137476"/>
    </slot>
    <slot delta="0.29981646579031834">
        <move id="lleg1" angle="-73.95439404295605"/>
        <move id="rleg1" angle="-23.05569885435615"/>
        <move id="lleg2" angle="44.88695202279314"/>
        <move id="rleg2" angle="-36.80811429752691"/>
        <move id="lleg3" angle="91.69026197190894"/>
        <move id="rleg3" angle="5.63395938539816"/>
        <move id="lleg4" angle="-63.87530787043485"/>
        <move id="rleg4" angle="-42.34318948070303"/>
        <move id="lleg5" angle="71.50380502214577"/>
        <move id="rleg5" angle="17.261981597966347"/>
        <move id="lleg6" angle="-21.113140603805874"/>
        <move id="rleg6" angle="22.911061040834618"/>
        <move id="larm1" angle="-45.3290656002562"/>
        <move id="rarm1" angle="118.24173757011549"/>
        <move id="larm2" angle="73.0338702420801"/>
        <move id="rarm2" angle="-53.91858094553734"/>
        <move id="larm3" angle="-119.53613857524046"/>
        <move id="rarm3" angle="24.733123444078544"/>
        <move id="larm4" angle="-78.48658523096773"/>
        <move id="rarm4" angle="70.76932816854351"/>
    </slot>
    <slot delta="0.18138296971227166">
        <move id="lleg1" angle="-28.42860496380841"/>
        <move id="rleg1" angle="-0.8876028971204164"/>
        <move id="lleg2" angle="23.58104575026269"/>
        <move id="rleg2" angle="-35.77285982903766"/>
        <move id="lleg3" angle="22.992148063029262"/>
        <move id="rleg3" angle="11.392244226611318"/>
        <move id="lleg4" angle="-0.04065789944442599"/>
        <move id="rleg4" angle="-26.239715321706583"/>
        <move id="lleg5" angle="26.75604714347456"/>
        <move id="rleg5" angle="61.68482530171295"/>
        <move id="lleg6" angle="-15.778605556944122"/>
        <move id="rleg6" angle="38.20597384101985"/>
        <move id="larm1" angle="-49.9119989239737"/>
        <move id="rarm1" angle="51.94601286386039"/>
        <move id="larm2" angle="88.27542481557434"/>
        <move id="rarm2" angle="-21.35883069403127"/>
        <move id="larm3" angle="90.76676293731707"/>
        <move id="rarm3" angle="21.368582323119185"/>
        <move id="larm4" angle="-35.86408898046972"/>
        <move id="rarm4" angle="89.5518769010279"/>
    </slot>
    <slot delta="0.2690671815272567">
        <move id="lleg1" angle="-87.33181128183708"/>
        <move id="rleg1" angle="-72.28760344908201"/>
        <move id="lleg2" angle="1.8276228032413577"/>
        <move id="rleg2" angle="4.14724501240071"/>
        <move id="lleg3" angle="56.26142723801668"/>
        <move id="rleg3" angle="95.1726402754832"/>
        <move id="lleg4" angle="-121.695599581615"/>
        <move id="rleg4" angle="-105.89952232239219"/>
        <move id="lleg5" angle="6.701651285944294"/>
        <move id="rleg5" angle="56.371694251947034"/>
        <move id="lleg6" angle="-44.94977854137732"/>
        <move id="rleg6" angle="-22.886017988512915"/>
        <move id="larm1" angle="82.75511955781981"/>
        <move id="rarm1" angle="24.889465259212685"/>
        <move id="larm2" angle="64.570242033198"/>
        <move id="rarm2" angle="-94.3051391739812"/>
        <move id="larm3" angle="-76.6477003801539"/>
        <move id="rarm3" angle="-25.547626697812106"/>
        <move id="larm4" angle="-73.35638595500605"/>
        <move id="rarm4" angle="2.9438161303599295"/>
    </slot>
    <slot delta="0.29976398678104765">
        <move id="lleg1" angle="-69.83115860258411"/>
        <move id="rleg1" angle="-73.29978689157663"/>
        <move id="lleg2" angle="23.032661529385308"/>
        <move id="rleg2" angle="24.01287250459626"/>
        <move id="lleg3" angle="86.76049940360448"/>
        <move id="rleg3" angle="-24.98231334242412"/>
        <move id="lleg4" angle="-89.38683299276944"/>
        <move id="rleg4" angle="-110.74237709913484"/>
        <move id="lleg5" angle="13.129602482562376"/>
        <move id="rleg5" angle="-20.127302278745"/>
        <move id="lleg6" angle="-31.994144415403635"/>
        <move id="rleg6" angle="-19.74929063451839"/>
        <move id="larm1" angle="116.8130730439109"/>
        <move id="rarm1" angle="119.69878267242375"/>
        <move id="larm2" angle="39.07649441785645"/>
        <move id="rarm2" angle="-0.8532087875021972"/>
        <move id="larm3" angle="58.375083608052634"/>
        <move id="rarm3" angle="-66.54775937005058"/>
        <move id="larm4" angle="-89.17636986282697"/>
        <move id="rarm4" angle="75.66780711786018"/>
    </slot>
    <slot delta="0.21309990873402693">
        <move id="lleg1" angle="-80.86390378149342"/>
        <move id="rleg1" angle="-69.47038731466994"/>
        <move id="lleg2" angle="15.864800857492014"/>
        <move id="rleg2" angle="-34.324177390760894"/>
        <move id="lleg3" angle="-22.249478931377922"/>
        <move id="rleg3" angle="62.54495743737398"/>
        <move id="lleg4" angle="-9.019482822698308"/>
        <move id="rleg4" angle="-42.93676080769998"/>
        <move id="lleg5" angle="17.430708509563402"/>
        <move id="rleg5" angle="-44.22003242964078"/>
        <move id="lleg6" angle="-29.809629583195253"/>
        <move id="rleg6" angle="10.240029930732348"/>
        <move id="larm1" angle="-65.67942190982158"/>
        <move id="rarm1" angle="15.970452253381339"/>
        <move id="larm2" angle="86.5036155984009"/>
        <move id="rarm2" angle="-19.75790640530282"/>
        <move id="larm3" angle="-62.47561926801515"/>
        <move id="rarm3" angle="-14.711156469896679"/>
        <move id="larm4" angle="-28.219938666658642"/>
        <move id="rarm4" angle="4.850877365045391"/>
    </slot>
</behavior>
