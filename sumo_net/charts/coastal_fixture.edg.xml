<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.186250038,51.506572092 3.061776663,51.523351888">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.061776663,51.523351888 3.186250038,51.506572092">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e1" from="n0" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.186250038,51.506572092 3.167662545,51.557161243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e1" from="n2" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.167662545,51.557161243 3.186250038,51.506572092">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e2" from="n0" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.186250038,51.506572092 3.259422098,51.516298723">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e2" from="n3" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="center" shape="3.259422098,51.516298723 3.186250038,51.506572092">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e3" from="n4" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061754981,51.507320295 3.061776663,51.523351888">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="559.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e3" from="n1" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061776663,51.523351888 3.061754981,51.507320295">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="559.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e4" from="n5" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.259380075,51.508899594 3.259422098,51.516298723">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="207.5"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e4" from="n3" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.259422098,51.516298723 3.259380075,51.508899594">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="207.5"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e5" from="n3" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.259422098,51.516298723 3.285344278,51.552617923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e5" from="n6" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.285344278,51.552617923 3.259422098,51.516298723">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e6" from="n1" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061776663,51.523351888 3.061815073,51.551715367">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2479.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e6" from="n7" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061815073,51.551715367 3.061776663,51.523351888">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2479.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e7" from="n8" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.001483562,51.551731638 3.061815073,51.551715367">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e7" from="n7" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061815073,51.551715367 3.001483562,51.551731638">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e8" from="n7" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061815073,51.551715367 3.061854383,51.580695301">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2659.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e8" from="n9" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061854383,51.580695301 3.061815073,51.551715367">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2659.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="44.81" spreadType="center" shape="3.287314606,51.551379919 3.285344278,51.552617923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="179.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="44.81" spreadType="center" shape="3.285344278,51.552617923 3.287314606,51.551379919">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="179.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e10" from="n6" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.285344278,51.552617923 3.272534539,51.560664136">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e10" from="n11" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272534539,51.560664136 3.285344278,51.552617923">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e11" from="n2" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.167662545,51.557161243 3.168653981,51.557776418">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="317.3"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e11" from="n12" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.168653981,51.557776418 3.167662545,51.557161243">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="317.3"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.168653981,51.557776418 3.167766917,51.585524452">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.167766917,51.585524452 3.168653981,51.557776418">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.168653981,51.557776418 3.185582777,51.585497637">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.185582777,51.585497637 3.168653981,51.557776418">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e14" from="n11" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272534539,51.560664136 3.251900499,51.585990647">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e14" from="n15" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.251900499,51.585990647 3.272534539,51.560664136">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e15" from="n11" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272534539,51.560664136 3.272755910,51.597659317">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1798.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e15" from="n16" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272755910,51.597659317 3.272534539,51.560664136">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1798.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e16" from="n9" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061854383,51.580695301 3.061855220,51.581311894">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2522.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e16" from="n17" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061855220,51.581311894 3.061854383,51.580695301">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2522.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e17" from="n17" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061855220,51.581311894 3.059881527,51.585629068">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e17" from="n18" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.059881527,51.585629068 3.061855220,51.581311894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e18" from="n17" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.061855220,51.581311894 3.063840634,51.585626981">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e18" from="n19" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.063840634,51.585626981 3.061855220,51.581311894">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e19" from="n18" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.059881527,51.585629068 3.025242744,51.591807551 3.021284251,51.594274703">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="312.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="-e19" from="n20" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.021284251,51.594274703 3.025242744,51.591807551 3.059881527,51.585629068">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="312.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e20" from="n18" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.059881527,51.585629068 3.063840634,51.585626981">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="-e20" from="n19" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.063840634,51.585626981 3.059881527,51.585629068">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="e21" from="n19" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.063840634,51.585626981 3.167766917,51.585524452">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="-e21" from="n13" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.167766917,51.585524452 3.063840634,51.585626981">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="e22" from="n13" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.167766917,51.585524452 3.185582777,51.585497637">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1591.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="-e22" from="n14" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.185582777,51.585497637 3.167766917,51.585524452">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1591.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="e23" from="n14" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.185582777,51.585497637 3.251900499,51.585990647">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="-e23" from="n15" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.251900499,51.585990647 3.185582777,51.585497637">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="e24" from="n15" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.251900499,51.585990647 3.262820041,51.591516050 3.272755910,51.597659317">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="460.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e24" from="n16" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272755910,51.597659317 3.262820041,51.591516050 3.251900499,51.585990647">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="460.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e25" from="n20" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.021284251,51.594274703 3.001485350,51.606608445">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e25" from="n21" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.001485350,51.606608445 3.021284251,51.594274703">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e26" from="n20" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.021284251,51.594274703 3.027226254,51.597973025 3.187635976,51.603375555">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="401.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="-e26" from="n22" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.187635976,51.603375555 3.027226254,51.597973025 3.021284251,51.594274703">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="401.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e27" from="n16" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272755910,51.597659317 3.271795328,51.602594286">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1187.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e27" from="n23" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.271795328,51.602594286 3.272755910,51.597659317">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1187.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e28" from="n16" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.272755910,51.597659317 3.278752697,51.606894119">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e28" from="n24" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.278752697,51.606894119 3.272755910,51.597659317">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e29" from="n23" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.271795328,51.602594286 3.187635976,51.603375555">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1027.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="-e29" from="n22" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.187635976,51.603375555 3.271795328,51.602594286">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1027.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="false"/>
    </edge>
    <edge id="e30" from="n23" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.271795328,51.602594286 3.278752697,51.606894119">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e30" from="n24" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.278752697,51.606894119 3.271795328,51.602594286">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e31" from="n22" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.187635976,51.603375555 3.188641464,51.607073491">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="204.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e31" from="n25" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.188641464,51.607073491 3.187635976,51.603375555">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="204.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
</edges>
