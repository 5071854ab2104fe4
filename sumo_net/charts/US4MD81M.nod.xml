<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo from US4MD81M.000: x = longitude, y = latitude (WGS 84); netconvert (option proj.utm) projects them -->
<nodes>
    <node id="n0" x="-76.309446646" y="38.403148323" type="unregulated" radius="164.5">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n1" x="-76.408616458" y="38.561853452" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n2" x="-76.504390122" y="38.536899828" type="unregulated" radius="210.6">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n3" x="-76.452973754" y="38.578592514" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n4" x="-76.292854425" y="38.550228196" type="unregulated" radius="233.8">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n5" x="-76.345351048" y="38.562597761" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n6" x="-76.297431250" y="38.651706287" type="unregulated" radius="228.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n7" x="-76.381466169" y="38.724188645" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n8" x="-76.098263161" y="38.597580472" type="unregulated" radius="145.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n9" x="-76.223250650" y="38.663306517" type="unregulated" radius="226.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n10" x="-76.359288361" y="38.717968243" type="unregulated" radius="113.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n11" x="-76.217814414" y="38.667683604" type="unregulated" radius="173.8">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n12" x="-76.356572542" y="38.720159923" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n13" x="-76.351059059" y="38.720223775" type="unregulated" radius="7.4">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n14" x="-76.384431454" y="38.734954182" type="unregulated" radius="79.9">
        <param key="kind" value="junction"/>
    </node>
    <node id="n15" x="-76.423418743" y="38.753926894" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n16" x="-76.384473152" y="38.737113809" type="unregulated" radius="79.9">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n17" x="-76.373526436" y="38.741563204" type="unregulated" radius="76.6">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n18" x="-76.541681362" y="38.737306023" type="unregulated" radius="22.6">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n19" x="-76.538924189" y="38.737342359" type="unregulated" radius="19.7">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n20" x="-76.536213283" y="38.739538111" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n21" x="-76.385684343" y="38.799742644" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n22" x="-76.208831534" y="38.788745593" type="unregulated" radius="153.2">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n23" x="-76.240797823" y="38.881295394" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n24" x="-76.371885454" y="38.799905496" type="unregulated" radius="30.2">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n25" x="-76.420475053" y="38.883567834" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n26" x="-76.369166995" y="38.802097489" type="unregulated" radius="100.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n27" x="-76.366365866" y="38.799970181" type="unregulated" radius="12.0">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n28" x="-76.227651693" y="38.920316024" type="unregulated" radius="180.8">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n29" x="-76.484561538" y="38.908691077" type="unregulated" radius="133.8">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n30" x="-76.434898251" y="38.913632229" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n31" x="-76.451482846" y="38.913427178" type="unregulated" radius="73.1">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n32" x="-76.345230891" y="38.996782029" type="unregulated" radius="175.6">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n33" x="-76.303333972" y="38.647623459" type="unregulated" radius="228.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n34" x="-76.365603527" y="38.712360390" type="unregulated" radius="88.8">
        <param key="kind" value="junction"/>
    </node>
</nodes>
