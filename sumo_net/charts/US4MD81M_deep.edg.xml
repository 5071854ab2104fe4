<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.347952366,38.407032242 -76.362366045,38.443589546">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1560.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.362366045,38.443589546 -76.347952366,38.407032242">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1560.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.411628263,38.434365440 -76.448229513,38.479283033 -76.456471784,38.479180822">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.456471784,38.479180822 -76.448229513,38.479283033 -76.411628263,38.434365440">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e2" from="n2" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.411628263,38.434365440 -76.362366045,38.443589546">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="940.0"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e2" from="n1" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.362366045,38.443589546 -76.411628263,38.434365440">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="940.0"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e3" from="n1" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.362366045,38.443589546 -76.376835869,38.482304312">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e3" from="n4" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.376835869,38.482304312 -76.362366045,38.443589546">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e4" from="n3" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.456471784,38.479180822 -76.413103141,38.509954921">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e4" from="n5" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.413103141,38.509954921 -76.456471784,38.479180822">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="729.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e5" from="n4" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.376835869,38.482304312 -76.413103141,38.509954921">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e5" from="n5" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.413103141,38.509954921 -76.376835869,38.482304312">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="949.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e6" from="n5" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.413103141,38.509954921 -76.421603904,38.522813161 -76.424480761,38.529258753">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1399.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e6" from="n6" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424480761,38.529258753 -76.421603904,38.522813161 -76.413103141,38.509954921">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1399.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e7" from="n7" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="18.70" spreadType="center" shape="-76.267532821,38.518101905 -76.286814960,38.520051792 -76.292351908,38.522151022 -76.300599606,38.522059693 -76.308964648,38.528447101 -76.309003784,38.530606872 -76.303582646,38.534987778 -76.303660618,38.539307324 -76.309277851,38.545725246 -76.323067967,38.547730395">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="74.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e7" from="n8" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="18.70" spreadType="center" shape="-76.323067967,38.547730395 -76.309277851,38.545725246 -76.303660618,38.539307324 -76.303582646,38.534987778 -76.309003784,38.530606872 -76.308964648,38.528447101 -76.300599606,38.522059693 -76.292351908,38.522151022 -76.286814960,38.520051792 -76.267532821,38.518101905">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="74.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e8" from="n9" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.484921139,38.526347554 -76.482216273,38.528542005">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="665.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e8" from="n10" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.482216273,38.528542005 -76.484921139,38.526347554">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="665.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.482216273,38.528542005 -76.424480761,38.529258753">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424480761,38.529258753 -76.482216273,38.528542005">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.482216273,38.528542005 -76.458694614,38.589322139">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e10" from="n11" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.458694614,38.589322139 -76.482216273,38.528542005">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1266.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e11" from="n6" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424480761,38.529258753 -76.424565945,38.533578085">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1267.9"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e11" from="n12" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424565945,38.533578085 -76.424480761,38.529258753">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1267.9"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424565945,38.533578085 -76.391904375,38.551252479 -76.386611364,38.562116218">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.5"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.386611364,38.562116218 -76.391904375,38.551252479 -76.424565945,38.533578085">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="842.5"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.424565945,38.533578085 -76.427358147,38.535704256 -76.433071636,38.546435349">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="822.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.433071636,38.546435349 -76.427358147,38.535704256 -76.424565945,38.533578085">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="822.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e14" from="n14" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.433071636,38.546435349 -76.436380413,38.574477028 -76.433844054,38.585308959">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="568.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e14" from="n15" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.433844054,38.585308959 -76.436380413,38.574477028 -76.433071636,38.546435349">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="568.7"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e15" from="n8" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.323067967,38.547730395 -76.325818144,38.547699278 -76.339769396,38.558341403">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1299.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e15" from="n16" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.339769396,38.558341403 -76.325818144,38.547699278 -76.323067967,38.547730395">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1299.0"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e16" from="n16" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.339769396,38.558341403 -76.350852480,38.562534395 -76.386611364,38.562116218">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e16" from="n13" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.386611364,38.562116218 -76.350852480,38.562534395 -76.339769396,38.558341403">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1241.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e17" from="n16" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.339769396,38.558341403 -76.338181067,38.621004845">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1778.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e17" from="n17" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.338181067,38.621004845 -76.339769396,38.558341403">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1778.2"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e18" from="n13" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.386611364,38.562116218 -76.386694382,38.566435597 -76.383984993,38.568627847 -76.375938254,38.579523624">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="882.6"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e18" from="n18" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.375938254,38.579523624 -76.383984993,38.568627847 -76.386694382,38.566435597 -76.386611364,38.562116218">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="882.6"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e19" from="n18" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="center" shape="-76.375938254,38.579523624 -76.370558741,38.586067283 -76.365178262,38.592610706 -76.348950126,38.607920141 -76.346238041,38.610111552 -76.343485506,38.610143191 -76.338181067,38.621004845">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e19" from="n17" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.85" spreadType="center" shape="-76.338181067,38.621004845 -76.343485506,38.610143191 -76.346238041,38.610111552 -76.348950126,38.607920141 -76.365178262,38.592610706 -76.370558741,38.586067283 -76.375938254,38.579523624">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="51.4"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e20" from="n15" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.433844054,38.585308959 -76.458694614,38.589322139">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3542.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e20" from="n11" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.458694614,38.589322139 -76.433844054,38.585308959">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="3542.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e21" from="n15" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="34.69" spreadType="center" shape="-76.433844054,38.585308959 -76.431221203,38.591821557 -76.420810449,38.622190656">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="138.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e21" from="n19" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="34.69" spreadType="center" shape="-76.420810449,38.622190656 -76.431221203,38.591821557 -76.433844054,38.585308959">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="138.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e22" from="n20" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.475204166,38.589115167 -76.458694614,38.589322139">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e22" from="n11" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.458694614,38.589322139 -76.475204166,38.589115167">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e23" from="n20" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.475204166,38.589115167 -76.465208044,38.638924145">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e23" from="n21" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.465208044,38.638924145 -76.475204166,38.589115167">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="705.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e24" from="n11" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.458694614,38.589322139 -76.465208044,38.638924145">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2814.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e24" from="n21" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.465208044,38.638924145 -76.458694614,38.589322139">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2814.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e25" from="n22" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.098263161,38.597580472 -76.101015468,38.597554608 -76.117596229,38.601717862 -76.131528039,38.612385036 -76.139957491,38.623104252 -76.178891664,38.646480557 -76.198242232,38.650604306 -76.201032535,38.652735873">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e25" from="n23" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.201032535,38.652735873 -76.198242232,38.650604306 -76.178891664,38.646480557 -76.139957491,38.623104252 -76.131528039,38.612385036 -76.117596229,38.601717862 -76.101015468,38.597554608 -76.098263161,38.597580472">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="262.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e26" from="n17" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.338181067,38.621004845 -76.338221209,38.623164556">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="810.4"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e26" from="n24" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.338221209,38.623164556 -76.338181067,38.621004845">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="810.4"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e27" from="n19" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.420810449,38.622190656 -76.415899431,38.652492290 -76.415984476,38.656811547">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="682.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e27" from="n25" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.415984476,38.656811547 -76.415899431,38.652492290 -76.420810449,38.622190656">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="682.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e28" from="n24" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="center" shape="-76.338221209,38.623164556 -76.343888551,38.631740260 -76.385812459,38.663653394 -76.372823663,38.704849281 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e28" from="n26" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="23.47" spreadType="center" shape="-76.359288361,38.717968243 -76.372823663,38.704849281 -76.385812459,38.663653394 -76.343888551,38.631740260 -76.338221209,38.623164556">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="93.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e29" from="n24" to="n27" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.338221209,38.623164556 -76.335588369,38.629675152 -76.335628445,38.631834862 -76.316631323,38.647171400 -76.300185426,38.651675703 -76.289323580,38.660436613">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="577.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e29" from="n27" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.289323580,38.660436613 -76.300185426,38.651675703 -76.316631323,38.647171400 -76.335628445,38.631834862 -76.335588369,38.629675152 -76.338221209,38.623164556">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="577.6"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e30" from="n28" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.200563989,38.624658211 -76.211867838,38.641823185">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="648.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e30" from="n29" to="n28" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.211867838,38.641823185 -76.200563989,38.624658211">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="648.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e31" from="n21" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.465208044,38.638924145 -76.487593095,38.655922642">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1048.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e31" from="n30" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.487593095,38.655922642 -76.465208044,38.638924145">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1048.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e32" from="n29" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.211867838,38.641823185 -76.250759885,38.660855383">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1577.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e32" from="n31" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.250759885,38.660855383 -76.211867838,38.641823185">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1577.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e33" from="n29" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.211867838,38.641823185 -76.201032535,38.652735873">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2290.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e33" from="n23" to="n29" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.201032535,38.652735873 -76.211867838,38.641823185">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="2290.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e34" from="n23" to="n32" priority="1" numLanes="1" speed="8.00" allow="ship" width="5.68" spreadType="center" shape="-76.201032535,38.652735873 -76.184720050,38.665863351 -76.179671260,38.693996716 -76.171509184,38.700559300">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="22.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e34" from="n32" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="5.68" spreadType="center" shape="-76.171509184,38.700559300 -76.179671260,38.693996716 -76.184720050,38.665863351 -76.201032535,38.652735873">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="22.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e35" from="n33" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.493101318,38.655852450 -76.487593095,38.655922642">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="747.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e35" from="n30" to="n33" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.487593095,38.655922642 -76.493101318,38.655852450">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="747.3"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e36" from="n30" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.487593095,38.655922642 -76.415984476,38.656811547">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1257.9"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e36" from="n25" to="n30" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.415984476,38.656811547 -76.487593095,38.655922642">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1257.9"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e37" from="n25" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.415984476,38.656811547 -76.416112078,38.663290427">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="656.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e37" from="n34" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416112078,38.663290427 -76.415984476,38.656811547">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="656.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e38" from="n27" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="17.40" spreadType="center" shape="-76.289323580,38.660436613 -76.250759885,38.660855383">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="69.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e38" from="n31" to="n27" priority="1" numLanes="1" speed="8.00" allow="ship" width="17.40" spreadType="center" shape="-76.250759885,38.660855383 -76.289323580,38.660436613">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="69.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e39" from="n31" to="n35" priority="1" numLanes="1" speed="8.00" allow="ship" width="38.48" spreadType="center" shape="-76.250759885,38.660855383 -76.245887197,38.697630244 -76.259894515,38.710441087 -76.254608120,38.723458854">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="153.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e39" from="n35" to="n31" priority="1" numLanes="1" speed="8.00" allow="ship" width="38.48" spreadType="center" shape="-76.254608120,38.723458854 -76.259894515,38.710441087 -76.245887197,38.697630244 -76.250759885,38.660855383">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="153.9"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e40" from="n34" to="n36" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416112078,38.663290427 -76.394076045,38.663555181">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="583.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e40" from="n36" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.394076045,38.663555181 -76.416112078,38.663290427">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="583.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e41" from="n34" to="n37" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416112078,38.663290427 -76.430615337,38.699836137">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="424.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e41" from="n37" to="n34" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.430615337,38.699836137 -76.416112078,38.663290427">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="424.2"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e42" from="n37" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.430615337,38.699836137 -76.434061642,38.734355803">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1053.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e42" from="n38" to="n37" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434061642,38.734355803 -76.430615337,38.699836137">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1053.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e43" from="n26" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="center" shape="-76.359288361,38.717968243 -76.364719501,38.713584701 -76.367475974,38.713552490 -76.387188725,38.734921491">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e43" from="n39" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="20.44" spreadType="center" shape="-76.387188725,38.734921491 -76.367475974,38.713552490 -76.364719501,38.713584701 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="81.8"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e44" from="n26" to="n40" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.359288361,38.717968243 -76.356572542,38.720159923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e44" from="n40" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.356572542,38.720159923 -76.359288361,38.717968243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="534.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e45" from="n40" to="n41" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="center" shape="-76.356572542,38.720159923 -76.351059059,38.720223775">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e45" from="n41" to="n40" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.43" spreadType="center" shape="-76.351059059,38.720223775 -76.356572542,38.720159923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="29.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e46" from="n38" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434061642,38.734355803 -76.387188725,38.734921491">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1943.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e46" from="n39" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.387188725,38.734921491 -76.434061642,38.734355803">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1943.6"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e47" from="n38" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434061642,38.734355803 -76.434148030,38.738674966">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1147.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e47" from="n42" to="n38" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434148030,38.738674966 -76.434061642,38.734355803">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1147.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e48" from="n39" to="n43" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.387188725,38.734921491 -76.384473152,38.737113809">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e48" from="n43" to="n39" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384473152,38.737113809 -76.387188725,38.734921491">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1319.4"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e49" from="n43" to="n44" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.384473152,38.737113809 -76.373526436,38.741563204">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e49" from="n44" to="n43" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.373526436,38.741563204 -76.384473152,38.737113809">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="306.3"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e50" from="n45" to="n46" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.541681362,38.737306023 -76.538924189,38.737342359">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e50" from="n46" to="n45" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.538924189,38.737342359 -76.541681362,38.737306023">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e51" from="n46" to="n47" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.538924189,38.737342359 -76.536213283,38.739538111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e51" from="n47" to="n46" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.66" spreadType="center" shape="-76.536213283,38.739538111 -76.538924189,38.737342359">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="78.7"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e52" from="n48" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.467235984,38.738264284 -76.434148030,38.738674966">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="537.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e52" from="n42" to="n48" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434148030,38.738674966 -76.467235984,38.738264284">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="537.1"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e53" from="n48" to="n47" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.467235984,38.738264284 -76.517140847,38.750587695 -76.536213283,38.739538111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="535.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e53" from="n47" to="n48" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.536213283,38.739538111 -76.517140847,38.750587695 -76.467235984,38.738264284">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="535.0"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e54" from="n42" to="n49" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.434148030,38.738674966 -76.431520038,38.745187512 -76.429279316,38.771136192 -76.426606748,38.775489051">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1071.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e54" from="n49" to="n42" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.426606748,38.775489051 -76.429279316,38.771136192 -76.431520038,38.745187512 -76.434148030,38.738674966">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1071.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e55" from="n49" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.426606748,38.775489051 -76.424062744,38.786320572 -76.416212525,38.808016927">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e55" from="n50" to="n49" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416212525,38.808016927 -76.424062744,38.786320572 -76.426606748,38.775489051">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e56" from="n51" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.58" spreadType="center" shape="-76.208868014,38.790905351 -76.206144793,38.793093630 -76.206181198,38.795253388 -76.209050472,38.801704128 -76.211847093,38.803835283 -76.209123483,38.806023633 -76.209196510,38.810343134 -76.217698272,38.823215572">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="26.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e56" from="n52" to="n51" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.58" spreadType="center" shape="-76.217698272,38.823215572 -76.209196510,38.810343134 -76.209123483,38.806023633 -76.211847093,38.803835283 -76.209050472,38.801704128 -76.206181198,38.795253388 -76.206144793,38.793093630 -76.208868014,38.790905351">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="26.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e57" from="n53" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="center" shape="-76.371885454,38.799905496 -76.371926870,38.802065111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e57" from="n54" to="n53" priority="1" numLanes="1" speed="8.00" allow="ship" width="30.21" spreadType="center" shape="-76.371926870,38.802065111 -76.371885454,38.799905496">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="120.8"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e58" from="n55" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="center" shape="-76.366365866,38.799970181 -76.371926870,38.802065111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e58" from="n54" to="n55" priority="1" numLanes="1" speed="8.00" allow="ship" width="12.03" spreadType="center" shape="-76.371926870,38.802065111 -76.366365866,38.799970181">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="48.1"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e59" from="n54" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.371926870,38.802065111 -76.377529784,38.806319378">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="487.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e59" from="n56" to="n54" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.377529784,38.806319378 -76.371926870,38.802065111">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="487.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e60" from="n56" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.377529784,38.806319378 -76.391582021,38.819113393 -76.402708764,38.823300484">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="652.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e60" from="n57" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.402708764,38.823300484 -76.391582021,38.819113393 -76.377529784,38.806319378">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="652.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e61" from="n56" to="n58" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.377529784,38.806319378 -76.363894324,38.815119765 -76.317564304,38.848053024">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="208.8"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e61" from="n58" to="n56" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.317564304,38.848053024 -76.363894324,38.815119765 -76.377529784,38.806319378">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="208.8"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e62" from="n50" to="n59" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416212525,38.808016927 -76.452355948,38.820533646">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e62" from="n59" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.452355948,38.820533646 -76.416212525,38.808016927">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e63" from="n50" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.416212525,38.808016927 -76.402708764,38.823300484">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e63" from="n57" to="n50" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.402708764,38.823300484 -76.416212525,38.808016927">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="904.0"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e64" from="n59" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.452355948,38.820533646 -76.423238016,38.883534185 -76.428850456,38.887785755">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e64" from="n60" to="n59" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.428850456,38.887785755 -76.423238016,38.883534185 -76.452355948,38.820533646">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="751.7"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e65" from="n52" to="n61" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="center" shape="-76.217698272,38.823215572 -76.231688595,38.833869481 -76.229187445,38.849016623 -76.229336165,38.857655494 -76.246248515,38.876917148 -76.254613169,38.881147762">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e65" from="n61" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="6.34" spreadType="center" shape="-76.254613169,38.881147762 -76.246248515,38.876917148 -76.229336165,38.857655494 -76.229187445,38.849016623 -76.231688595,38.833869481 -76.217698272,38.823215572">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="25.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e66" from="n52" to="n62" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.88" spreadType="center" shape="-76.217698272,38.823215572 -76.206764202,38.829809409 -76.206910109,38.838448381 -76.204185054,38.840636626 -76.196153584,38.855839972 -76.196189767,38.857999715 -76.193463647,38.860187720 -76.187939017,38.860244049 -76.185140843,38.858112365">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="31.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e66" from="n62" to="n52" priority="1" numLanes="1" speed="8.00" allow="ship" width="7.88" spreadType="center" shape="-76.185140843,38.858112365 -76.187939017,38.860244049 -76.193463647,38.860187720 -76.196189767,38.857999715 -76.196153584,38.855839972 -76.204185054,38.840636626 -76.206910109,38.838448381 -76.206764202,38.829809409 -76.217698272,38.823215572">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="31.5"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e67" from="n57" to="n63" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.402708764,38.823300484 -76.403217647,38.849215365">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e67" from="n63" to="n57" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.403217647,38.849215365 -76.402708764,38.823300484">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e68" from="n58" to="n61" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.30" spreadType="center" shape="-76.317564304,38.848053024 -76.284578878,38.857060896 -76.279093373,38.859281206 -76.268274836,38.872359789 -76.260101129,38.878928570 -76.254613169,38.881147762">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="101.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e68" from="n61" to="n58" priority="1" numLanes="1" speed="8.00" allow="ship" width="25.30" spreadType="center" shape="-76.254613169,38.881147762 -76.260101129,38.878928570 -76.268274836,38.872359789 -76.279093373,38.859281206 -76.284578878,38.857060896 -76.317564304,38.848053024">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="101.2"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e69" from="n63" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.403217647,38.849215365 -76.398455871,38.888153786">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e69" from="n64" to="n63" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.398455871,38.888153786 -76.403217647,38.849215365">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="681.8"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e70" from="n60" to="n65" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.428850456,38.887785755 -76.464814962,38.889500108">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="-e70" from="n65" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.464814962,38.889500108 -76.428850456,38.887785755">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1680.9"/>
        <param key="vw.least_depth_m" value="5.40"/>
    </edge>
    <edge id="e71" from="n60" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.428850456,38.887785755 -76.398455871,38.888153786">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="817.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="-e71" from="n64" to="n60" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.398455871,38.888153786 -76.428850456,38.887785755">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="817.9"/>
        <param key="vw.least_depth_m" value="10.90"/>
    </edge>
    <edge id="e72" from="n64" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.398455871,38.888153786 -76.395734968,38.890346412 -76.390629697,38.912007960 -76.393647269,38.924932308">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e72" from="n66" to="n64" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.393647269,38.924932308 -76.390629697,38.912007960 -76.395734968,38.890346412 -76.398455871,38.888153786">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e73" from="n65" to="n67" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.464814962,38.889500108 -76.431743650,38.894230484 -76.429023568,38.896423868 -76.429196754,38.905061969 -76.440426468,38.913564140 -76.451482846,38.913427178">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e73" from="n67" to="n65" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.451482846,38.913427178 -76.440426468,38.913564140 -76.429196754,38.905061969 -76.429023568,38.896423868 -76.431743650,38.894230484 -76.464814962,38.889500108">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e74" from="n65" to="n68" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="center" shape="-76.464814962,38.889500108 -76.473193596,38.893714779 -76.478809760,38.897963866 -76.478944174,38.904442298 -76.484561538,38.908691077">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e74" from="n68" to="n65" priority="1" numLanes="1" speed="8.00" allow="ship" width="19.34" spreadType="center" shape="-76.484561538,38.908691077 -76.478944174,38.904442298 -76.478809760,38.897963866 -76.473193596,38.893714779 -76.464814962,38.889500108">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="77.4"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e75" from="n67" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.451482846,38.913427178 -76.393647269,38.924932308">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="-e75" from="n66" to="n67" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.393647269,38.924932308 -76.451482846,38.913427178">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="292.3"/>
        <param key="vw.least_depth_m" value="3.60"/>
    </edge>
    <edge id="e76" from="n66" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.393647269,38.924932308 -76.385899924,38.953105210">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="-e76" from="n69" to="n66" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.385899924,38.953105210 -76.393647269,38.924932308">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="610.4"/>
        <param key="vw.least_depth_m" value="18.20"/>
    </edge>
    <edge id="e77" from="n69" to="n70" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.385899924,38.953105210 -76.408367457,38.970116518">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="818.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="-e77" from="n70" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.408367457,38.970116518 -76.385899924,38.953105210">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="818.8"/>
        <param key="vw.least_depth_m" value="9.10"/>
    </edge>
    <edge id="e78" from="n69" to="n71" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.385899924,38.953105210 -76.367037952,38.979248229 -76.361835515,38.996589372">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="484.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
    </edge>
    <edge id="-e78" from="n71" to="n69" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="-76.361835515,38.996589372 -76.367037952,38.979248229 -76.385899924,38.953105210">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="484.6"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
    </edge>
</edges>
