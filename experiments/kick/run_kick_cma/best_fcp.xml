<?xml version="1.0" encoding="utf-8"?>
<behavior description="nao-lab CMA-ES kick: the best candidate sampled" auto_head="0" robot.type_id="0" task.name="kick" sim.engine="pybullet" task.stance="bent_knees" task.after_move="direct" task.kicking_foot="rfoot" task.ball_offset="[0.168, -0.053]" task.settle_time="0.5" behaviour.profile="linear">
    <slot delta="0.17645015075471562">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-15.023983387525618"/>
        <move id="3" angle="-6.321597916039508"/>
        <move id="4" angle="44.585203850776026"/>
        <move id="5" angle="-9.662227251077148"/>
        <move id="6" angle="16.546464395493384"/>
        <move id="7" angle="65.14620016583292"/>
        <move id="8" angle="-24.274276503802554"/>
        <move id="9" angle="-82.9541772022792"/>
        <move id="10" angle="57.36755689551495"/>
        <move id="11" angle="13.443965213014508"/>
        <move id="12" angle="11.067816978149168"/>
        <move id="13" angle="-21.46847034639935"/>
        <move id="14" angle="-92.96549058899257"/>
        <move id="15" angle="-62.95669478451865"/>
        <move id="16" angle="27.678447829395004"/>
        <move id="17" angle="44.68644885505348"/>
        <move id="18" angle="56.10126273405904"/>
        <move id="19" angle="45.66056768918055"/>
        <move id="20" angle="28.80938551081612"/>
        <move id="21" angle="16.96061195581224"/>
    </slot>
    <slot delta="0.0554188287767279">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-32.75079338895448"/>
        <move id="3" angle="-34.89107932890062"/>
        <move id="4" angle="-10.823283321039549"/>
        <move id="5" angle="27.282966852162854"/>
        <move id="6" angle="2.701755077406826"/>
        <move id="7" angle="55.70613316213111"/>
        <move id="8" angle="-25.5738716471815"/>
        <move id="9" angle="-42.35164004965212"/>
        <move id="10" angle="6.762332606079493"/>
        <move id="11" angle="-8.725183765711328"/>
        <move id="12" angle="-27.029342377268275"/>
        <move id="13" angle="-43.44825545282727"/>
        <move id="14" angle="-61.84122838197029"/>
        <move id="15" angle="-102.50872172275001"/>
        <move id="16" angle="44.52143425265075"/>
        <move id="17" angle="11.024280055343795"/>
        <move id="18" angle="60.84691707855843"/>
        <move id="19" angle="67.05775347017723"/>
        <move id="20" angle="3.648589637031307"/>
        <move id="21" angle="4.098769241933599"/>
    </slot>
    <slot delta="0.15376011096789047">
        <move id="0" angle="0.0"/>
        <move id="1" angle="0.0"/>
        <move id="2" angle="-17.0021874213576"/>
        <move id="3" angle="-25.573370256623505"/>
        <move id="4" angle="-24.56844864160286"/>
        <move id="5" angle="20.390230962489746"/>
        <move id="6" angle="0.3965539568339622"/>
        <move id="7" angle="53.63674760421027"/>
        <move id="8" angle="-7.5775518170297005"/>
        <move id="9" angle="-30.451753762824822"/>
        <move id="10" angle="-1.005743619816835"/>
        <move id="11" angle="-33.65929755214842"/>
        <move id="12" angle="13.467566966871281"/>
        <move id="13" angle="-20.908280023717843"/>
        <move id="14" angle="-60.58212017507058"/>
        <move id="15" angle="-98.6205622846362"/>
        <move id="16" angle="20.114109057369973"/>
        <move id="17" angle="41.403311616875115"/>
        <move id="18" angle="109.44225317087471"/>
        <move id="19" angle="111.2284528633723"/>
        <move id="20" angle="11.041639655081369"/>
        <move id="21" angle="31.40384336496745"/>
    </slot>
</behavior>
