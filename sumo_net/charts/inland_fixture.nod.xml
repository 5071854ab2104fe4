<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo from BOYLAT.geojson, BRIDGE.geojson, COALNE.geojson, DEPARE.geojson, DISMAR.geojson, LNDARE.geojson, LOKBSN.geojson, OBSTRN.geojson, WTWAXS.geojson: x = longitude, y = latitude (WGS 84); netconvert (option proj.utm) projects them -->
<nodes>
    <node id="n0" x="7.600000000" y="50.300000000" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n1" x="7.613805531" y="50.302309358" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n2" x="7.628384043" y="50.302309357" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n3" x="7.642650404" y="50.299907466" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n4" x="7.656489010" y="50.297640958" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n5" x="7.670079680" y="50.297640958" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n6" x="7.684379130" y="50.300000000" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n7" x="7.698184651" y="50.302309358" type="unregulated" radius="32.4">
        <param key="kind" value="axis"/>
    </node>
    <node id="n8" x="7.712763159" y="50.302309358" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n9" x="7.726407685" y="50.300032329" type="unregulated" radius="10.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n10" x="7.730246068" y="50.299270630" type="unregulated" radius="10.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n11" x="7.740868140" y="50.297640958" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n12" x="7.754458810" y="50.297640958" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n13" x="7.768758250" y="50.300000000" type="unregulated" radius="35.0">
        <param key="kind" value="axis"/>
    </node>
    <node id="n14" x="7.684379130" y="50.312589930" type="unregulated" radius="50.0">
        <param key="kind" value="axis"/>
    </node>
</nodes>
