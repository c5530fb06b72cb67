<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.model="T1" task.name="getup" sim.engine="league" task.fall="back" task.start="fall" task.after_pose="bent_knees" task.after_move="harmonised" sim.kp_legs="182.5313397881079" sim.kd_legs="6.184486133320125" sim.kp_rest="149.1088485218045" sim.kd_rest="5.107374853446241" behaviour.profile="sinusoidal">
    <slot delta="0.07549790838601601">
        <move id="laj1" angle="66.77239386121795"/>
        <move id="laj2" angle="-75.91605448238431"/>
        <move id="laj3" angle="43.415516085148454"/>
        <move id="laj4" angle="-13.853952993816698"/>
        <move id="raj1" angle="66.77239386121795"/>
        <move id="raj2" angle="75.91605448238431"/>
        <move id="raj3" angle="43.415516085148454"/>
        <move id="raj4" angle="13.853952993816698"/>
        <move id="llj1" angle="-98.03225728762963"/>
        <move id="llj2" angle="10.036532385711205"/>
        <move id="llj3" angle="35.136668191730905"/>
        <move id="llj4" angle="8.678762842074198"/>
        <move id="llj5" angle="-20.98500221667129"/>
        <move id="llj6" angle="-8.019423859982929"/>
        <move id="rlj1" angle="-98.03225728762963"/>
        <move id="rlj2" angle="-10.036532385711205"/>
        <move id="rlj3" angle="-35.136668191730905"/>
        <move id="rlj4" angle="8.678762842074198"/>
        <move id="rlj5" angle="-20.98500221667129"/>
        <move id="rlj6" angle="8.019423859982929"/>
    </slot>
    <slot delta="0.06666874783335247">
        <move id="laj1" angle="56.75303951641514"/>
        <move id="laj2" angle="-97.78322727239093"/>
        <move id="laj3" angle="-2.3595177353087635"/>
        <move id="laj4" angle="-15.410058398213145"/>
        <move id="raj1" angle="56.75303951641514"/>
        <move id="raj2" angle="97.78322727239093"/>
        <move id="raj3" angle="-2.3595177353087635"/>
        <move id="raj4" angle="15.410058398213145"/>
        <move id="llj1" angle="-99.93361345274644"/>
        <move id="llj2" angle="7.038420518913327"/>
        <move id="llj3" angle="53.8827464779081"/>
        <move id="llj4" angle="3.0243270768962773"/>
        <move id="llj5" angle="-35.86625605017313"/>
        <move id="llj6" angle="-9.673301460797454"/>
        <move id="rlj1" angle="-99.93361345274644"/>
        <move id="rlj2" angle="-7.038420518913327"/>
        <move id="rlj3" angle="-53.8827464779081"/>
        <move id="rlj4" angle="3.0243270768962773"/>
        <move id="rlj5" angle="-35.86625605017313"/>
        <move id="rlj6" angle="9.673301460797454"/>
    </slot>
    <slot delta="0.06434264196867458">
        <move id="laj1" angle="41.68675177221717"/>
        <move id="laj2" angle="-97.59722480753102"/>
        <move id="laj3" angle="-47.52004299737959"/>
        <move id="laj4" angle="-3.9094224945765816"/>
        <move id="raj1" angle="41.68675177221717"/>
        <move id="raj2" angle="97.59722480753102"/>
        <move id="raj3" angle="-47.52004299737959"/>
        <move id="raj4" angle="3.9094224945765816"/>
        <move id="llj1" angle="-67.64449858433818"/>
        <move id="llj2" angle="-0.9693989908437537"/>
        <move id="llj3" angle="-29.649338164066016"/>
        <move id="llj4" angle="133.83783747776044"/>
        <move id="llj5" angle="-20.530359615021816"/>
        <move id="llj6" angle="-16.774406427641186"/>
        <move id="rlj1" angle="-67.64449858433818"/>
        <move id="rlj2" angle="0.9693989908437537"/>
        <move id="rlj3" angle="29.649338164066016"/>
        <move id="rlj4" angle="133.83783747776044"/>
        <move id="rlj5" angle="-20.530359615021816"/>
        <move id="rlj6" angle="16.774406427641186"/>
    </slot>
    <slot delta="0.0647767365219377">
        <move id="laj1" angle="68.79668007427122"/>
        <move id="laj2" angle="-79.20677051103692"/>
        <move id="laj3" angle="-22.007654819616853"/>
        <move id="laj4" angle="-1.670953704987717"/>
        <move id="raj1" angle="68.79668007427122"/>
        <move id="raj2" angle="79.20677051103692"/>
        <move id="raj3" angle="-22.007654819616853"/>
        <move id="raj4" angle="1.670953704987717"/>
        <move id="llj1" angle="-12.65706888871232"/>
        <move id="llj2" angle="2.89687324306389"/>
        <move id="llj3" angle="-43.15528429548071"/>
        <move id="llj4" angle="84.52434813923273"/>
        <move id="llj5" angle="14.622698919868235"/>
        <move id="llj6" angle="-8.091827631570556"/>
        <move id="rlj1" angle="-12.65706888871232"/>
        <move id="rlj2" angle="-2.89687324306389"/>
        <move id="rlj3" angle="43.15528429548071"/>
        <move id="rlj4" angle="84.52434813923273"/>
        <move id="rlj5" angle="14.622698919868235"/>
        <move id="rlj6" angle="8.091827631570556"/>
    </slot>
    <slot delta="0.0607398772554546">
        <move id="laj1" angle="69.9006299648581"/>
        <move id="laj2" angle="-97.41859532963585"/>
        <move id="laj3" angle="34.84828912990067"/>
        <move id="laj4" angle="-0.24794874891884433"/>
        <move id="raj1" angle="69.9006299648581"/>
        <move id="raj2" angle="97.41859532963585"/>
        <move id="raj3" angle="34.84828912990067"/>
        <move id="raj4" angle="0.24794874891884433"/>
        <move id="llj1" angle="19.951836718930778"/>
        <move id="llj2" angle="7.788277797066506"/>
        <move id="llj3" angle="-13.045651286417483"/>
        <move id="llj4" angle="126.06651691252716"/>
        <move id="llj5" angle="-48.93779373983081"/>
        <move id="llj6" angle="4.1100055927234855"/>
        <move id="rlj1" angle="19.951836718930778"/>
        <move id="rlj2" angle="-7.788277797066506"/>
        <move id="rlj3" angle="13.045651286417483"/>
        <move id="rlj4" angle="126.06651691252716"/>
        <move id="rlj5" angle="-48.93779373983081"/>
        <move id="rlj6" angle="-4.1100055927234855"/>
    </slot>
    <slot delta="0.06207645210518586">
        <move id="laj1" angle="-147.48930561094653"/>
        <move id="laj2" angle="-33.15108500101046"/>
        <move id="laj3" angle="1.1625154181679704"/>
        <move id="laj4" angle="-9.610624840203378"/>
        <move id="raj1" angle="-147.48930561094653"/>
        <move id="raj2" angle="33.15108500101046"/>
        <move id="raj3" angle="1.1625154181679704"/>
        <move id="raj4" angle="9.610624840203378"/>
        <move id="llj1" angle="-100.36902101886307"/>
        <move id="llj2" angle="8.55144885086741"/>
        <move id="llj3" angle="-2.5700039907540244"/>
        <move id="llj4" angle="115.14896401337327"/>
        <move id="llj5" angle="-40.88390508151835"/>
        <move id="llj6" angle="-25.038457633904844"/>
        <move id="rlj1" angle="-100.36902101886307"/>
        <move id="rlj2" angle="-8.55144885086741"/>
        <move id="rlj3" angle="2.5700039907540244"/>
        <move id="rlj4" angle="115.14896401337327"/>
        <move id="rlj5" angle="-40.88390508151835"/>
        <move id="rlj6" angle="25.038457633904844"/>
    </slot>
    <slot delta="0.07309192065594192">
        <move id="laj1" angle="-82.51451932862886"/>
        <move id="laj2" angle="-71.80993999850008"/>
        <move id="laj3" angle="-10.738869335884118"/>
        <move id="laj4" angle="-6.68858230150834"/>
        <move id="raj1" angle="-82.51451932862886"/>
        <move id="raj2" angle="71.80993999850008"/>
        <move id="raj3" angle="-10.738869335884118"/>
        <move id="raj4" angle="6.68858230150834"/>
        <move id="llj1" angle="-88.45845462150425"/>
        <move id="llj2" angle="28.808193953154714"/>
        <move id="llj3" angle="6.4874252242727195"/>
        <move id="llj4" angle="94.76896832437833"/>
        <move id="llj5" angle="-20.72360364371207"/>
        <move id="llj6" angle="-13.09432893175577"/>
        <move id="rlj1" angle="-88.45845462150425"/>
        <move id="rlj2" angle="-28.808193953154714"/>
        <move id="rlj3" angle="-6.4874252242727195"/>
        <move id="rlj4" angle="94.76896832437833"/>
        <move id="rlj5" angle="-20.72360364371207"/>
        <move id="rlj6" angle="13.09432893175577"/>
    </slot>
    <slot delta="0.14838866904420606">
        <move id="laj1" angle="-25.085321553434873"/>
        <move id="laj2" angle="-42.30546407962211"/>
        <move id="laj3" angle="60.77302135064008"/>
        <move id="laj4" angle="-42.60839854082557"/>
        <move id="raj1" angle="-25.085321553434873"/>
        <move id="raj2" angle="42.30546407962211"/>
        <move id="raj3" angle="60.77302135064008"/>
        <move id="raj4" angle="42.60839854082557"/>
        <move id="llj1" angle="-2.406536922042079"/>
        <move id="llj2" angle="10.337507911806156"/>
        <move id="llj3" angle="12.665067230552083"/>
        <move id="llj4" angle="30.23482990929528"/>
        <move id="llj5" angle="-8.318144041888928"/>
        <move id="llj6" angle="-9.697463467682661"/>
        <move id="rlj1" angle="-2.406536922042079"/>
        <move id="rlj2" angle="-10.337507911806156"/>
        <move id="rlj3" angle="-12.665067230552083"/>
        <move id="rlj4" angle="30.23482990929528"/>
        <move id="rlj5" angle="-8.318144041888928"/>
        <move id="rlj6" angle="9.697463467682661"/>
    </slot>
</behavior>
