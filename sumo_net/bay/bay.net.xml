<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 09:23:25 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bay.nod.xml"/>
        <edge-files value="bay.edg.xml"/>
    </input>

    <output>
        <output-file value="bay.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-395421.16,-6006654.61" convBoundary="0.00,0.00,20770.94,20166.16" origBoundary="7.396749,54.198094,7.709712,54.381586" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id="east_0" from="east_0_from" to="east_0_to" priority="-1" spreadType="center">
        <lane id="east_0_0" index="0" allow="ship" speed="12.00" length="19969.44" width="300.00" shape="336.32,5998.66 20301.57,5589.42"/>
    </edge>
    <edge id="east_1" from="east_1_from" to="east_1_to" priority="-1" spreadType="center">
        <lane id="east_1_0" index="0" allow="ship" speed="12.00" length="19952.08" width="300.00" shape="426.97,9996.61 20374.85,9587.55"/>
    </edge>
    <edge id="east_2" from="east_2_from" to="east_2_to" priority="-1" spreadType="center">
        <lane id="east_2_0" index="0" allow="ship" speed="12.00" length="19934.70" width="300.00" shape="517.66,13994.59 20448.17,13585.69"/>
    </edge>
    <edge id="north_0" from="north_0_from" to="north_0_to" priority="-1" spreadType="center">
        <lane id="north_0_0" index="0" allow="ship" speed="12.00" length="19994.65" width="300.00" shape="6503.96,163.27 6929.98,20153.38"/>
    </edge>
    <edge id="north_1" from="north_1_from" to="north_1_to" priority="-1" spreadType="center">
        <lane id="north_1_0" index="0" allow="ship" speed="12.00" length="19994.46" width="300.00" shape="10501.94,79.90 10910.59,20070.19"/>
    </edge>
    <edge id="north_2" from="north_2_from" to="north_2_to" priority="-1" spreadType="center">
        <lane id="north_2_0" index="0" allow="ship" speed="12.00" length="19994.28" width="300.00" shape="14499.96,-0.00 14891.24,19990.45"/>
    </edge>
    <edge id="northeast" from="northeast_from" to="northeast_to" priority="-1" spreadType="center">
        <lane id="northeast_0" index="0" allow="ship" speed="12.00" length="28246.18" width="300.00" shape="414.44,84.80 20770.94,19666.91"/>
    </edge>
    <edge id="south_0" from="south_0_from" to="south_0_to" priority="-1" spreadType="center">
        <lane id="south_0_0" index="0" allow="ship" speed="12.00" length="19994.68" width="300.00" shape="6332.89,20166.16 5904.27,176.08"/>
    </edge>
    <edge id="south_1" from="south_1_from" to="south_1_to" priority="-1" spreadType="center">
        <lane id="south_1_0" index="0" allow="ship" speed="12.00" length="19994.49" width="300.00" shape="10313.50,20082.45 9902.24,92.19"/>
    </edge>
    <edge id="south_2" from="south_2_from" to="south_2_to" priority="-1" spreadType="center">
        <lane id="south_2_0" index="0" allow="ship" speed="12.00" length="19994.31" width="300.00" shape="14294.14,20002.19 13900.26,11.76"/>
    </edge>
    <edge id="southwest" from="southwest_from" to="southwest_to" priority="-1" spreadType="center">
        <lane id="southwest_0" index="0" allow="ship" speed="12.00" length="28244.91" width="300.00" shape="20356.51,20098.73 -0.00,518.45"/>
    </edge>
    <edge id="west_0" from="west_0_from" to="west_0_to" priority="-1" spreadType="center">
        <lane id="west_0_0" index="0" allow="ship" speed="12.00" length="19966.84" width="300.00" shape="20312.56,6189.14 349.91,6598.35"/>
    </edge>
    <edge id="west_1" from="west_1_from" to="west_1_to" priority="-1" spreadType="center">
        <lane id="west_1_0" index="0" allow="ship" speed="12.00" length="19949.47" width="300.00" shape="20385.85,10187.27 440.57,10596.31"/>
    </edge>
    <edge id="west_2" from="west_2_from" to="west_2_to" priority="-1" spreadType="center">
        <lane id="west_2_0" index="0" allow="ship" speed="12.00" length="19932.10" width="300.00" shape="20459.17,14185.41 531.27,14594.29"/>
    </edge>

    <junction id="east_0_from" type="dead_end" x="336.32" y="5998.66" incLanes="" intLanes="" shape="339.39,6148.63 333.24,5848.69"/>
    <junction id="east_0_to" type="dead_end" x="20301.57" y="5589.42" incLanes="east_0_0" intLanes="" shape="20298.49,5439.45 20304.64,5739.39"/>
    <junction id="east_1_from" type="dead_end" x="426.97" y="9996.61" incLanes="" intLanes="" shape="430.04,10146.58 423.89,9846.65"/>
    <junction id="east_1_to" type="dead_end" x="20374.85" y="9587.55" incLanes="east_1_0" intLanes="" shape="20371.78,9437.58 20377.93,9737.51"/>
    <junction id="east_2_from" type="dead_end" x="517.66" y="13994.59" incLanes="" intLanes="" shape="520.74,14144.56 514.59,13844.62"/>
    <junction id="east_2_to" type="dead_end" x="20448.17" y="13585.69" incLanes="east_2_0" intLanes="" shape="20445.10,13435.72 20451.25,13735.66"/>
    <junction id="north_0_from" type="dead_end" x="6503.96" y="163.27" incLanes="" intLanes="" shape="6353.99,166.47 6653.93,160.08"/>
    <junction id="north_0_to" type="dead_end" x="6929.98" y="20153.38" incLanes="north_0_0" intLanes="" shape="7079.95,20150.19 6780.01,20156.58"/>
    <junction id="north_1_from" type="dead_end" x="10501.94" y="79.90" incLanes="" intLanes="" shape="10351.98,82.97 10651.91,76.84"/>
    <junction id="north_1_to" type="dead_end" x="10910.59" y="20070.19" incLanes="north_1_0" intLanes="" shape="11060.56,20067.12 10760.62,20073.25"/>
    <junction id="north_2_from" type="dead_end" x="14499.96" y="0.00" incLanes="" intLanes="" shape="14349.99,2.94 14649.93,-2.94"/>
    <junction id="north_2_to" type="dead_end" x="14891.24" y="19990.45" incLanes="north_2_0" intLanes="" shape="15041.21,19987.52 14741.27,19993.39"/>
    <junction id="northeast_from" type="dead_end" x="414.44" y="84.80" incLanes="" intLanes="" shape="310.45,192.90 518.43,-23.30"/>
    <junction id="northeast_to" type="dead_end" x="20770.94" y="19666.91" incLanes="northeast_0" intLanes="" shape="20874.93,19558.81 20666.95,19775.01"/>
    <junction id="south_0_from" type="dead_end" x="6332.89" y="20166.16" incLanes="" intLanes="" shape="6482.86,20162.95 6182.93,20169.38"/>
    <junction id="south_0_to" type="dead_end" x="5904.27" y="176.08" incLanes="south_0_0" intLanes="" shape="5754.30,179.29 6054.23,172.86"/>
    <junction id="south_1_from" type="dead_end" x="10313.50" y="20082.45" incLanes="" intLanes="" shape="10463.47,20079.36 10163.53,20085.53"/>
    <junction id="south_1_to" type="dead_end" x="9902.24" y="92.19" incLanes="south_1_0" intLanes="" shape="9752.28,95.27 10052.21,89.10"/>
    <junction id="south_2_from" type="dead_end" x="14294.14" y="20002.19" incLanes="" intLanes="" shape="14444.11,19999.24 14144.17,20005.15"/>
    <junction id="south_2_to" type="dead_end" x="13900.26" y="11.76" incLanes="south_2_0" intLanes="" shape="13750.29,14.72 14050.23,8.81"/>
    <junction id="southwest_from" type="dead_end" x="20356.51" y="20098.73" incLanes="" intLanes="" shape="20460.50,19990.63 20252.53,20206.84"/>
    <junction id="southwest_to" type="dead_end" x="0.00" y="518.45" incLanes="southwest_0" intLanes="" shape="-103.98,626.56 103.98,410.34"/>
    <junction id="west_0_from" type="dead_end" x="20312.56" y="6189.14" incLanes="" intLanes="" shape="20309.48,6039.17 20315.63,6339.11"/>
    <junction id="west_0_to" type="dead_end" x="349.91" y="6598.35" incLanes="west_0_0" intLanes="" shape="352.99,6748.32 346.84,6448.39"/>
    <junction id="west_1_from" type="dead_end" x="20385.85" y="10187.27" incLanes="" intLanes="" shape="20382.77,10037.30 20388.92,10337.23"/>
    <junction id="west_1_to" type="dead_end" x="440.57" y="10596.31" incLanes="west_1_0" intLanes="" shape="443.65,10746.28 437.49,10446.34"/>
    <junction id="west_2_from" type="dead_end" x="20459.17" y="14185.41" incLanes="" intLanes="" shape="20456.10,14035.45 20462.25,14335.38"/>
    <junction id="west_2_to" type="dead_end" x="531.27" y="14594.29" incLanes="west_2_0" intLanes="" shape="534.35,14744.25 528.19,14444.32"/>

</net>
