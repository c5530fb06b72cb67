<?xml version="1.0" encoding="utf-8"?>
<behavior name="result" type="SlotBehavior" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.17722726623208343">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-15.44815752875476"/>
        <move id="rleg1" angle="-6.650989949166835"/>
        <move id="lleg2" angle="44.86436223971208"/>
        <move id="rleg2" angle="9.69249996351651"/>
        <move id="lleg3" angle="14.148578808046626"/>
        <move id="rleg3" angle="65.83988250025722"/>
        <move id="lleg4" angle="-24.30466852996743"/>
        <move id="rleg4" angle="-84.53467548921272"/>
        <move id="lleg5" angle="57.38231709852225"/>
        <move id="rleg5" angle="11.727097221437703"/>
        <move id="lleg6" angle="11.288987058369479"/>
        <move id="rleg6" angle="22.372841779498145"/>
        <move id="larm1" angle="-93.48632156348631"/>
        <move id="rarm1" angle="-61.5608405670693"/>
        <move id="larm2" angle="26.582781098294216"/>
        <move id="rarm2" angle="-43.25732606623785"/>
        <move id="larm3" angle="-56.65574677564311"/>
        <move id="rarm3" angle="45.29599869040502"/>
        <move id="larm4" angle="-29.072654060304792"/>
        <move id="rarm4" angle="15.720762121782158"/>
    </slot>
    <slot delta="0.05320430427289902">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-32.536231336053994"/>
        <move id="rleg1" angle="-34.30913250062635"/>
        <move id="lleg2" angle="-10.367733888882372"/>
        <move id="rleg2" angle="-29.036055733792455"/>
        <move id="lleg3" angle="3.1181764407327037"/>
        <move id="rleg3" angle="57.833250156755405"/>
        <move id="lleg4" angle="-25.595497058966355"/>
        <move id="rleg4" angle="-42.84861405075389"/>
        <move id="lleg5" angle="8.618591418155493"/>
        <move id="rleg5" angle="-7.524251312861125"/>
        <move id="lleg6" angle="-27.261511691248586"/>
        <move id="rleg6" angle="44.78849481886651"/>
        <move id="larm1" angle="-62.69137249914432"/>
        <move id="rarm1" angle="-101.6404503738693"/>
        <move id="larm2" angle="44.51664280424756"/>
        <move id="rarm2" angle="-11.56176700264561"/>
        <move id="larm3" angle="-61.73251353219834"/>
        <move id="rarm3" angle="68.26604569087094"/>
        <move id="larm4" angle="-4.015716165202349"/>
        <move id="rarm4" angle="5.86012825214784"/>
    </slot>
    <slot delta="0.1550283221811588">
        <move id="head1" angle="0.0"/>
        <move id="head2" angle="0.0"/>
        <move id="lleg1" angle="-16.778543631243004"/>
        <move id="rleg1" angle="-25.210951220631827"/>
        <move id="lleg2" angle="-24.611950596561023"/>
        <move id="rleg2" angle="-21.548027614190815"/>
        <move id="lleg3" angle="1.075235264474525"/>
        <move id="rleg3" angle="52.89484367680369"/>
        <move id="lleg4" angle="-5.52014557715254"/>
        <move id="rleg4" angle="-28.1098995064963"/>
        <move id="lleg5" angle="-4.646879066636224"/>
        <move id="rleg5" angle="-33.99317080920232"/>
        <move id="lleg6" angle="13.2612315901942"/>
        <move id="rleg6" angle="19.360418327036108"/>
        <move id="larm1" angle="-60.871289398502185"/>
        <move id="rarm1" angle="-94.45270186908522"/>
        <move id="larm2" angle="21.88597513250663"/>
        <move id="rarm2" angle="-41.18164212227998"/>
        <move id="larm3" angle="-106.78406661529199"/>
        <move id="rarm3" angle="111.75530498586357"/>
        <move id="larm4" angle="-10.115468679481907"/>
        <move id="rarm4" angle="33.71472433392344"/>
    </slot>
</behavior>
