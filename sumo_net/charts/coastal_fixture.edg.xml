<?xml version="1.0" encoding="UTF-8"?>
<!-- enc2sumo: every waterway link as a pair of opposite edges; shapes in longitude,latitude -->
<edges>
    <edge id="e0" from="n0" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.186286972,51.506678334 3.061813322,51.523458169">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e0" from="n1" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.061740004,51.523245606 3.186213103,51.506465849">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e1" from="n0" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.186419848,51.506596362 3.167832535,51.557185539">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e1" from="n2" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.167492556,51.557136946 3.186080227,51.506547821">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e2" from="n0" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.186286420,51.506465775 3.259458318,51.516192384">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e2" from="n3" to="n0" priority="1" numLanes="1" speed="8.00" allow="ship" width="48.36" spreadType="right" shape="3.259385878,51.516405062 3.186213655,51.506678409">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="193.4"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e3" from="n4" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061935092,51.507320200 3.061956837,51.523351793">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="559.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e3" from="n1" to="n4" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061596489,51.523351983 3.061574870,51.507320390">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="559.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e4" from="n5" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.259560190,51.508899196 3.259602243,51.516298324">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="207.5"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e4" from="n3" to="n5" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.259241954,51.516299121 3.259199959,51.508899992">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="207.5"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e5" from="n3" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.259586688,51.516253034 3.285508973,51.552572198">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e5" from="n6" to="n3" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.285179583,51.552663648 3.259257508,51.516344411">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e6" from="n1" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061956837,51.523351793 3.061995359,51.551715272">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2479.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e6" from="n7" to="n1" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061634787,51.551715462 3.061596489,51.523351983">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2479.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e7" from="n8" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.001483559,51.551619243 3.061814921,51.551602971">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e7" from="n7" to="n8" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061815226,51.551827762 3.001483566,51.551844034">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e8" from="n7" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061995359,51.551715272 3.062034784,51.580695206">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2659.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e8" from="n9" to="n7" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061673982,51.580695396 3.061634787,51.551715462">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2659.9"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="44.81" spreadType="right" shape="3.287429301,51.551450864 3.285458973,51.552688870">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="179.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" numLanes="1" speed="8.00" allow="ship" width="44.81" spreadType="right" shape="3.285229584,51.552546976 3.287199912,51.551308974">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="179.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e10" from="n6" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.285472258,51.552697087 3.272662520,51.560743315">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e10" from="n11" to="n6" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272406559,51.560584958 3.285216299,51.552538758">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="452.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e11" from="n2" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.167789749,51.557081585 3.168781185,51.557696760">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="317.3"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e11" from="n12" to="n2" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.168526776,51.557856077 3.167535341,51.557240900">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="317.3"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e12" from="n26" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.168773943,51.559666523 3.167947301,51.585526691">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e12" from="n13" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.167586533,51.585522213 3.168413380,51.559662046">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e13" from="n26" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.168760520,51.559621677 3.185749714,51.585455005">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e13" from="n14" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.185415839,51.585540269 3.168426803,51.559706892">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="e14" from="n11" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272695338,51.560715001 3.252061365,51.586041540">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e14" from="n15" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.251739634,51.585939754 3.272373741,51.560613271">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e15" from="n11" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272714859,51.560663717 3.272936377,51.597658897">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1798.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e15" from="n16" to="n11" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272575444,51.597659736 3.272354219,51.560664555">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1798.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e16" from="n9" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.062034784,51.580695206 3.062035624,51.581311798">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2522.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e16" from="n17" to="n9" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.061674817,51.581311989 3.061673982,51.580695396">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="2522.8"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e17" from="n17" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.062028724,51.581342679 3.060055047,51.585659856">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e17" from="n18" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.059708008,51.585598279 3.061681716,51.581281108">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1562.2"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e18" from="n17" to="n19" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.062028640,51.581280925 3.064014069,51.585596010">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e18" from="n19" to="n17" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.063667199,51.585657953 3.061681800,51.581342862">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e19" from="n20" to="n18" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.021284251,51.594274703 3.024185082,51.592466784 3.024544220,51.592261101 3.024929949,51.592075033 3.025339516,51.591909911 3.025769996,51.591766911 3.026218317,51.591647055 3.026681280,51.591551198 3.059881527,51.585629068">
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
    <edge id="e21" from="n19" to="n13" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.063840634,51.585626981 3.167766917,51.585524452">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1563.3"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e22" from="n13" to="n14" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.167766917,51.585524452 3.185582777,51.585497637">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1591.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e23" from="n14" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.185582777,51.585497637 3.251900499,51.585990647">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="1477.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e24" from="n15" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.252014267,51.585903414 3.262712001,51.591316596 3.262935878,51.591435744 3.263149950,51.591561690 3.272883043,51.597579546">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="460.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e24" from="n16" to="n15" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272628777,51.597739087 3.262898875,51.591723183 3.262694610,51.591603007 3.262480989,51.591489318 3.251786731,51.586077880">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="460.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e25" from="n20" to="n21" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.021411889,51.594354155 3.001612988,51.606687918">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e25" from="n21" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.001357712,51.606528971 3.021156614,51.594195251">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="205.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e26" from="n22" to="n20" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="center" shape="3.187635976,51.603375555 3.028327794,51.598010876 3.028094751,51.597996949 3.027864287,51.597971310 3.027637915,51.597934127 3.027417124,51.597885645 3.027203366,51.597826182 3.026998046,51.597756130 3.026802513,51.597675948 3.026618054,51.597586165 3.026445880,51.597487369 3.021284251,51.594274703">
        <param key="structure" value="fairway_or_track"/>
        <param key="water_width_m" value="401.1"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
    </edge>
    <edge id="e27" from="n16" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272935067,51.597672841 3.271974503,51.602607812">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1187.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e27" from="n23" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.271616152,51.602580760 3.272576754,51.597645792">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="1187.5"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e28" from="n16" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.272923219,51.597617186 3.278920034,51.606851979">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e28" from="n24" to="n16" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.278585360,51.606936258 3.272588602,51.597701448">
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
    <edge id="e30" from="n23" to="n24" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.271922476,51.602514517 3.278879845,51.606814342">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e30" from="n24" to="n23" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.278625549,51.606973896 3.271668179,51.602674056">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="229.4"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e31" from="n22" to="n25" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.187813934,51.603356792 3.188819436,51.607054728">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="204.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="-e31" from="n25" to="n22" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.188463492,51.607092255 3.187458018,51.603394316">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="204.7"/>
        <param key="vw.least_depth_m" value="15.00"/>
    </edge>
    <edge id="e32" from="n12" to="n26" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.168834255,51.557778656 3.168773943,51.559666523">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
    <edge id="-e32" from="n26" to="n12" priority="1" numLanes="1" speed="8.00" allow="ship" width="50.00" spreadType="right" shape="3.168413380,51.559662046 3.168473707,51.557774180">
        <param key="structure" value="open_water"/>
        <param key="water_width_m" value="483.9"/>
        <param key="vw.least_depth_m" value="2.00"/>
    </edge>
</edges>
