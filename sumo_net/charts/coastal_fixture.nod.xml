<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo from BCNCAR.geojson, BOYLAT.geojson, COALNE.geojson, DEPARE.geojson, HRBFAC.geojson, LIGHTS.geojson, LNDARE.geojson, RECTRC.geojson, TSSEPZ.geojson, TSSLPT.geojson, WRECKS.geojson: x = longitude, y = latitude (WGS 84); netconvert (option proj.utm) projects them -->
<nodes>
    <node id="n0" x="3.186250038" y="51.506572092" type="unregulated" radius="48.4">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n1" x="3.061776663" y="51.523351888" type="unregulated" radius="300.0">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n2" x="3.167662545" y="51.557161243" type="unregulated" radius="32.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n3" x="3.259422098" y="51.516298723" type="unregulated" radius="274.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n4" x="3.061754981" y="51.507320295" type="unregulated" radius="140.0">
        <param key="kind" value="terminal:HRBFAC"/>
    </node>
    <node id="n5" x="3.259380075" y="51.508899594" type="unregulated" radius="51.9">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n6" x="3.285344278" y="51.552617923" type="unregulated" radius="64.7">
        <param key="kind" value="junction"/>
    </node>
    <node id="n7" x="3.061815073" y="51.551715367" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n8" x="3.001483562" y="51.551731638" type="unregulated" radius="51.4">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n9" x="3.061854383" y="51.580695301" type="unregulated" radius="22.9">
        <param key="kind" value="terminal:track"/>
    </node>
    <node id="n10" x="3.287314606" y="51.551379919" type="unregulated" radius="44.8">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n11" x="3.272534539" y="51.560664136" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n12" x="3.168653981" y="51.557776418" type="unregulated" radius="32.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n13" x="3.167766917" y="51.585524452" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n14" x="3.185582777" y="51.585497637" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n15" x="3.251900499" y="51.585990647" type="unregulated" radius="300.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n16" x="3.272755910" y="51.597659317" type="unregulated" radius="184.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n17" x="3.061855220" y="51.581311894" type="unregulated" radius="22.9">
        <param key="kind" value="junction"/>
    </node>
    <node id="n18" x="3.059881527" y="51.585629068" type="unregulated" radius="91.4">
        <param key="kind" value="junction"/>
    </node>
    <node id="n19" x="3.063840634" y="51.585626981" type="unregulated" radius="91.4">
        <param key="kind" value="junction"/>
    </node>
    <node id="n20" x="3.021284251" y="51.594274703" type="unregulated" radius="262.4">
        <param key="kind" value="junction"/>
    </node>
    <node id="n21" x="3.001485350" y="51.606608445" type="unregulated" radius="51.4">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n22" x="3.187635976" y="51.603375555" type="unregulated" radius="139.0">
        <param key="kind" value="junction"/>
    </node>
    <node id="n23" x="3.271795328" y="51.602594286" type="unregulated" radius="184.3">
        <param key="kind" value="junction"/>
    </node>
    <node id="n24" x="3.278752697" y="51.606894119" type="unregulated" radius="57.3">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n25" x="3.188641464" y="51.607073491" type="unregulated" radius="51.2">
        <param key="kind" value="terminal:open_water"/>
    </node>
    <node id="n26" x="3.168593662" y="51.559664285" type="unregulated" radius="70.0">
        <param key="kind" value="junction"/>
    </node>
</nodes>
