<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="getup" sim.engine="pybullet" task.fall="back" task.start="fall" task.after_pose="zero" task.after_move="harmonised" behaviour.profile="sinusoidal">
    <slot delta="0.22097358666475103">
        <move id="lleg1" angle="-43.492548655668045"/>
        <move id="rleg1" angle="-73.68041522023628"/>
        <move id="lleg2" angle="10.229510780643025"/>
        <move id="rleg2" angle="-39.31338936614701"/>
        <move id="lleg3" angle="2.268507680220253"/>
        <move id="rleg3" angle="51.53747459260508"/>
        <move id="lleg4" angle="-105.34569582986555"/>
        <move id="rleg4" angle="-101.89889654829852"/>
        <move id="lleg5" angle="68.10853061595853"/>
        <move id="rleg5" angle="49.28249675340399"/>
        <move id="lleg6" angle="1.7863245711019786"/>
        <move id="rleg6" angle="-24.070211452501987"/>
        <move id="larm1" angle="12.994115363625511"/>
        <move id="rarm1" angle="29.830920160587667"/>
        <move id="larm2" angle="92.6853628100724"/>
        <move id="rarm2" angle="-92.93502338893875"/>
        <move id="larm3" angle="-40.448896780797696"/>
        <move id="rarm3" angle="-117.97094503430543"/>
        <move id="larm4" angle="-66.38559413496368"/>
        <move id="rarm4" angle="48.16186184239285"/>
    </slot>
    <slot delta="0.1900559295651096">
        <move id="lleg1" angle="-68.92637149505778"/>
        <move id="rleg1" angle="0.5895000258572338"/>
        <move id="lleg2" angle="44.94290082348613"/>
        <move id="rleg2" angle="-6.891414837920628"/>
        <move id="lleg3" angle="25.889743786733654"/>
        <move id="rleg3" angle="29.08049589438007"/>
        <move id="lleg4" angle="-89.8330290528676"/>
        <move id="rleg4" angle="-99.14289085557375"/>
        <move id="lleg5" angle="5.867832834867173"/>
        <move id="rleg5" angle="-1.768878295285596"/>
        <move id="lleg6" angle="10.981632599228753"/>
        <move id="rleg6" angle="-3.3476012114600664"/>
        <move id="larm1" angle="62.38754756369032"/>
        <move id="rarm1" angle="56.9475106476044"/>
        <move id="larm2" angle="1.0208970942869042"/>
        <move id="rarm2" angle="-94.75488172356279"/>
        <move id="larm3" angle="-36.56333024159309"/>
        <move id="rarm3" angle="117.53652815674106"/>
        <move id="larm4" angle="-78.38371226822156"/>
        <move id="rarm4" angle="46.83622285762502"/>
    </slot>
    <slot delta="0.25412582635889913">
        <move id="lleg1" angle="-74.12437986381259"/>
        <move id="rleg1" angle="-28.558590355823668"/>
        <move id="lleg2" angle="21.47829703206537"/>
        <move id="rleg2" angle="19.903955483702916"/>
        <move id="lleg3" angle="43.28902137788576"/>
        <move id="rleg3" angle="33.949272189572746"/>
        <move id="lleg4" angle="-111.57036458566581"/>
        <move id="rleg4" angle="-113.69725740040118"/>
        <move id="lleg5" angle="67.29873277899857"/>
        <move id="rleg5" angle="43.780318155887045"/>
        <move id="lleg6" angle="-8.139231633881167"/>
        <move id="rleg6" angle="44.99730824153973"/>
        <move id="larm1" angle="86.892475775915"/>
        <move id="rarm1" angle="-17.176563583238575"/>
        <move id="larm2" angle="70.51205539566611"/>
        <move id="rarm2" angle="-70.80363170277751"/>
        <move id="larm3" angle="-112.03846025859195"/>
        <move id="rarm3" angle="45.64541573665424"/>
        <move id="larm4" angle="-87.63130815016783"/>
        <move id="rarm4" angle="-0.9922259125117281"/>
    </slot>
    <slot delta="0.15057986426233455">
        <move id="lleg1" angle="-36.0827875186416"/>
        <move id="rleg1" angle="-1.4560098729774182"/>
        <move id="lleg2" angle="15.660558076263904"/>
        <move id="rleg2" angle="-2.896098088349504"/>
        <move id="lleg3" angle="36.168128674176714"/>
        <move id="rleg3" angle="36.04714460592952"/>
        <move id="lleg4" angle="-37.89651979639466"/>
        <move id="rleg4" angle="-27.967214494953964"/>
        <move id="lleg5" angle="24.6649147149799"/>
        <move id="rleg5" angle="0.2053103756980974"/>
        <move id="lleg6" angle="24.90407524844551"/>
        <move id="rleg6" angle="-19.28286329142371"/>
        <move id="larm1" angle="-24.977632613160154"/>
        <move id="rarm1" angle="71.36053905795278"/>
        <move id="larm2" angle="4.177037572671413"/>
        <move id="rarm2" angle="-83.65610851701614"/>
        <move id="larm3" angle="-100.02838270768692"/>
        <move id="rarm3" angle="-88.46011393883617"/>
        <move id="larm4" angle="-78.696255946142"/>
        <move id="rarm4" angle="21.449748117017258"/>
    </slot>
    <slot delta="0.2428038596488933">
        <move id="lleg1" angle="-44.11607444240125"/>
        <move id="rleg1" angle="-13.216166665624414"/>
        <move id="lleg2" angle="33.91779773794241"/>
        <move id="rleg2" angle="16.28424358111139"/>
        <move id="lleg3" angle="15.382827966296333"/>
        <move id="rleg3" angle="14.40875145918696"/>
        <move id="lleg4" angle="-129.79723439063534"/>
        <move id="rleg4" angle="-35.38425916565518"/>
        <move id="lleg5" angle="-36.60259770466658"/>
        <move id="rleg5" angle="-11.384964245163964"/>
        <move id="lleg6" angle="-5.223518404837009"/>
        <move id="rleg6" angle="-2.4602465547039998"/>
        <move id="larm1" angle="59.10067627933377"/>
        <move id="rarm1" angle="-96.2302141257437"/>
        <move id="larm2" angle="77.4470024865076"/>
        <move id="rarm2" angle="-60.569340469283716"/>
        <move id="larm3" angle="99.84322697997005"/>
        <move id="rarm3" angle="106.66419908811473"/>
        <move id="larm4" angle="-20.813517180983027"/>
        <move id="rarm4" angle="-0.30742843851117885"/>
    </slot>
    <slot delta="0.17314121569086688">
        <move id="lleg1" angle="-50.49565826255945"/>
        <move id="rleg1" angle="-2.4992429980878654"/>
        <move id="lleg2" angle="20.342659842704634"/>
        <move id="rleg2" angle="7.755719991948531"/>
        <move id="lleg3" angle="89.7314039033993"/>
        <move id="rleg3" angle="45.85679058111495"/>
        <move id="lleg4" angle="-76.02421614449426"/>
        <move id="rleg4" angle="-30.45561674053819"/>
        <move id="lleg5" angle="41.19060234353829"/>
        <move id="rleg5" angle="11.12691250639864"/>
        <move id="lleg6" angle="-8.516871673013348"/>
        <move id="rleg6" angle="30.801199223536685"/>
        <move id="larm1" angle="-84.86100154490701"/>
        <move id="rarm1" angle="-118.01427914703316"/>
        <move id="larm2" angle="69.01711610953853"/>
        <move id="rarm2" angle="-76.0366931223626"/>
        <move id="larm3" angle="61.06403068606669"/>
        <move id="rarm3" angle="-101.24706185354937"/>
        <move id="larm4" angle="-23.020684880475272"/>
        <move id="rarm4" angle="58.76294225845779"/>
    </slot>
    <slot delta="0.254810924022963">
        <move id="lleg1" angle="-13.961083588786579"/>
        <move id="rleg1" angle="-78.68648427600225"/>
        <move id="lleg2" angle="-13.655984818350122"/>
        <move id="rleg2" angle="-36.07820165531891"/>
        <move id="lleg3" angle="35.172260383355756"/>
        <move id="rleg3" angle="93.15757771251202"/>
        <move id="lleg4" angle="-33.45568466877742"/>
        <move id="rleg4" angle="-101.58271553595986"/>
        <move id="lleg5" angle="21.287841122927176"/>
        <move id="rleg5" angle="-43.93425257613338"/>
        <move id="lleg6" angle="12.085512454070148"/>
        <move id="rleg6" angle="-2.2517244204023186"/>
        <move id="larm1" angle="-35.21194661600549"/>
        <move id="rarm1" angle="-14.858050476364852"/>
        <move id="larm2" angle="45.53159646679276"/>
        <move id="rarm2" angle="-73.59035695571578"/>
        <move id="larm3" angle="-117.83560416289541"/>
        <move id="rarm3" angle="-36.30412619850905"/>
        <move id="larm4" angle="-14.239915858169795"/>
        <move id="rarm4" angle="17.85584945474896"/>
    </slot>
    <slot delta="0.16760814497435167">
        <move id="lleg1" angle="-85.0559152235999"/>
        <move id="rleg1" angle="-53.93572255238806"/>
        <move id="lleg2" angle="9.785800296288194"/>
        <move id="rleg2" angle="16.613305643979814"/>
        <move id="lleg3" angle="1.3306272575966922"/>
        <move id="rleg3" angle="17.389928182349415"/>
        <move id="lleg4" angle="-87.9990060470731"/>
        <move id="rleg4" angle="-26.373721629238986"/>
        <move id="lleg5" angle="54.85489991733053"/>
        <move id="rleg5" angle="33.60728983033427"/>
        <move id="lleg6" angle="8.50941120448843"/>
        <move id="rleg6" angle="-23.34024494403414"/>
        <move id="larm1" angle="71.38694084556234"/>
        <move id="rarm1" angle="70.14775747182777"/>
        <move id="larm2" angle="49.69800870603435"/>
        <move id="rarm2" angle="-48.17739617978823"/>
        <move id="larm3" angle="83.33959130263334"/>
        <move id="rarm3" angle="59.94424956621417"/>
        <move id="larm4" angle="-70.99833844281429"/>
        <move id="rarm4" angle="0.6303870789944432"/>
    </slot>
    <slot delta="0.27912245822795007">
        <move id="lleg1" angle="-51.56892264712347"/>
        <move id="rleg1" angle="-10.6125669723709"/>
        <move id="lleg2" angle="20.609164343201023"/>
        <move id="rleg2" angle="-7.388939015465283"/>
        <move id="lleg3" angle="54.892981920831716"/>
        <move id="rleg3" angle="81.02487398236646"/>
        <move id="lleg4" angle="-20.12030576445548"/>
        <move id="rleg4" angle="-10.528422763256415"/>
        <move id="lleg5" angle="53.57040717541143"/>
        <move id="rleg5" angle="44.11780591476436"/>
        <move id="lleg6" angle="-2.702494260700284"/>
        <move id="rleg6" angle="25.074418682660678"/>
        <move id="larm1" angle="-14.897462042145406"/>
        <move id="rarm1" angle="-56.55085584257492"/>
        <move id="larm2" angle="18.15466847728133"/>
        <move id="rarm2" angle="-62.41101811944381"/>
        <move id="larm3" angle="-88.57995797047809"/>
        <move id="rarm3" angle="-15.336671701983946"/>
        <move id="larm4" angle="-77.26566727849043"/>
        <move id="rarm4" angle="18.08521093006487"/>
    </slot>
    <slot delta="0.23485250936792423">
        <move id="lleg1" angle="-22.93153637044513"/>
        <move id="rleg1" angle="-14.245431677780175"/>
        <move id="lleg2" angle="11.46499635265286"/>
        <move id="rleg2" angle="-26.783013097136717"/>
        <move id="lleg3" angle="91.80399826296835"/>
        <move id="rleg3" angle="55.067427379667876"/>
        <move id="lleg4" angle="-80.34984704609366"/>
        <move id="rleg4" angle="-24.590368819820142"/>
        <move id="lleg5" angle="-38.964475109014984"/>
        <move id="rleg5" angle="-35.94324053652735"/>
        <move id="lleg6" angle="1.0546014633391891"/>
        <move id="rleg6" angle="18.35720004945879"/>
        <move id="larm1" angle="87.80212302594332"/>
        <move id="rarm1" angle="-109.29010513167498"/>
        <move id="larm2" angle="33.93177559683612"/>
        <move id="rarm2" angle="-65.5234799357443"/>
        <move id="larm3" angle="-55.93494447786773"/>
        <move id="rarm3" angle="-11.930809601359897"/>
        <move id="larm4" angle="-35.30390250549435"/>
        <move id="rarm4" angle="89.50987006316178"/>
    </slot>
</behavior>
