<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.309446646,38.403148323 -76.408026625,38.531617993 -76.408616458,38.561853452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="657.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.408616458,38.561853452 -76.408026625,38.531617993 -76.309446646,38.403148323">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="657.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.504390122,38.536899828 -76.452973754,38.578592514">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.452973754,38.578592514 -76.504390122,38.536899828">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e2" from="n4" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.292854425,38.550228196 -76.328608065,38.549827843 -76.345351048,38.562597761">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="510.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e2" from="n5" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.345351048,38.562597761 -76.328608065,38.549827843 -76.292854425,38.550228196">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="510.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e3" from="n1" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.408616458,38.561853452 -76.452973754,38.578592514">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4423.6"/>
        <param key="vw.least_depth_m" value="4.50"/>
    </edge>
    <edge id="-e3" from="n3" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.452973754,38.578592514 -76.408616458,38.561853452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="4423.6"/>
        <param key="vw.least_depth_m" value="4.50"/>
    </edge>
    <edge id="e4" from="n1" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.408616458,38.561853452 -76.345351048,38.562597761">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e4" from="n5" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.345351048,38.562597761 -76.408616458,38.561853452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e5" from="n5" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.345351048,38.562597761 -76.316473236,38.638532510 -76.297431250,38.651706287">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="259.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e5" from="n6" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.297431250,38.651706287 -76.316473236,38.638532510 -76.345351048,38.562597761">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="259.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e6" from="n3" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.452973754,38.578592514 -76.381466169,38.724188645">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2697.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e6" from="n7" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.381466169,38.724188645 -76.452973754,38.578592514">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2697.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e7" from="n8" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.098263161,38.597580472 -76.101015468,38.597554608 -76.117596229,38.601717862 -76.131528039,38.612385036 -76.139957491,38.623104252 -76.178891664,38.646480557 -76.209295473,38.652650735 -76.223250650,38.663306517">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e7" from="n9" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.223250650,38.663306517 -76.209295473,38.652650735 -76.178891664,38.646480557 -76.139957491,38.623104252 -76.131528039,38.612385036 -76.117596229,38.601717862 -76.101015468,38.597554608 -76.098263161,38.597580472">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e8" from="n6" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.99" spreadType="center" shape="-76.297431250,38.651706287 -76.332955069,38.636185689 -76.346763156,38.638187693 -76.363448415,38.646635032 -76.386395735,38.693888456 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="27.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e8" from="n10" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.99" spreadType="center" shape="-76.359288361,38.717968243 -76.386395735,38.693888456 -76.363448415,38.646635032 -76.346763156,38.638187693 -76.332955069,38.636185689 -76.297431250,38.651706287">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="27.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e9" from="n6" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.297431250,38.651706287 -76.283853095,38.662656959 -76.223250650,38.663306517">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="466.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e9" from="n9" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.223250650,38.663306517 -76.283853095,38.662656959 -76.297431250,38.651706287">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="466.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e10" from="n9" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.223250650,38.663306517 -76.217814414,38.667683604">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="695.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e10" from="n11" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.217814414,38.667683604 -76.223250650,38.663306517">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="695.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e11" from="n10" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="center" shape="-76.359288361,38.717968243 -76.364719501,38.713584701 -76.367475974,38.713552490 -76.381466169,38.724188645">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e11" from="n7" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="center" shape="-76.381466169,38.724188645 -76.367475974,38.713552490 -76.364719501,38.713584701 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e12" from="n10" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.359288361,38.717968243 -76.356572542,38.720159923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e12" from="n12" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.356572542,38.720159923 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e13" from="n12" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="center" shape="-76.356572542,38.720159923 -76.351059059,38.720223775">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e13" from="n13" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="center" shape="-76.351059059,38.720223775 -76.356572542,38.720159923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e14" from="n7" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.381466169,38.724188645 -76.384431454,38.734954182">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1775.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e14" from="n14" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384431454,38.734954182 -76.381466169,38.724188645">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1775.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e15" from="n14" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384431454,38.734954182 -76.409416539,38.743296039 -76.423418743,38.753926894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1389.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e15" from="n15" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.423418743,38.753926894 -76.409416539,38.743296039 -76.384431454,38.734954182">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1389.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e16" from="n14" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384431454,38.734954182 -76.384473152,38.737113809">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e16" from="n16" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384473152,38.737113809 -76.384431454,38.734954182">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e17" from="n16" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384473152,38.737113809 -76.373526436,38.741563204">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e17" from="n17" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.373526436,38.741563204 -76.384473152,38.737113809">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e18" from="n18" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.541681362,38.737306023 -76.538924189,38.737342359">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e18" from="n19" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.538924189,38.737342359 -76.541681362,38.737306023">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e19" from="n19" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.538924189,38.737342359 -76.536213283,38.739538111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e19" from="n20" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.536213283,38.739538111 -76.538924189,38.737342359">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e20" from="n20" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.74" spreadType="center" shape="-76.536213283,38.739538111 -76.492366209,38.753066782 -76.423418743,38.753926894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e20" from="n15" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.74" spreadType="center" shape="-76.423418743,38.753926894 -76.492366209,38.753066782 -76.536213283,38.739538111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="103.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e21" from="n15" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.423418743,38.753926894 -76.423719148,38.769043967 -76.385684343,38.799742644">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1100.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e21" from="n21" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.385684343,38.799742644 -76.423719148,38.769043967 -76.423418743,38.753926894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1100.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e22" from="n22" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="center" shape="-76.208831534,38.788745593 -76.206181198,38.795253388 -76.209050472,38.801704128 -76.211847093,38.803835283 -76.209123483,38.806023633 -76.209196510,38.810343134 -76.220496003,38.825346494 -76.231688595,38.833869481 -76.229187445,38.849016623 -76.229336165,38.857655494 -76.240797823,38.881295394">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e22" from="n23" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="center" shape="-76.240797823,38.881295394 -76.229336165,38.857655494 -76.229187445,38.849016623 -76.231688595,38.833869481 -76.220496003,38.825346494 -76.209196510,38.810343134 -76.209123483,38.806023633 -76.211847093,38.803835283 -76.209050472,38.801704128 -76.206181198,38.795253388 -76.208831534,38.788745593">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e23" from="n21" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="center" shape="-76.385684343,38.799742644 -76.371885454,38.799905496">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e23" from="n24" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="center" shape="-76.371885454,38.799905496 -76.385684343,38.799742644">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e24" from="n21" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.385684343,38.799742644 -76.420217084,38.870610581 -76.420475053,38.883567834">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1452.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e24" from="n25" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.420475053,38.883567834 -76.420217084,38.870610581 -76.385684343,38.799742644">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1452.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e25" from="n24" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="24.31" spreadType="center" shape="-76.371885454,38.799905496 -76.369166995,38.802097489">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="97.2"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e25" from="n26" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="24.31" spreadType="center" shape="-76.369166995,38.802097489 -76.371885454,38.799905496">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="97.2"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e26" from="n27" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="center" shape="-76.366365866,38.799970181 -76.369166995,38.802097489">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e26" from="n26" to="n27" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="center" shape="-76.369166995,38.802097489 -76.366365866,38.799970181">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e27" from="n26" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.369166995,38.802097489 -76.352852747,38.815248161 -76.290142086,38.859159665 -76.281894338,38.861410590 -76.251850108,38.881177419 -76.240797823,38.881295394">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="401.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e27" from="n23" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.240797823,38.881295394 -76.251850108,38.881177419 -76.281894338,38.861410590 -76.290142086,38.859159665 -76.352852747,38.815248161 -76.369166995,38.802097489">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="401.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e28" from="n23" to="n28" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.240797823,38.881295394 -76.224478826,38.896588355 -76.224664339,38.907386873 -76.227651693,38.920316024">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="613.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e28" from="n28" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.227651693,38.920316024 -76.224664339,38.907386873 -76.224478826,38.896588355 -76.240797823,38.881295394">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="613.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e29" from="n25" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="center" shape="-76.420475053,38.883567834 -76.470385764,38.891590129 -76.478809760,38.897963866 -76.478944174,38.904442298 -76.484561538,38.908691077">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e29" from="n29" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="center" shape="-76.484561538,38.908691077 -76.478944174,38.904442298 -76.478809760,38.897963866 -76.470385764,38.891590129 -76.420475053,38.883567834">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e30" from="n25" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.420475053,38.883567834 -76.426476188,38.907255299 -76.434898251,38.913632229">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1334.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e30" from="n30" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434898251,38.913632229 -76.426476188,38.907255299 -76.420475053,38.883567834">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1334.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e31" from="n31" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.451482846,38.913427178 -76.434898251,38.913632229">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e31" from="n30" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434898251,38.913632229 -76.451482846,38.913427178">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e32" from="n30" to="n32" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434898251,38.913632229 -76.361628571,38.985791604 -76.345230891,38.996782029">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="645.1"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="bridge_horclr_m" value="210.30"/>
    </edge>
    <edge id="-e32" from="n32" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.345230891,38.996782029 -76.361628571,38.985791604 -76.434898251,38.913632229">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="645.1"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="bridge_horclr_m" value="210.30"/>
    </edge>
</edges>
