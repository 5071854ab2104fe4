<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.34" spreadType="center" shape="-70.349299828,41.250774488 -70.346480427,41.252969302">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="117.3"/>
        <param key="vw.least_depth_m" value="20.00"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.34" spreadType="center" shape="-70.346480427,41.252969302 -70.349299828,41.250774488">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="117.3"/>
        <param key="vw.least_depth_m" value="20.00"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.346480427,41.252969302 -70.313212462,41.260559629">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e1" from="n2" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.313212462,41.260559629 -70.346480427,41.252969302">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e2" from="n1" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.346480427,41.252969302 -70.345410752,41.270636509">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e2" from="n3" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.345410752,41.270636509 -70.346480427,41.252969302">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="589.8"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e3" from="n4" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="35.93" spreadType="center" shape="-70.275857600,41.254854574 -70.300559175,41.272593198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="143.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e3" from="n5" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="35.93" spreadType="center" shape="-70.300559175,41.272593198 -70.275857600,41.254854574">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="143.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e4" from="n2" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.313212462,41.260559629 -70.345410752,41.270636509">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="621.4"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e4" from="n3" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.345410752,41.270636509 -70.313212462,41.260559629">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="621.4"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e5" from="n2" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.313212462,41.260559629 -70.303380970,41.270399480">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2344.9"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e5" from="n6" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.303380970,41.270399480 -70.313212462,41.260559629">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2344.9"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e6" from="n6" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.303380970,41.270399480 -70.326648499,41.287428044">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3770.8"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e6" from="n7" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.326648499,41.287428044 -70.303380970,41.270399480">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3770.8"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e7" from="n6" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.303380970,41.270399480 -70.300559175,41.272593198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4282.0"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e7" from="n5" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.300559175,41.272593198 -70.303380970,41.270399480">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4282.0"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e8" from="n3" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.345410752,41.270636509 -70.348804753,41.273118885">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e8" from="n8" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.348804753,41.273118885 -70.345410752,41.270636509">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e9" from="n3" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.345410752,41.270636509 -70.347849833,41.273130071">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e9" from="n9" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.347849833,41.273130071 -70.345410752,41.270636509">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e10" from="n5" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.300559175,41.272593198 -70.288329213,41.282098531">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2232.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e10" from="n10" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.288329213,41.282098531 -70.300559175,41.272593198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2232.7"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e11" from="n11" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.06" spreadType="center" shape="-70.349282213,41.273113290 -70.348804753,41.273118885">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.3"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e11" from="n8" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.06" spreadType="center" shape="-70.348804753,41.273118885 -70.349282213,41.273113290">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.3"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e12" from="n8" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.348804753,41.273118885 -70.347849833,41.273130071">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="-e12" from="n9" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.347849833,41.273130071 -70.348804753,41.273118885">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="200.2"/>
        <param key="vw.least_depth_m" value="10.00"/>
    </edge>
    <edge id="e13" from="n9" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.347849833,41.273130071 -70.327126068,41.287422539">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e13" from="n12" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.327126068,41.287422539 -70.347849833,41.273130071">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="360.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e14" from="n10" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.288329213,41.282098531 -70.318067827,41.312026907">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e14" from="n13" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.318067827,41.312026907 -70.288329213,41.282098531">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e15" from="n10" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="49.71" spreadType="center" shape="-70.288329213,41.282098531 -70.284027101,41.306286652 -70.284090717,41.309528628 -70.283620046,41.309894177">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="198.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e15" from="n14" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="49.71" spreadType="center" shape="-70.283620046,41.309894177 -70.284090717,41.309528628 -70.284027101,41.306286652 -70.288329213,41.282098531">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="198.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e16" from="n12" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.327126068,41.287422539 -70.326648499,41.287428044">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3831.3"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e16" from="n7" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.326648499,41.287428044 -70.327126068,41.287422539">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3831.3"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="e17" from="n7" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.326648499,41.287428044 -70.325595041,41.306175693">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2199.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e17" from="n15" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.325595041,41.306175693 -70.326648499,41.287428044">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2199.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e18" from="n15" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.89" spreadType="center" shape="-70.325595041,41.306175693 -70.345006739,41.320722654 -70.349381321,41.324274407">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.6"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e18" from="n16" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.89" spreadType="center" shape="-70.349381321,41.324274407 -70.345006739,41.320722654 -70.325595041,41.306175693">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.6"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e19" from="n15" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.325595041,41.306175693 -70.318067827,41.312026907">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e19" from="n13" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.318067827,41.312026907 -70.325595041,41.306175693">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1033.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e20" from="n14" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="26.75" spreadType="center" shape="-70.283620046,41.309894177 -70.291741618,41.309803310 -70.293160594,41.309066779 -70.294586665,41.308690449 -70.312262577,41.308490267 -70.318082341,41.312747335">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="107.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e20" from="n17" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="26.75" spreadType="center" shape="-70.318082341,41.312747335 -70.312262577,41.308490267 -70.294586665,41.308690449 -70.293160594,41.309066779 -70.291741618,41.309803310 -70.283620046,41.309894177">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="107.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e21" from="n14" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.74" spreadType="center" shape="-70.283620046,41.309894177 -70.283149369,41.310259724">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="119.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e21" from="n18" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="29.74" spreadType="center" shape="-70.283149369,41.310259724 -70.283620046,41.309894177">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="119.0"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e22" from="n13" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.318067827,41.312026907 -70.318082341,41.312747335">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="907.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
    <edge id="-e22" from="n17" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-70.318082341,41.312747335 -70.318067827,41.312026907">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="907.2"/>
        <param key="vw.least_depth_m" value="5.00"/>
    </edge>
</edges>
