<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the run's result (favourite)" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.17722726623208343">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-15.44815752875476"/>
        <move id="3" angle="-6.650989949166835"/>
        <move id="4" angle="44.86436223971208"/>
        <move id="5" angle="-9.69249996351651"/>
        <move id="6" angle="14.148578808046626"/>
        <move id="7" angle="65.83988250025722"/>
        <move id="8" angle="-24.30466852996743"/>
        <move id="9" angle="-84.53467548921272"/>
        <move id="10" angle="57.38231709852225"/>
        <move id="11" angle="11.727097221437703"/>
        <move id="12" angle="11.288987058369479"/>
        <move id="13" angle="-22.372841779498145"/>
        <move id="14" angle="-93.48632156348631"/>
        <move id="15" angle="-61.5608405670693"/>
        <move id="16" angle="26.582781098294216"/>
        <move id="17" angle="43.25732606623785"/>
        <move id="18" angle="56.65574677564311"/>
        <move id="19" angle="45.29599869040502"/>
        <move id="20" angle="29.072654060304792"/>
        <move id="21" angle="15.720762121782158"/>
    </slot>
    <slot delta="0.05320430427289902">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-32.536231336053994"/>
        <move id="3" angle="-34.30913250062635"/>
        <move id="4" angle="-10.367733888882372"/>
        <move id="5" angle="29.036055733792455"/>
        <move id="6" angle="3.1181764407327037"/>
        <move id="7" angle="57.833250156755405"/>
        <move id="8" angle="-25.595497058966355"/>
        <move id="9" angle="-42.84861405075389"/>
        <move id="10" angle="8.618591418155493"/>
        <move id="11" angle="-7.524251312861125"/>
        <move id="12" angle="-27.261511691248586"/>
        <move id="13" angle="-44.78849481886651"/>
        <move id="14" angle="-62.69137249914432"/>
        <move id="15" angle="-101.6404503738693"/>
        <move id="16" angle="44.51664280424756"/>
        <move id="17" angle="11.56176700264561"/>
        <move id="18" angle="61.73251353219834"/>
        <move id="19" angle="68.26604569087094"/>
        <move id="20" angle="4.015716165202349"/>
        <move id="21" angle="5.86012825214784"/>
    </slot>
    <slot delta="0.1550283221811588">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-16.778543631243004"/>
        <move id="3" angle="-25.210951220631827"/>
        <move id="4" angle="-24.611950596561023"/>
        <move id="5" angle="21.548027614190815"/>
        <move id="6" angle="1.075235264474525"/>
        <move id="7" angle="52.89484367680369"/>
        <move id="8" angle="-5.52014557715254"/>
        <move id="9" angle="-28.1098995064963"/>
        <move id="10" angle="-4.646879066636224"/>
        <move id="11" angle="-33.99317080920232"/>
        <move id="12" angle="13.2612315901942"/>
        <move id="13" angle="-19.360418327036108"/>
        <move id="14" angle="-60.871289398502185"/>
        <move id="15" angle="-94.45270186908522"/>
        <move id="16" angle="21.88597513250663"/>
        <move id="17" angle="41.18164212227998"/>
        <move id="18" angle="106.78406661529199"/>
        <move id="19" angle="111.75530498586357"/>
        <move id="20" angle="10.115468679481907"/>
        <move id="21" angle="33.71472433392344"/>
    </slot>
</behavior>
