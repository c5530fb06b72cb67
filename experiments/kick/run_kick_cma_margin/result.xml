<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.20071885163733247">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-22.343616131191435"/>
        <move id="rleg1" angle="-2.904044684819631"/>
        <move id="lleg2" angle="39.354495932306634"/>
        <move id="rleg2" angle="19.363610473447146"/>
        <move id="lleg3" angle="8.959030017814882"/>
        <move id="rleg3" angle="78.86667551244129"/>
        <move id="lleg4" angle="-16.92643573343004"/>
        <move id="rleg4" angle="-72.77722386105656"/>
        <move id="lleg5" angle="49.64523917519396"/>
        <move id="rleg5" angle="-3.271034607934175"/>
        <move id="lleg6" angle="0.7431013917351494"/>
        <move id="rleg6" angle="19.73647102898062"/>
        <move id="larm1" angle="-82.4793159331227"/>
        <move id="rarm1" angle="-75.88331864468873"/>
        <move id="larm2" angle="24.19074526354452"/>
        <move id="rarm2" angle="-40.66554451930386"/>
        <move id="larm3" angle="-46.49106757440789"/>
        <move id="rarm3" angle="47.76795521606115"/>
        <move id="larm4" angle="-34.2112390683927"/>
        <move id="rarm4" angle="13.013126641411695"/>
    </slot>
    <slot delta="0.04266926795855306">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-17.912692251208533"/>
        <move id="rleg1" angle="-45.32056762276701"/>
        <move id="lleg2" angle="-24.65670992784454"/>
        <move id="rleg2" angle="-40.17900964890702"/>
        <move id="lleg3" angle="-0.4778080300098626"/>
        <move id="rleg3" angle="42.9865765299636"/>
        <move id="lleg4" angle="-13.747449104892702"/>
        <move id="rleg4" angle="-44.539715401295034"/>
        <move id="lleg5" angle="9.939838641007583"/>
        <move id="rleg5" angle="-12.534248252256363"/>
        <move id="lleg6" angle="-19.611469815022897"/>
        <move id="rleg6" angle="39.99153773647066"/>
        <move id="larm1" angle="-67.85771928996141"/>
        <move id="rarm1" angle="-108.87431421888002"/>
        <move id="larm2" angle="58.941833263535116"/>
        <move id="rarm2" angle="-2.8935210317472624"/>
        <move id="larm3" angle="-57.51233416971322"/>
        <move id="rarm3" angle="83.24239227309569"/>
        <move id="larm4" angle="-5.149730577149766"/>
        <move id="rarm4" angle="10.619712247101743"/>
    </slot>
    <slot delta="0.1314366320844294">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-21.124012229074335"/>
        <move id="rleg1" angle="-24.029258728209484"/>
        <move id="lleg2" angle="-24.975752634314368"/>
        <move id="rleg2" angle="-36.1056006552645"/>
        <move id="lleg3" angle="-10.246996619779209"/>
        <move id="rleg3" angle="47.17183340479056"/>
        <move id="lleg4" angle="-20.519471119763853"/>
        <move id="rleg4" angle="-29.23711128936784"/>
        <move id="lleg5" angle="-10.457434446358448"/>
        <move id="rleg5" angle="-25.061518139291703"/>
        <move id="lleg6" angle="1.7213817954807205"/>
        <move id="rleg6" angle="4.562745823882637"/>
        <move id="larm1" angle="-64.96823143406897"/>
        <move id="rarm1" angle="-104.32692140937372"/>
        <move id="larm2" angle="36.35804993885385"/>
        <move id="rarm2" angle="-36.02212525940791"/>
        <move id="larm3" angle="-95.68840922890624"/>
        <move id="rarm3" angle="111.11285766892026"/>
        <move id="larm4" angle="-9.520372988663233"/>
        <move id="rarm4" angle="32.02997207150153"/>
    </slot>
</behavior>
