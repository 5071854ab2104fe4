<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo from US5MA1BO.000: x = longitude, y = latitude (WGS 84); netconvert (option proj.utm) projects them -->
<nodes>
    <node id="n0" x="-70.349299828" y="41.250774488" type="unregulated" radius="29.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n1" x="-70.346480427" y="41.252969302" type="unregulated" radius="113.1">
        <param key="kind" value="junction"/>
    </node>
    <node id="n2" x="-70.313212462" y="41.260559629" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n3" x="-70.345410752" y="41.270636509" type="unregulated" radius="114.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n4" x="-70.275857600" y="41.254854574" type="unregulated" radius="35.9">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n5" x="-70.300559175" y="41.272593198" type="unregulated" radius="113.1">
        <param key="kind" value="junction"/>
    </node>
    <node id="n6" x="-70.303380970" y="41.270399480" type="unregulated" radius="113.1">
        <param key="kind" value="junction"/>
    </node>
    <node id="n7" x="-70.326648499" y="41.287428044" type="unregulated" radius="13.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n8" x="-70.348804753" y="41.273118885" type="unregulated" radius="13.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n9" x="-70.347849833" y="41.273130071" type="unregulated" radius="26.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n10" x="-70.288329213" y="41.282098531" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n11" x="-70.349282213" y="41.273113290" type="unregulated" radius="13.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n12" x="-70.327126068" y="41.287422539" type="unregulated" radius="13.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n13" x="-70.318067827" y="41.312026907" type="unregulated" radius="26.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n14" x="-70.283620046" y="41.309894177" type="unregulated" radius="18.9">
        <param key="kind" value="junction"/>
    </node>
    <node id="n15" x="-70.325595041" y="41.306175693" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n16" x="-70.349381321" y="41.324274407" type="unregulated" radius="25.9">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n17" x="-70.318082341" y="41.312747335" type="unregulated" radius="26.7">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n18" x="-70.283149369" y="41.310259724" type="unregulated" radius="18.9">
        <param key="kind" value="terminal:ACHARE"/>
    </node>
</nodes>
