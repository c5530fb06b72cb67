<?xml version="1.0" encoding="utf-8"?>
<behavior name="best" type="SlotBehavior" robot.model="T1" task.name="kick" sim.engine="league" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.24, 0.0]" task.settle_time="0.5" task.touch_by="kicking_foot" sim.kp_legs="219.7823149072778" sim.kd_legs="6.420273801238052" sim.kp_rest="20.0" sim.kd_rest="1.0" behaviour.profile="sinusoidal">
    <slot delta="0.5962499380790015">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="44.729355787488416"/>
        <move id="laj2" angle="-87.69914078986564"/>
        <move id="laj3" angle="-36.37291942004998"/>
        <move id="laj4" angle="-10.945679371335679"/>
        <move id="raj1" angle="-29.08516222604561"/>
        <move id="raj2" angle="89.94490771767015"/>
        <move id="raj3" angle="11.14716796507728"/>
        <move id="raj4" angle="26.845273214745244"/>
        <move id="tj1" angle="-2.633075945637202"/>
        <move id="llj1" angle="-13.98154815587533"/>
        <move id="llj2" angle="-6.961835816540378"/>
        <move id="llj3" angle="-12.17136124674029"/>
        <move id="llj4" angle="17.673328282897625"/>
        <move id="llj5" angle="6.861054483561716"/>
        <move id="llj6" angle="12.66929385131236"/>
        <move id="rlj1" angle="9.94238864587166"/>
        <move id="rlj2" angle="7.214706451307663"/>
        <move id="rlj3" angle="44.90345320934884"/>
        <move id="rlj4" angle="2.010193870699764"/>
        <move id="rlj5" angle="-26.969254983542722"/>
        <move id="rlj6" angle="-3.5128905027522173"/>
    </slot>
    <slot delta="0.062249509419754864">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="11.08500716661883"/>
        <move id="laj2" angle="-91.22157145864786"/>
        <move id="laj3" angle="-32.90192872672662"/>
        <move id="laj4" angle="-35.16079743332436"/>
        <move id="raj1" angle="36.482527445112595"/>
        <move id="raj2" angle="71.93833468893244"/>
        <move id="raj3" angle="-27.42347336821424"/>
        <move id="raj4" angle="31.72534848042478"/>
        <move id="tj1" angle="-25.613592985932428"/>
        <move id="llj1" angle="-35.44811004023862"/>
        <move id="llj2" angle="39.91080834519919"/>
        <move id="llj3" angle="44.06549487907465"/>
        <move id="llj4" angle="70.4935340382262"/>
        <move id="llj5" angle="19.388954470790765"/>
        <move id="llj6" angle="-14.580928682773427"/>
        <move id="rlj1" angle="56.26297901187296"/>
        <move id="rlj2" angle="-49.72643212101968"/>
        <move id="rlj3" angle="44.90805931494107"/>
        <move id="rlj4" angle="37.93835130945857"/>
        <move id="rlj5" angle="-19.553518379610736"/>
        <move id="rlj6" angle="11.634050777580327"/>
    </slot>
    <slot delta="0.04585382483679801">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="15.526652727841295"/>
        <move id="laj2" angle="-65.52585154273399"/>
        <move id="laj3" angle="-7.981966008822269"/>
        <move id="laj4" angle="-44.3194807532936"/>
        <move id="raj1" angle="-7.083562430597823"/>
        <move id="raj2" angle="66.29749214185932"/>
        <move id="raj3" angle="-21.6263989095966"/>
        <move id="raj4" angle="8.588256627411537"/>
        <move id="tj1" angle="31.478923725528205"/>
        <move id="llj1" angle="27.46879799718296"/>
        <move id="llj2" angle="11.087243979225484"/>
        <move id="llj3" angle="-36.3697430096977"/>
        <move id="llj4" angle="17.250139218322694"/>
        <move id="llj5" angle="-27.693261965126723"/>
        <move id="llj6" angle="10.146826408928227"/>
        <move id="rlj1" angle="-42.501616331952434"/>
        <move id="rlj2" angle="10.776295818071304"/>
        <move id="rlj3" angle="16.723711129679366"/>
        <move id="rlj4" angle="46.16000789108226"/>
        <move id="rlj5" angle="-20.612994726547218"/>
        <move id="rlj6" angle="6.10635507918435"/>
    </slot>
    <slot delta="0.1719071524289972">
        <move id="hj1" angle="0.0"/>
        <move id="hj2" angle="0.0"/>
        <move id="laj1" angle="9.078175715940617"/>
        <move id="laj2" angle="-86.82069300737908"/>
        <move id="laj3" angle="-19.04149175448069"/>
        <move id="laj4" angle="-23.90498291810539"/>
        <move id="raj1" angle="-1.628941692848123"/>
        <move id="raj2" angle="57.47821539685616"/>
        <move id="raj3" angle="-13.291836193930635"/>
        <move id="raj4" angle="40.638029978025386"/>
        <move id="tj1" angle="-12.62490433587216"/>
        <move id="llj1" angle="-31.70881342962354"/>
        <move id="llj2" angle="9.98346559125389"/>
        <move id="llj3" angle="44.965957188556985"/>
        <move id="llj4" angle="1.4438473677914148"/>
        <move id="llj5" angle="-39.82547767044356"/>
        <move id="llj6" angle="-8.516329977516921"/>
        <move id="rlj1" angle="-93.14139829888049"/>
        <move id="rlj2" angle="2.290100334216284"/>
        <move id="rlj3" angle="-39.175185811441786"/>
        <move id="rlj4" angle="49.578397435742794"/>
        <move id="rlj5" angle="-24.978083028423907"/>
        <move id="rlj6" angle="9.210752397822283"/>
    </slot>
</behavior>
