<?xml version="1.0" encoding="utf-8"?>
<behavior name="favourite" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.12996485586070247">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.8001921706347801"/>
        <move id="rleg1" angle="-16.853265083585136"/>
        <move id="lleg2" angle="7.744848550100052"/>
        <move id="rleg2" angle="-3.7676202430187473"/>
        <move id="lleg3" angle="38.03118295600685"/>
        <move id="rleg3" angle="70.67773634901876"/>
        <move id="lleg4" angle="-50.56939164630022"/>
        <move id="rleg4" angle="-117.32312393115527"/>
        <move id="lleg5" angle="71.81401319852816"/>
        <move id="rleg5" angle="-9.190406834148668"/>
        <move id="lleg6" angle="12.008710822285089"/>
        <move id="rleg6" angle="0.30195309897166567"/>
        <move id="larm1" angle="-74.13826859856877"/>
        <move id="rarm1" angle="-88.75529970709833"/>
        <move id="larm2" angle="9.490047874991713"/>
        <move id="rarm2" angle="-6.457392393108812"/>
        <move id="larm3" angle="-87.15822081658396"/>
        <move id="rarm3" angle="92.98079090535552"/>
        <move id="larm4" angle="0.9704093674260577"/>
        <move id="rarm4" angle="-0.6283207202126355"/>
    </slot>
    <slot delta="0.09906106961020555">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-5.369087879383002"/>
        <move id="rleg1" angle="-52.68044291002373"/>
        <move id="lleg2" angle="26.597809212014333"/>
        <move id="rleg2" angle="-4.3835895387390735"/>
        <move id="lleg3" angle="-23.392058262480994"/>
        <move id="rleg3" angle="95.64827694765043"/>
        <move id="lleg4" angle="0.6791708525952203"/>
        <move id="rleg4" angle="-4.572145469045239"/>
        <move id="lleg5" angle="43.079777108796044"/>
        <move id="rleg5" angle="-5.313322611113552"/>
        <move id="lleg6" angle="9.135767336795546"/>
        <move id="rleg6" angle="1.2183938586080671"/>
        <move id="larm1" angle="-82.72948797283385"/>
        <move id="rarm1" angle="-107.35304416955626"/>
        <move id="larm2" angle="7.535389843176782"/>
        <move id="rarm2" angle="-5.413801212969609"/>
        <move id="larm3" angle="-98.06159944982798"/>
        <move id="rarm3" angle="79.01156060627072"/>
        <move id="larm4" angle="-1.4509533709651734"/>
        <move id="rarm4" angle="8.676186346759769"/>
    </slot>
    <slot delta="0.2044414916684015">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-0.7827785881041791"/>
        <move id="rleg1" angle="-0.9411357037248536"/>
        <move id="lleg2" angle="3.1100786669921234"/>
        <move id="rleg2" angle="-14.052117296870549"/>
        <move id="lleg3" angle="-24.487789748627257"/>
        <move id="rleg3" angle="93.0215997114397"/>
        <move id="lleg4" angle="-25.53531465212966"/>
        <move id="rleg4" angle="0.9982350937830304"/>
        <move id="lleg5" angle="43.478666678515"/>
        <move id="rleg5" angle="34.75621149611153"/>
        <move id="lleg6" angle="12.536270040185563"/>
        <move id="rleg6" angle="31.388308195045227"/>
        <move id="larm1" angle="-119.75908346170387"/>
        <move id="rarm1" angle="-85.99530275053758"/>
        <move id="larm2" angle="22.152517934354663"/>
        <move id="rarm2" angle="-3.160532343749665"/>
        <move id="larm3" angle="-89.71576338775276"/>
        <move id="rarm3" angle="83.57870601208836"/>
        <move id="larm4" angle="0.7982906845555888"/>
        <move id="rarm4" angle="10.007503337006412"/>
    </slot>
</behavior>
