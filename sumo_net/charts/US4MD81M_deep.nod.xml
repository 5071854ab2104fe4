<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo from US4MD81M.000: x = longitude, y = latitude (WGS 84); netconvert (option proj.utm) projects them -->
<nodes>
    <node id="n0" x="-76.347952366" y="38.407032242" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n1" x="-76.362366045" y="38.443589546" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n2" x="-76.411628263" y="38.434365440" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n3" x="-76.456471784" y="38.479180822" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n4" x="-76.376835869" y="38.482304312" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n5" x="-76.413103141" y="38.509954921" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n6" x="-76.424480761" y="38.529258753" type="unregulated" radius="159.8">
        <param key="kind" value="junction"/>
    </node>
    <node id="n7" x="-76.267532821" y="38.518101905" type="unregulated" radius="222.2">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n8" x="-76.323067967" y="38.547730395" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n9" x="-76.484921139" y="38.526347554" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n10" x="-76.482216273" y="38.528542005" type="unregulated" radius="113.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n11" x="-76.458694614" y="38.589322139" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n12" x="-76.424565945" y="38.533578085" type="unregulated" radius="159.8">
        <param key="kind" value="junction"/>
    </node>
    <node id="n13" x="-76.386611364" y="38.562116218" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n14" x="-76.433071636" y="38.546435349" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n15" x="-76.433844054" y="38.585308959" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n16" x="-76.339769396" y="38.558341403" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n17" x="-76.338181067" y="38.621004845" type="unregulated" radius="79.9">
        <param key="kind" value="junction"/>
    </node>
    <node id="n18" x="-76.375938254" y="38.579523624" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n19" x="-76.420810449" y="38.622190656" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n20" x="-76.475204166" y="38.589115167" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n21" x="-76.465208044" y="38.638924145" type="unregulated" radius="143.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n22" x="-76.098263161" y="38.597580472" type="unregulated" radius="145.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n23" x="-76.201032535" y="38.652735873" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n24" x="-76.338221209" y="38.623164556" type="unregulated" radius="79.9">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n25" x="-76.415984476" y="38.656811547" type="unregulated" radius="239.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n26" x="-76.359288361" y="38.717968243" type="unregulated" radius="113.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n27" x="-76.289323580" y="38.660436613" type="unregulated" radius="260.6">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n28" x="-76.200563989" y="38.624658211" type="unregulated" radius="162.1">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n29" x="-76.211867838" y="38.641823185" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n30" x="-76.487593095" y="38.655922642" type="unregulated" radius="159.8">
        <param key="kind" value="junction"/>
    </node>
    <node id="n31" x="-76.250759885" y="38.660855383" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n32" x="-76.171509184" y="38.700559300" type="unregulated" radius="155.8">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n33" x="-76.493101318" y="38.655852450" type="unregulated" radius="159.8">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n34" x="-76.416112078" y="38.663290427" type="unregulated" radius="239.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n35" x="-76.254608120" y="38.723458854" type="unregulated" radius="227.0">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n36" x="-76.394076045" y="38.663555181" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n37" x="-76.430615337" y="38.699836137" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n38" x="-76.434061642" y="38.734355803" type="unregulated" radius="159.8">
        <param key="kind" value="junction"/>
    </node>
    <node id="n39" x="-76.387188725" y="38.734921491" type="unregulated" radius="113.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n40" x="-76.356572542" y="38.720159923" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n41" x="-76.351059059" y="38.720223775" type="unregulated" radius="7.4">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n42" x="-76.434148030" y="38.738674966" type="unregulated" radius="159.8">
        <param key="kind" value="junction"/>
    </node>
    <node id="n43" x="-76.384473152" y="38.737113809" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n44" x="-76.373526436" y="38.741563204" type="unregulated" radius="76.6">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n45" x="-76.541681362" y="38.737306023" type="unregulated" radius="22.6">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n46" x="-76.538924189" y="38.737342359" type="unregulated" radius="19.7">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n47" x="-76.536213283" y="38.739538111" type="unregulated" radius="113.0">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n48" x="-76.467235984" y="38.738264284" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n49" x="-76.426606748" y="38.775489051" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n50" x="-76.416212525" y="38.808016927" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n51" x="-76.208868014" y="38.790905351" type="unregulated" radius="162.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n52" x="-76.217698272" y="38.823215572" type="unregulated" radius="133.2">
        <param key="kind" value="junction"/>
    </node>
    <node id="n53" x="-76.371885454" y="38.799905496" type="unregulated" radius="30.2">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n54" x="-76.371926870" y="38.802065111" type="unregulated" radius="79.9">
        <param key="kind" value="junction"/>
    </node>
    <node id="n55" x="-76.366365866" y="38.799970181" type="unregulated" radius="12.0">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n56" x="-76.377529784" y="38.806319378" type="unregulated" radius="226.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n57" x="-76.402708764" y="38.823300484" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n58" x="-76.317564304" y="38.848053024" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n59" x="-76.452355948" y="38.820533646" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n60" x="-76.428850456" y="38.887785755" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n61" x="-76.254613169" y="38.881147762" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n62" x="-76.185140843" y="38.858112365" type="unregulated" radius="133.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n63" x="-76.403217647" y="38.849215365" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n64" x="-76.398455871" y="38.888153786" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n65" x="-76.464814962" y="38.889500108" type="unregulated" radius="166.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n66" x="-76.393647269" y="38.924932308" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n67" x="-76.451482846" y="38.913427178" type="unregulated" radius="73.1">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n68" x="-76.484561538" y="38.908691077" type="unregulated" radius="133.8">
        <param key="kind" value="terminal:FAIRWY"/>
    </node>
    <node id="n69" x="-76.385899924" y="38.953105210" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n70" x="-76.408367457" y="38.970116518" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n71" x="-76.361835515" y="38.996589372" type="unregulated" radius="189.3">
        <param key="kind" value="terminal:deep_water"/>
    </node>
    <node id="n72" x="-76.339208458" y="38.618901371" type="unregulated" radius="83.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n73" x="-76.465976575" y="38.635096975" type="unregulated" radius="143.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n74" x="-76.365072546" y="38.712362745" type="unregulated" radius="88.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n75" x="-76.459061482" y="38.889226603" type="unregulated" radius="166.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n76" x="-76.445198607" y="38.913505153" type="unregulated" radius="181.7">
        <param key="kind" value="junction"/>
    </node>
</nodes>
