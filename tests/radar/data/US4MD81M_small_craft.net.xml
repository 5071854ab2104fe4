<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-18 13:56:21 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="../../../sumo_net/charts/US4MD81M.nod.xml,small_craft.nod.xml"/>
        <edge-files value="../../../sumo_net/charts/US4MD81M.edg.xml,small_craft.edg.xml"/>
    </input>

    <output>
        <output-file value="US4MD81M_small_craft.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <junctions>
        <junctions.corner-detail value="3"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="3" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-366007.34,-4251352.09" convBoundary="0.00,0.00,38354.48,65937.66" origBoundary="-76.541682,38.403090,-76.098261,38.996867" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="19624.28,-12.60 19654.64,-27.44 19675.56,-26.09 19687.04,-8.55 19689.06,25.19"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="665.17" width="50.00" shape="11629.13,17782.74 11526.30,17805.47 11304.63,17855.65 11083.05,17906.24 10980.52,17930.22"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="565.69" width="50.00" shape="11629.13,17782.74 11229.13,17382.74"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11629.13,17782.74 11601.00,17763.99 11591.63,17745.24 11601.00,17726.49 11629.13,17707.74"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="459.62" width="50.00" shape="11304.13,17382.74 11629.13,17707.74"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="635.97" width="50.00" shape="11304.13,17382.74 10980.52,17930.22"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11304.13,17382.74 11285.38,17410.87 11266.63,17420.24 11247.88,17410.87 11229.13,17382.74"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="557.13" width="50.00" shape="10946.98,17863.14 11229.13,17382.74"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="699.63" width="50.00" shape="10946.98,17863.14 11054.75,17837.92 11287.86,17784.60 11521.06,17731.71 11629.13,17707.74"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10946.98,17863.14 10980.52,17867.33 10997.29,17879.91 10997.29,17900.88 10980.52,17930.22"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="229.12" width="6.99" shape="15874.57,35111.14 15852.74,35081.04 15807.90,35017.99 15763.10,34954.91 15741.37,34924.71"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="227.11" width="50.00" shape="15749.13,34917.66 15777.93,34940.67 15838.30,34987.94 15898.70,35035.19 15927.60,35058.11"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="28073.23,29225.07 28079.86,29258.22 28073.23,29278.10 28053.34,29284.73 28020.19,29278.10"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="264.74" width="50.00" shape="16253.04,35250.05 16210.24,35246.79 16120.68,35239.35 16031.40,35231.24 15989.42,35225.99"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="220.70" width="7.43" shape="16042.46,35172.96 16076.15,35184.75 16147.20,35207.26 16218.52,35229.09 16253.04,35238.90"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="6.43" length="16.28" width="7.43" shape="16540.37,35238.90 16544.55,35241.69 16545.94,35244.47 16544.55,35247.26 16540.37,35250.05"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="129.00" width="50.00" shape="13626.28,37098.56 13518.12,37028.26"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="294.38" width="50.00" shape="13626.28,37098.56 13629.70,37051.28 13637.29,36951.77 13645.06,36852.28 13649.02,36805.06"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13626.28,37098.56 13645.03,37070.43 13663.78,37061.06 13682.53,37070.43 13701.28,37098.56"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="279.60" width="50.00" shape="13722.57,36819.77 13718.83,36864.70 13711.56,36959.13 13704.47,37053.57 13701.28,37098.56"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" allow="ship" speed="8.00" length="292.01" width="50.00" shape="13722.57,36819.77 13518.12,37028.26"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13722.57,36819.77 13698.67,36843.67 13678.44,36849.19 13661.89,36836.32 13649.02,36805.06"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" allow="ship" speed="8.00" length="223.52" width="50.00" shape="13487.66,36959.72 13649.02,36805.06"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" allow="ship" speed="8.00" length="254.78" width="50.00" shape="13487.66,36959.72 13701.28,37098.56"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13487.66,36959.72 13520.97,36965.44 13537.15,36978.76 13536.20,36999.70 13518.12,37028.26"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="451.12" width="25.74" shape="10270.27,39412.10 9945.27,39099.23"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="636.68" width="50.00" shape="10270.27,39412.10 10511.69,38822.97"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10270.27,39412.10 10289.02,39383.97 10307.77,39374.60 10326.52,39383.97 10345.27,39412.10"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="579.28" width="50.00" shape="10564.72,38876.00 10345.27,39412.10"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="658.46" width="25.74" shape="10564.72,38876.00 10467.14,38912.37 10255.54,38988.94 10043.67,39064.85 9945.27,39099.23"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10564.72,38876.00 10531.57,38882.63 10511.69,38876.00 10505.06,38856.11 10511.69,38822.97"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="614.27" width="50.00" shape="9945.27,39060.62 10035.38,39023.98 10229.03,38943.12 10422.40,38861.59 10511.69,38822.97"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="532.48" width="50.00" shape="9945.27,39060.62 10345.27,39412.10"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="56.39" width="25.74" shape="9945.27,39060.62 9959.74,39070.27 9964.57,39079.92 9959.74,39089.57 9945.27,39099.23"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="111.14" width="50.00" shape="13681.56,37213.01 13657.38,37197.06 13640.10,37176.83 13629.74,37152.34 13626.28,37123.57"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="27.79" width="50.00" shape="13701.28,37123.57 13702.15,37130.76 13704.74,37136.89 13709.06,37141.94 13715.10,37145.93"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14639.41,37608.09 14656.19,37637.44 14656.19,37658.40 14639.41,37670.98 14605.87,37675.17"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="43.07" width="19.66" shape="0.00,37416.66 -11.06,37409.29 -14.75,37401.91 -11.06,37394.54 -0.00,37387.17"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="7.72" width="19.66" shape="236.49,37419.54 234.97,37418.28 233.31,37417.38 231.50,37416.84 229.54,37416.66"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="30.89" width="19.66" shape="229.54,37387.17 237.38,37387.89 244.63,37390.05 251.28,37393.65 257.34,37398.68"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2850.07,15134.89 2843.44,15101.74 2850.07,15081.86 2869.96,15075.23 2903.10,15081.86"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="240.40" width="19.66" shape="567.79,37695.38 535.77,37673.27 469.64,37626.06 403.72,37578.52 372.35,37555.40"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="225.71" width="25.74" shape="393.21,37534.55 423.44,37555.28 486.85,37597.56 550.47,37639.50 581.35,37659.23"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="532.78" width="50.00" shape="14016.55,44136.60 13582.90,44446.11"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" allow="ship" speed="8.00" length="663.15" width="50.00" shape="14016.55,44136.60 13918.14,44100.16 13706.22,44019.72 13494.58,43938.62 13396.99,43900.19"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" allow="ship" speed="8.00" length="66.18" width="30.21" shape="14016.55,44136.60 13999.56,44125.28 13993.90,44113.95 13999.56,44102.62 14016.55,44091.29"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" allow="ship" speed="8.00" length="616.90" width="30.21" shape="13450.02,43847.15 14016.55,44091.29"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" allow="ship" speed="8.00" length="613.52" width="50.00" shape="13450.02,43847.15 13582.90,44446.11"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13450.02,43847.15 13456.65,43880.30 13450.02,43900.19 13430.13,43906.81 13396.99,43900.19"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" allow="ship" speed="8.00" length="532.94" width="50.00" shape="13512.41,44420.48 13396.99,43900.19"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" allow="ship" speed="8.00" length="602.10" width="30.21" shape="13512.41,44420.48 14016.55,44091.29"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13512.41,44420.48 13539.65,44400.45 13560.47,44398.05 13574.89,44413.27 13582.90,44446.11"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="5.94" length="13.89" width="6.34" shape="29001.06,42677.16 29002.19,42673.02 29004.07,42671.14 29006.70,42671.52 29010.08,42674.15"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="566.00" width="50.00" shape="26554.18,53257.43 26039.96,53020.92"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="624.14" width="6.34" shape="26554.18,53257.43 26489.75,52636.63"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="26554.18,53257.43 26550.11,53223.87 26558.24,53204.55 26578.58,53199.47 26611.12,53208.62"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="579.75" width="50.00" shape="26498.69,52639.88 26611.12,53208.62"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="596.35" width="50.00" shape="26498.69,52639.88 26039.96,53020.92"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="5.94" length="13.89" width="6.34" shape="26498.69,52639.88 26495.23,52642.42 26492.59,52642.72 26490.77,52640.79 26489.75,52636.63"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" allow="ship" speed="8.00" length="545.87" width="6.34" shape="26039.96,52945.92 26489.75,52636.63"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" allow="ship" speed="8.00" length="628.68" width="50.00" shape="26039.96,52945.92 26611.12,53208.62"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="26039.96,52945.92 26068.08,52964.67 26077.46,52983.42 26068.08,53002.17 26039.96,53020.92"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="66.40" width="30.21" shape="14887.10,44164.47 14876.91,44158.62 14857.57,44149.21 14837.96,44140.46 14826.95,44136.60"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="100.41" width="24.31" shape="14826.95,44091.29 14846.77,44094.25 14867.70,44103.14 14889.74,44117.95 14912.88,44138.68"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="667.49" width="50.00" shape="10824.70,53151.97 10814.87,53257.21 10793.20,53484.23 10771.35,53711.23 10761.03,53816.42"/>
    </edge>
    <edge id=":n25_1" function="internal">
        <lane id=":n25_1_0" index="0" allow="ship" speed="8.00" length="573.03" width="19.34" shape="10824.70,53151.97 10421.35,53559.01"/>
    </edge>
    <edge id=":n25_2" function="internal">
        <lane id=":n25_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10824.70,53151.97 10805.95,53180.10 10787.20,53189.47 10768.45,53180.10 10749.70,53151.97"/>
    </edge>
    <edge id=":n25_3" function="internal">
        <lane id=":n25_3_0" index="0" allow="ship" speed="8.00" length="505.38" width="50.00" shape="10415.06,53530.69 10749.70,53151.97"/>
    </edge>
    <edge id=":n25_4" function="internal">
        <lane id=":n25_4_0" index="0" allow="ship" speed="8.00" length="448.71" width="50.00" shape="10415.06,53530.69 10761.03,53816.42"/>
    </edge>
    <edge id=":n25_5" function="internal">
        <lane id=":n25_5_0" index="0" allow="ship" speed="8.00" length="42.37" width="19.34" shape="10415.06,53530.69 10427.25,53535.41 10432.36,53541.70 10430.40,53549.57 10421.35,53559.01"/>
    </edge>
    <edge id=":n25_6" function="internal">
        <lane id=":n25_6_0" index="0" allow="ship" speed="8.00" length="360.87" width="19.34" shape="10687.24,53803.00 10421.35,53559.01"/>
    </edge>
    <edge id=":n25_7" function="internal">
        <lane id=":n25_7_0" index="0" allow="ship" speed="8.00" length="654.02" width="50.00" shape="10687.24,53803.00 10697.37,53699.91 10718.80,53477.52 10740.06,53255.11 10749.70,53151.97"/>
    </edge>
    <edge id=":n25_8" function="internal">
        <lane id=":n25_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10687.24,53803.00 10710.71,53778.69 10730.84,53772.82 10747.61,53785.39 10761.03,53816.42"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="ship" speed="8.00" length="231.48" width="24.31" shape="15157.11,44461.73 15007.63,44285.00"/>
    </edge>
    <edge id=":n26_1" function="internal">
        <lane id=":n26_1_0" index="0" allow="ship" speed="8.00" length="235.76" width="12.03" shape="15157.11,44461.73 15210.81,44232.17"/>
    </edge>
    <edge id=":n26_2" function="internal">
        <lane id=":n26_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="15157.11,44461.73 15150.48,44428.59 15157.11,44408.70 15177.00,44402.07 15210.15,44408.70"/>
    </edge>
    <edge id=":n26_3" function="internal">
        <lane id=":n26_3_0" index="0" allow="ship" speed="8.00" length="164.33" width="50.00" shape="15223.57,44244.92 15210.15,44408.70"/>
    </edge>
    <edge id=":n26_4" function="internal">
        <lane id=":n26_4_0" index="0" allow="ship" speed="8.00" length="219.63" width="24.31" shape="15223.57,44244.92 15007.63,44285.00"/>
    </edge>
    <edge id=":n26_5" function="internal">
        <lane id=":n26_5_0" index="0" allow="ship" speed="8.00" length="26.35" width="12.03" shape="15223.57,44244.92 15215.60,44246.52 15210.81,44244.92 15209.22,44240.14 15210.81,44232.17"/>
    </edge>
    <edge id=":n26_6" function="internal">
        <lane id=":n26_6_0" index="0" allow="ship" speed="8.00" length="179.45" width="12.03" shape="15033.41,44259.21 15210.81,44232.17"/>
    </edge>
    <edge id=":n26_7" function="internal">
        <lane id=":n26_7_0" index="0" allow="ship" speed="8.00" length="231.48" width="50.00" shape="15033.41,44259.21 15210.15,44408.70"/>
    </edge>
    <edge id=":n26_8" function="internal">
        <lane id=":n26_8_0" index="0" allow="ship" speed="8.00" length="53.25" width="24.31" shape="15033.41,44259.21 15036.64,44275.33 15033.41,44285.00 15023.74,44288.22 15007.63,44285.00"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" allow="ship" speed="8.00" length="26.35" width="12.03" shape="15335.41,44107.57 15343.39,44105.97 15348.17,44107.57 15349.76,44112.35 15348.17,44120.33"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="27604.27,57304.46 27581.15,57329.12 27561.12,57335.29 27544.16,57322.96 27530.29,57292.13"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" allow="ship" speed="8.00" length="42.37" width="19.34" shape="5284.00,56349.69 5271.18,56352.26 5263.48,56349.69 5260.92,56342.00 5263.48,56329.18"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="673.56" width="50.00" shape="7530.08,20008.72 7472.07,19919.26 7346.00,19726.70 7219.63,19534.34 7160.68,19445.50"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="576.62" width="50.00" shape="7530.08,20008.72 7734.31,19469.48"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7530.08,20008.72 7536.96,19975.62 7550.85,19959.92 7571.74,19961.61 7599.65,19980.68"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="474.91" width="50.00" shape="7767.85,19536.56 7599.65,19980.68"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="613.96" width="50.00" shape="7767.85,19536.56 7160.68,19445.50"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7767.85,19536.56 7734.31,19532.37 7717.54,19519.79 7717.54,19498.83 7734.31,19469.48"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="526.26" width="50.00" shape="7213.71,19392.47 7734.31,19469.48"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="703.53" width="50.00" shape="7213.71,19392.47 7275.24,19485.21 7407.30,19686.16 7539.05,19887.32 7599.65,19980.68"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7213.71,19392.47 7220.34,19425.61 7213.71,19445.50 7193.82,19452.13 7160.68,19445.50"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" allow="ship" speed="8.00" length="588.08" width="50.00" shape="9785.38,57118.58 9259.00,56856.37"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" allow="ship" speed="8.00" length="579.07" width="50.00" shape="9785.38,57118.58 9814.23,56540.22"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9785.38,57118.58 9782.09,57084.94 9790.66,57065.81 9811.11,57061.19 9843.43,57071.08"/>
    </edge>
    <edge id=":n30_3" function="internal">
        <lane id=":n30_3_0" index="0" allow="ship" speed="8.00" length="478.42" width="50.00" shape="9867.26,56593.26 9843.43,57071.08"/>
    </edge>
    <edge id=":n30_4" function="internal">
        <lane id=":n30_4_0" index="0" allow="ship" speed="8.00" length="662.74" width="50.00" shape="9867.26,56593.26 9771.43,56635.86 9563.68,56726.14 9355.65,56815.75 9259.00,56856.37"/>
    </edge>
    <edge id=":n30_5" function="internal">
        <lane id=":n30_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9867.26,56593.26 9834.12,56599.89 9814.23,56593.26 9807.60,56573.37 9814.23,56540.22"/>
    </edge>
    <edge id=":n30_6" function="internal">
        <lane id=":n30_6_0" index="0" allow="ship" speed="8.00" length="605.33" width="50.00" shape="9259.00,56781.37 9814.23,56540.22"/>
    </edge>
    <edge id=":n30_7" function="internal">
        <lane id=":n30_7_0" index="0" allow="ship" speed="8.00" length="652.30" width="50.00" shape="9259.00,56781.37 9843.43,57071.08"/>
    </edge>
    <edge id=":n30_8" function="internal">
        <lane id=":n30_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9259.00,56781.37 9287.13,56800.12 9296.50,56818.87 9287.13,56837.62 9259.00,56856.37"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="8150.33,56856.37 8122.20,56837.62 8112.83,56818.87 8122.20,56800.12 8150.33,56781.37"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17523.24,65899.25 17532.84,65931.66 17528.04,65952.06 17508.83,65960.46 17475.22,65956.86"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" allow="ship" speed="8.00" length="434.04" width="6.99" shape="20545.84,27113.49 20150.79,26933.69"/>
    </edge>
    <edge id=":n33_1" function="internal">
        <lane id=":n33_1_0" index="0" allow="ship" speed="8.00" length="439.02" width="50.00" shape="20545.84,27113.49 20194.09,26850.79"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" allow="ship" speed="8.00" length="263.61" width="50.00" shape="20545.84,27113.49 20772.61,27247.89"/>
    </edge>
    <edge id=":n33_3" function="internal">
        <lane id=":n33_3_0" index="0" allow="ship" speed="8.00" length="715.02" width="50.00" shape="20229.73,26782.56 20772.61,27247.89"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" allow="ship" speed="8.00" length="170.51" width="6.99" shape="20229.73,26782.56 20150.79,26933.69"/>
    </edge>
    <edge id=":n33_5" function="internal">
        <lane id=":n33_5_0" index="0" allow="ship" speed="8.00" length="112.42" width="50.00" shape="20229.73,26782.56 20246.41,26812.98 20246.02,26834.49 20228.59,26847.10 20194.09,26850.79"/>
    </edge>
    <edge id=":n33_6" function="internal">
        <lane id=":n33_6_0" index="0" allow="ship" speed="8.00" length="83.04" width="50.00" shape="20155.65,26924.39 20194.09,26850.79"/>
    </edge>
    <edge id=":n33_7" function="internal">
        <lane id=":n33_7_0" index="0" allow="ship" speed="8.00" length="696.64" width="50.00" shape="20155.65,26924.39 20253.42,26975.38 20464.40,27085.72 20675.25,27196.27 20772.61,27247.89"/>
    </edge>
    <edge id=":n33_8" function="internal">
        <lane id=":n33_8_0" index="0" allow="ship" speed="6.24" length="15.32" width="6.99" shape="20155.65,26924.39 20157.92,26928.54 20157.87,26931.47 20155.49,26933.19 20150.79,26933.69"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" allow="ship" speed="8.00" length="99.69" width="20.44" shape="15342.27,34485.71 15244.34,34504.34"/>
    </edge>
    <edge id=":n34_1" function="internal">
        <lane id=":n34_1_0" index="0" allow="ship" speed="8.00" length="237.10" width="6.99" shape="15342.27,34485.71 15182.78,34310.27"/>
    </edge>
    <edge id=":n34_2" function="internal">
        <lane id=":n34_2_0" index="0" allow="ship" speed="6.23" length="15.31" width="6.99" shape="15342.27,34485.71 15341.57,34481.04 15342.63,34478.31 15345.45,34477.51 15350.03,34478.66"/>
    </edge>
    <edge id=":n34_3" function="internal">
        <lane id=":n34_3_0" index="0" allow="ship" speed="8.00" length="237.10" width="6.99" shape="15190.54,34303.22 15350.03,34478.66"/>
    </edge>
    <edge id=":n34_4" function="internal">
        <lane id=":n34_4_0" index="0" allow="ship" speed="8.00" length="208.19" width="20.44" shape="15190.54,34303.22 15244.34,34504.34"/>
    </edge>
    <edge id=":n34_5" function="internal">
        <lane id=":n34_5_0" index="0" allow="ship" speed="6.23" length="15.31" width="6.99" shape="15190.54,34303.22 15191.25,34307.89 15190.19,34310.62 15187.37,34311.42 15182.78,34310.27"/>
    </edge>
    <edge id=":n34_6" function="internal">
        <lane id=":n34_6_0" index="0" allow="ship" speed="8.00" length="187.93" width="6.99" shape="15215.00,34495.42 15182.78,34310.27"/>
    </edge>
    <edge id=":n34_7" function="internal">
        <lane id=":n34_7_0" index="0" allow="ship" speed="8.00" length="136.06" width="6.99" shape="15215.00,34495.42 15350.03,34478.66"/>
    </edge>
    <edge id=":n34_8" function="internal">
        <lane id=":n34_8_0" index="0" allow="ship" speed="8.00" length="44.78" width="20.44" shape="15215.00,34495.42 15225.68,34486.65 15234.13,34485.21 15240.35,34491.11 15244.34,34504.34"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="21334.68,16269.45 21362.80,16288.20 21372.18,16306.95 21362.80,16325.70 21334.68,16344.45"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="513.29" width="50.00" shape="16848.01,18086.45 16434.21,17782.74"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="623.61" width="50.00" shape="16848.01,18086.45 16992.49,17479.81"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16848.01,18086.45 16857.47,18053.99 16872.54,18039.43 16893.24,18042.75 16919.56,18063.96"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="545.85" width="50.00" shape="17045.52,17532.84 16919.56,18063.96"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="660.43" width="50.00" shape="17045.52,17532.84 16949.22,17573.38 16740.42,17659.12 16531.34,17744.19 16434.21,17782.74"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17045.52,17532.84 17012.38,17539.47 16992.49,17532.84 16985.86,17512.95 16992.49,17479.81"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="603.03" width="50.00" shape="16434.21,17707.74 16523.06,17672.63 16713.90,17595.10 16904.47,17516.91 16992.49,17479.81"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="602.04" width="50.00" shape="16434.21,17707.74 16919.56,18063.96"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16434.21,17707.74 16462.34,17726.49 16471.71,17745.24 16462.34,17763.99 16434.21,17782.74"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="1.92" width="50.00" shape="21070.14,27601.79 21068.73,27600.49"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="7.68" width="50.00" shape="21117.54,27543.54 21123.18,27548.76"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="588.93" width="50.00" shape="14182.19,35466.90 14135.30,35547.66 14035.53,35722.27 13936.23,35897.14 13890.79,35978.67"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="449.64" width="50.00" shape="14182.19,35466.90 13736.26,35409.24"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="44.78" width="20.44" shape="14182.19,35466.90 14168.64,35469.61 14160.51,35466.90 14157.80,35458.77 14160.51,35445.21"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="360.41" width="20.44" shape="13805.83,35381.21 14160.51,35445.21"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="603.48" width="50.00" shape="13805.83,35381.21 13820.03,35475.83 13849.38,35679.84 13878.19,35883.90 13890.79,35978.67"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13805.83,35381.21 13798.95,35414.30 13785.06,35430.01 13764.17,35428.32 13736.26,35409.24"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="560.61" width="50.00" shape="13817.24,35963.96 13805.27,35875.87 13777.82,35686.50 13749.84,35497.18 13736.26,35409.24"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="622.04" width="20.44" shape="13817.24,35963.96 13870.79,35881.34 13987.92,35704.08 14105.52,35527.07 14160.51,35445.21"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13817.24,35963.96 13841.15,35940.06 13861.37,35934.55 13877.92,35947.42 13890.79,35978.67"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="38354.48,21303.48 38382.60,21322.23 38391.98,21340.98 38382.60,21359.73 38354.48,21378.48"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="470.78" width="50.00" shape="27744.76,29002.67 27676.89,28971.02 27530.63,28904.84 27384.09,28839.32 27315.39,28809.66"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="461.03" width="50.00" shape="27744.76,29002.67 27744.76,28541.64"/>
    </edge>
    <edge id=":n9_2" function="internal">
        <lane id=":n9_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="27744.76,29002.67 27738.13,28969.53 27744.76,28949.64 27764.65,28943.01 27797.80,28949.64"/>
    </edge>
    <edge id=":n9_3" function="internal">
        <lane id=":n9_3_0" index="0" allow="ship" speed="8.00" length="354.97" width="50.00" shape="27797.80,28594.67 27797.80,28949.64"/>
    </edge>
    <edge id=":n9_4" function="internal">
        <lane id=":n9_4_0" index="0" allow="ship" speed="8.00" length="528.16" width="50.00" shape="27797.80,28594.67 27721.63,28629.76 27557.14,28703.49 27392.38,28776.56 27315.39,28809.66"/>
    </edge>
    <edge id=":n9_5" function="internal">
        <lane id=":n9_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="27797.80,28594.67 27764.65,28601.30 27744.76,28594.67 27738.13,28574.78 27744.76,28541.64"/>
    </edge>
    <edge id=":n9_6" function="internal">
        <lane id=":n9_6_0" index="0" allow="ship" speed="8.00" length="470.78" width="50.00" shape="27315.39,28734.66 27384.09,28704.99 27530.63,28639.47 27676.89,28573.29 27744.76,28541.64"/>
    </edge>
    <edge id=":n9_7" function="internal">
        <lane id=":n9_7_0" index="0" allow="ship" speed="8.00" length="528.16" width="50.00" shape="27315.39,28734.66 27392.38,28767.75 27557.14,28840.82 27721.63,28914.56 27797.80,28949.64"/>
    </edge>
    <edge id=":n9_8" function="internal">
        <lane id=":n9_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="27315.39,28734.66 27343.52,28753.41 27352.89,28772.16 27343.52,28790.91 27315.39,28809.66"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" shape="11254.13,17745.24 11254.13,14497.13 11255.29,14466.28 11258.81,14435.36 11264.64,14404.80 11272.76,14374.77 11283.12,14345.43 11295.66,14316.96 11310.20,14289.72 19645.87,0.00">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="19659.40" width="50.00" shape="11229.13,17382.74 11229.13,14496.66 11230.35,14464.39 11234.07,14431.60 11240.26,14399.19 11248.87,14367.33 11259.86,14336.22 11273.16,14306.02 11288.37,14277.53 19624.28,-12.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="657.9"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" shape="7422.34,19671.81 2867.75,15117.21">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="6096.12" width="50.00" shape="7160.68,19445.50 2850.07,15134.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="842.3"/>
    </edge>
    <edge id="-e10" from="n11" to="n9" priority="1" shape="28037.87,29260.43 27558.44,28780.99">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="389.52" width="50.00" shape="28020.19,29278.10 27744.76,29002.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="695.3"/>
    </edge>
    <edge id="-e11" from="n7" to="n34" priority="1" shape="13899.88,35720.29 15013.78,34606.39 15030.69,34590.77 15048.84,34576.45 15068.07,34563.61 15088.24,34552.31 15109.24,34542.63 15130.93,34534.63 15153.19,34528.35 15175.87,34523.84 15198.83,34521.12 15218.10,34520.36 15258.01,34389.12">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="1439.84" width="20.44" shape="14160.51,35445.21 15006.70,34599.03 15024.04,34582.99 15042.83,34568.18 15062.73,34554.89 15083.60,34543.20 15105.33,34533.18 15127.77,34524.90 15150.80,34518.40 15174.27,34513.74 15198.03,34510.92 15210.44,34510.44 15215.00,34495.42"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="-e12" from="n12" to="n10" priority="1" shape="16052.10,35253.31 15812.38,35013.60">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="162.43" width="50.00" shape="15989.42,35225.99 15874.57,35111.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="-e13" from="n13" to="n12" priority="1" shape="16540.37,35246.33 16060.94,35246.33">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="287.33" width="7.43" shape="16540.37,35250.05 16253.04,35250.05"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="-e14" from="n14" to="n7" priority="1" shape="13651.53,36920.03 13891.24,35721.45">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="857.75" width="50.00" shape="13649.02,36805.06 13817.24,35963.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1775.3"/>
    </edge>
    <edge id="-e15" from="n15" to="n14" priority="1" shape="10298.93,39071.08 11445.15,37924.86 11467.17,37904.40 11490.81,37885.47 11515.77,37868.33 11541.93,37853.06 11568.93,37839.85 13658.71,36911.06">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="3566.08" width="50.00" shape="10511.69,38822.97 11427.80,37906.86 11450.82,37885.46 11475.90,37865.38 11502.38,37847.20 11530.12,37831.00 11558.35,37817.19 13487.66,36959.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1389.4"/>
    </edge>
    <edge id="-e16" from="n16" to="n14" priority="1" shape="13651.28,37162.20 13651.28,36922.48">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="25.02" width="50.00" shape="13626.28,37123.57 13626.28,37098.56"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="-e17" from="n17" to="n16" priority="1" shape="14617.05,37652.81 13658.19,37173.38">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="1033.41" width="50.00" shape="14605.87,37675.17 13681.56,37213.01"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="-e18" from="n19" to="n18" priority="1" shape="239.72,37406.83 0.00,37406.83">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="229.54" width="19.66" shape="229.54,37416.66 0.00,37416.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e19" from="n20" to="n19" priority="1" shape="475.95,37645.11 236.24,37405.39">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="192.14" width="19.66" shape="372.35,37555.40 236.49,37419.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e2" from="n5" to="n4" priority="1" shape="16771.24,17736.41 18092.55,16415.10 18116.16,16393.28 18141.59,16373.22 18168.53,16355.23 18196.79,16339.40 18226.20,16325.84 18256.59,16314.63 18287.76,16305.84 18319.53,16299.52 18351.70,16295.71 18383.82,16294.45 21334.68,16294.45">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="4824.64" width="50.00" shape="16992.49,17479.81 18075.22,16397.07 18099.91,16374.25 18126.89,16352.98 18155.45,16333.90 18185.43,16317.11 18216.63,16302.73 18248.86,16290.84 18281.92,16281.51 18315.62,16274.81 18349.73,16270.77 18383.33,16269.45 21334.68,16269.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="510.9"/>
    </edge>
    <edge id="-e20" from="n15" to="n20" priority="1" shape="10307.77,39086.36 4387.30,39086.36 4358.27,39085.32 4329.29,39082.18 4300.60,39076.98 4272.35,39069.73 4244.81,39060.52 477.17,37647.65">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="9630.38" width="25.74" shape="9945.27,39099.23 4387.07,39099.23 4357.35,39098.16 4327.44,39094.93 4297.84,39089.56 4268.71,39082.09 4240.51,39072.65 567.79,37695.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="103.0"/>
    </edge>
    <edge id="-e21" from="n21" to="n15" priority="1" shape="13654.94,44122.79 10415.91,40883.75 10394.09,40860.15 10374.04,40834.71 10356.04,40807.78 10340.22,40779.52 10326.66,40750.11 10315.45,40719.72 10306.65,40688.54 10300.33,40656.78 10296.53,40624.61 10295.27,40592.49 10295.27,39079.92">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="5764.33" width="50.00" shape="13396.99,43900.19 10397.89,40901.08 10375.07,40876.40 10353.80,40849.42 10334.71,40820.85 10317.92,40790.88 10303.54,40759.68 10291.65,40727.45 10282.33,40694.38 10275.62,40660.69 10271.59,40626.57 10270.27,40592.98 10270.27,39412.10"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1100.6"/>
    </edge>
    <edge id="-e22" from="n23" to="n22" priority="1" shape="26367.21,52982.88 27301.98,50412.26 27310.57,50385.81 27317.29,50358.85 27322.11,50331.48 27325.01,50303.85 27325.98,50276.05 27325.98,49416.14 27324.98,49387.87 27321.97,49359.74 27114.56,47907.86 27111.19,47874.22 27110.67,47840.38 27113.00,47806.62 27118.16,47773.17 27126.12,47740.27 27136.82,47708.17 27150.19,47677.08 27166.13,47647.22 27184.53,47618.81 27205.25,47592.05 27228.13,47567.16 28007.69,46787.59 28025.83,46768.21 28042.61,46747.69 28058.00,46726.09 28071.92,46703.50 28951.48,45164.28 28967.28,45133.62 28980.36,45101.74 28990.64,45068.84 28998.04,45035.18 29002.50,45001.01 29003.99,44966.55 29003.99,44759.09 29002.76,44727.80 28999.08,44696.74 28992.98,44666.06 28984.49,44635.95 28973.66,44606.60 28960.56,44578.19 28945.28,44550.89 28927.90,44524.88 28908.53,44500.31 28887.27,44477.32 28884.57,44474.62 28875.02,44464.24 28866.33,44453.08 28858.60,44441.24 28851.87,44428.81 28846.19,44415.86 28841.59,44402.48 28838.12,44388.77 28835.80,44374.83 28834.63,44360.73 28834.63,44346.59 28835.80,44332.50 28838.12,44318.55 28841.59,44304.84 28846.19,44291.47 28851.87,44278.52 28858.60,44266.08 28866.33,44254.25 28875.02,44243.09 28884.57,44232.71 28937.66,44179.62 28958.59,44157.01 28977.69,44132.87 28994.87,44107.33 29010.03,44080.54 29023.07,44052.67 29033.94,44023.83 29222.69,43457.57 29227.13,43442.22 29230.32,43426.58 29232.24,43410.74 29232.88,43394.80 29232.24,43378.86 29230.32,43363.02 29227.13,43347.38 29222.69,43332.03 29004.07,42676.16">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="10916.96" width="6.34" shape="26489.75,52636.63 27298.98,50411.23 27307.52,50384.93 27314.18,50358.19 27318.97,50331.04 27321.85,50303.63 27322.81,50276.00 27322.81,49416.20 27321.81,49388.10 27318.82,49360.13 27111.41,47908.24 27108.02,47874.40 27107.50,47840.29 27109.84,47806.26 27115.05,47772.55 27123.07,47739.40 27133.86,47707.04 27147.33,47675.70 27163.40,47645.61 27181.94,47616.98 27202.82,47590.01 27225.84,47564.97 28005.41,46785.39 28023.44,46766.12 28040.09,46745.76 28055.35,46724.34 28069.20,46701.88 28948.69,45162.77 28964.40,45132.29 28977.38,45100.66 28987.57,45068.03 28994.91,45034.64 28999.33,45000.74 29000.82,44966.48 29000.82,44759.16 28999.60,44728.05 28995.95,44697.23 28989.89,44666.80 28981.47,44636.93 28970.73,44607.81 28957.74,44579.63 28942.57,44552.55 28925.33,44526.75 28906.12,44502.38 28884.99,44479.52 28882.28,44476.81 28872.59,44466.29 28863.75,44454.92 28855.87,44442.87 28849.02,44430.20 28843.23,44417.01 28838.55,44403.39 28835.02,44389.42 28832.65,44375.22 28831.46,44360.86 28831.46,44346.46 28832.65,44332.11 28835.02,44317.90 28838.55,44303.94 28843.23,44290.32 28849.02,44277.13 28855.87,44264.46 28863.75,44252.40 28872.59,44241.04 28882.28,44230.51 28935.38,44177.42 28956.18,44154.94 28975.13,44131.00 28992.17,44105.66 29007.21,44079.09 29020.15,44051.43 29030.95,44022.77 29219.66,43456.63 29224.05,43441.46 29227.19,43426.07 29229.08,43410.49 29229.71,43394.80 29229.08,43379.11 29227.19,43363.53 29224.05,43348.14 29219.66,43332.97 29001.06,42677.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="-e23" from="n24" to="n21" priority="1" shape="14862.36,44121.50 13663.78,44121.50">
        <lane id="-e23_0" index="0" allow="ship" speed="8.00" length="810.39" width="30.21" shape="14826.95,44136.60 14016.55,44136.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="-e24" from="n25" to="n21" priority="1" shape="10774.70,53462.85 10774.70,52094.81 10775.69,52066.28 10778.70,52037.67 10783.69,52009.33 10790.64,51981.42 10799.46,51954.26 13652.04,44109.68">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="9216.63" width="50.00" shape="10749.70,53151.97 10749.70,52094.37 10750.74,52064.53 10753.92,52034.19 10759.22,52004.14 10766.59,51974.53 10775.81,51946.13 13512.41,44420.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1452.4"/>
    </edge>
    <edge id="-e25" from="n26" to="n24" priority="1" shape="15097.78,44357.96 14858.06,44118.24">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="170.46" width="24.31" shape="15007.63,44285.00 14887.10,44164.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="97.2"/>
    </edge>
    <edge id="-e26" from="n26" to="n27" priority="1" shape="15099.95,44351.54 15339.66,44111.82">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="176.21" width="12.03" shape="15210.81,44232.17 15335.41,44107.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="-e27" from="n23" to="n26" priority="1" shape="26368.70,52995.92 25552.36,52995.92 25517.31,52994.42 25482.25,52989.88 25447.71,52982.37 25413.95,52971.92 25381.19,52958.62 25349.70,52942.57 25319.70,52923.88 25291.62,52902.85 22822.20,50882.41 22799.56,50865.22 22775.92,50849.85 22751.22,50836.24 22725.59,50824.45 22698.97,50814.49 22125.37,50623.29 22095.21,50611.90 22065.80,50598.06 22037.58,50581.94 22010.72,50563.66 21985.56,50543.47 16542.52,45810.39 16521.83,45791.09 15093.24,44362.50">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="14034.60" width="50.00" shape="26039.96,53020.92 25551.82,53020.92 25515.17,53019.35 25477.99,53014.54 25441.35,53006.57 25405.53,52995.49 25370.80,52981.38 25337.39,52964.35 25305.57,52944.53 25276.21,52922.53 22806.72,50902.05 22785.17,50885.68 22763.05,50871.30 22739.95,50858.57 22715.98,50847.55 22690.63,50838.06 22117.00,50646.85 22085.45,50634.93 22054.26,50620.26 22024.33,50603.17 21995.84,50583.77 21969.53,50562.66 16525.79,45828.97 16504.46,45809.08 15157.11,44461.73"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="401.2"/>
    </edge>
    <edge id="-e28" from="n28" to="n23" priority="1" shape="27554.95,57296.24 27789.18,55890.86 27793.16,55858.86 27794.50,55826.64 27794.50,54809.64 27793.29,54778.92 27789.69,54748.63 27783.73,54718.72 27775.43,54689.37 27764.84,54660.76 27752.04,54633.07 27737.11,54606.48 27720.12,54581.14 27701.05,54557.03 26359.21,52991.55">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="4492.52" width="50.00" shape="27530.29,57292.13 27764.44,55887.26 27768.23,55856.80 27769.50,55826.13 27769.50,54810.14 27768.34,54780.89 27764.98,54752.55 27759.40,54724.57 27751.64,54697.12 27741.74,54670.36 27729.77,54644.46 27715.79,54619.58 27699.91,54595.88 27681.75,54572.93 26554.18,53257.43"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="613.3"/>
    </edge>
    <edge id="-e29" from="n29" to="n25" priority="1" shape="5270.32,56336.02 5632.53,55973.81 5653.65,55950.96 5672.86,55926.59 5690.10,55900.79 5705.26,55873.72 5718.25,55845.54 5728.99,55816.43 5737.41,55786.57 5743.47,55756.14 5747.11,55725.32 5748.34,55694.22 5748.34,55306.45 5749.58,55274.78 5753.32,55243.21 5759.52,55212.04 5768.15,55181.44 5779.15,55151.62 5792.46,55122.75 5807.99,55095.02 5825.65,55068.59 5845.33,55043.62 5866.84,55020.35 6386.60,54500.59 6410.62,54478.44 6436.43,54458.25 6463.78,54440.21 6492.51,54424.44 6522.41,54411.05 6553.30,54400.12 6584.88,54391.74 10786.15,53458.13">
        <lane id="-e29_0" index="0" allow="ship" speed="8.00" length="6423.64" width="19.34" shape="5263.48,56329.18 5625.56,55967.11 5646.29,55944.67 5665.03,55920.90 5681.85,55895.73 5696.64,55869.33 5709.31,55841.84 5719.79,55813.44 5728.00,55784.31 5733.91,55754.62 5737.47,55724.56 5738.67,55694.04 5738.67,55306.26 5739.93,55274.02 5743.76,55241.70 5750.11,55209.78 5758.94,55178.45 5770.21,55147.92 5783.83,55118.36 5799.74,55089.96 5817.82,55062.90 5837.97,55037.34 5859.87,55013.65 6379.90,54493.61 6404.35,54471.07 6430.78,54450.39 6458.78,54431.92 6488.20,54415.78 6518.82,54402.06 6550.44,54390.87 6582.59,54382.35 10415.06,53530.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="-e3" from="n3" to="n1" priority="1" shape="7425.59,19651.79 11261.04,17734.06">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="3591.88" width="50.00" shape="7734.31,19469.48 10946.98,17863.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="4.50"/>
        <param key="water_width_m" value="4423.6"/>
    </edge>
    <edge id="-e30" from="n30" to="n25" priority="1" shape="9579.78,56810.03 10210.38,56179.43 10233.21,56154.53 10253.64,56127.97 10271.70,56099.74 10287.25,56070.06 10300.18,56039.14 10310.39,56007.23 10317.87,55974.28 10774.90,53460.61">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="2957.54" width="50.00" shape="9814.23,56540.22 10192.32,56162.13 10214.06,56138.43 10233.17,56113.58 10250.06,56087.18 10264.61,56059.41 10276.70,56030.50 10286.25,56000.64 10293.37,55969.28 10687.24,53803.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1334.0"/>
    </edge>
    <edge id="-e31" from="n30" to="n31" priority="1" shape="9588.62,56831.37 8150.33,56831.37">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="1108.68" width="50.00" shape="9259.00,56856.37 8150.33,56856.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e32" from="n32" to="n30" priority="1" shape="17491.23,65937.66 16082.11,64763.40 16062.70,64746.15 16044.28,64727.56 16027.21,64708.00 9578.94,56826.78">
        <lane id="-e32_0" index="0" allow="ship" speed="8.00" length="11743.56" width="50.00" shape="17475.22,65956.86 16065.80,64782.35 16045.50,64764.31 16025.97,64744.60 16008.11,64724.13 9785.38,57118.58"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_horclr_m" value="210.30"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="water_width_m" value="645.1"/>
    </edge>
    <edge id="-e33" from="n33" to="n6" priority="1" shape="20583.01,27118.30 21103.10,27564.09">
        <lane id="-e33_0" index="0" allow="ship" speed="8.00" length="454.30" width="50.00" shape="20772.61,27247.89 21117.54,27543.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="-e34" from="n34" to="n10" priority="1" shape="15264.20,34389.43 15822.51,35003.58">
        <lane id="-e34_0" index="0" allow="ship" speed="8.00" length="593.30" width="6.99" shape="15350.03,34478.66 15749.13,34917.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="-e4" from="n5" to="n1" priority="1" shape="16780.08,17757.74 11266.63,17757.74">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="4805.08" width="50.00" shape="16434.21,17782.74 11629.13,17782.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="-e5" from="n33" to="n5" priority="1" shape="20566.74,27137.28 19495.58,26219.14 19471.69,26196.95 19449.47,26172.75 19429.25,26146.86 19411.15,26119.43 19395.29,26090.66 19381.78,26060.72 19370.77,26030.02 16768.16,17748.99">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="9519.37" width="50.00" shape="20194.09,26850.79 19478.93,26237.80 19453.94,26214.59 19430.38,26188.92 19408.93,26161.46 19389.74,26132.37 19372.92,26101.85 19358.58,26070.09 19347.07,26038.00 16848.01,18086.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="-e6" from="n7" to="n3" priority="1" shape="13891.90,35728.58 7419.59,19667.64">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="16604.00" width="50.00" shape="13736.26,35409.24 7530.08,20008.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2697.9"/>
    </edge>
    <edge id="-e7" from="n9" to="n8" priority="1" shape="27558.44,28763.32 28682.10,27639.66 28708.20,27615.73 28736.48,27593.98 28766.54,27574.75 28798.14,27558.19 28831.06,27544.43 28864.79,27533.64 31321.03,26863.76 31350.79,26854.35 31379.48,26842.68 31407.15,26828.76 31433.61,26812.68 31458.91,26794.39 34692.89,24253.41 34714.62,24235.02 34734.78,24215.26 34753.46,24194.08 34770.54,24171.60 34786.06,24147.74 35441.97,23054.56 35460.32,23026.63 35481.04,23000.08 35503.69,22975.51 36601.03,21878.17 36624.24,21856.68 36649.23,21836.91 36675.67,21819.12 36703.41,21803.42 36732.27,21789.92 36761.87,21778.76 38049.47,21349.56 38081.09,21340.42 38113.60,21333.79 38146.53,21329.80 38179.42,21328.48 38354.48,21328.48">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="13271.98" width="50.00" shape="27744.76,28541.64 28664.80,27621.60 28692.10,27596.57 28722.10,27573.50 28753.98,27553.11 28787.50,27535.54 28822.42,27520.94 28857.69,27509.66 31313.97,26839.77 31342.30,26830.81 31369.14,26819.90 31395.02,26806.88 31419.78,26791.84 31443.86,26774.42 34677.09,24234.03 34697.77,24216.52 34716.63,24198.04 34734.10,24178.23 34750.08,24157.20 34764.86,24134.49 35420.79,23041.26 35439.99,23012.05 35461.97,22983.89 35485.65,22958.19 36583.69,21860.15 36607.97,21837.68 36634.47,21816.70 36662.52,21797.84 36691.94,21781.19 36722.55,21766.86 36753.50,21755.20 38042.04,21325.69 38075.11,21316.12 38109.59,21309.10 38144.52,21304.86 38178.92,21303.48 38354.48,21303.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="-e8" from="n34" to="n33" priority="1" shape="15261.61,34391.78 13585.24,32547.78 13563.74,32522.05 13544.45,32494.58 13527.51,32465.60 13513.05,32435.30 13501.17,32403.90 13491.96,32371.62 13485.47,32338.68 13481.75,32305.32 13480.83,32271.76 13482.72,32238.25 13487.40,32205.00 13494.83,32172.27 13504.97,32140.30 15295.31,27216.85 15307.36,27187.42 15321.70,27159.01 15338.26,27131.82 15356.91,27106.02 15377.55,27081.79 15400.04,27059.27 15424.25,27038.59 15449.98,27019.92 16713.30,26177.71 16740.04,26161.35 16768.00,26147.12 16796.99,26135.11 16826.83,26125.40 16857.30,26118.06 17837.10,25922.10 17871.36,25916.78 17905.99,25914.43 17940.69,25915.07 17975.20,25918.71 18009.28,25925.32 18042.65,25934.84 18075.08,25947.21 18106.25,25962.29 20575.62,27126.21">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="13534.03" width="6.99" shape="15182.78,34310.27 13582.61,32550.08 13560.97,32524.18 13541.50,32496.47 13524.42,32467.23 13509.83,32436.67 13497.85,32405.00 13488.55,32372.44 13482.01,32339.22 13478.26,32305.56 13477.33,32271.71 13479.24,32237.90 13483.96,32204.37 13491.46,32171.35 13501.66,32139.18 15292.05,27215.59 15304.17,27185.97 15318.65,27157.31 15335.35,27129.88 15354.16,27103.86 15374.98,27079.42 15397.67,27056.70 15422.08,27035.84 15447.99,27017.05 16711.42,26174.76 16738.33,26158.30 16766.54,26143.94 16795.78,26131.83 16825.88,26122.04 16856.55,26114.65 17836.49,25918.66 17870.97,25913.30 17905.90,25910.93 17940.90,25911.58 17975.72,25915.25 18010.09,25921.92 18043.76,25931.52 18076.47,25943.99 18107.75,25959.13 20155.65,26924.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="-e9" from="n9" to="n6" priority="1" shape="27567.28,28784.66 22376.14,28784.66 22359.71,28784.01 22343.14,28782.05 22326.77,28778.79 22310.71,28774.26 22295.06,28768.49 22279.91,28761.50 22265.35,28753.35 22251.47,28744.08 22238.37,28733.75 22226.30,28722.59 21086.12,27582.42">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="6735.32" width="50.00" shape="27315.39,28809.66 22375.65,28809.66 22357.75,28808.95 22339.22,28806.76 22320.93,28803.12 22302.98,28798.06 22285.48,28791.60 22268.55,28783.80 22252.27,28774.68 22236.77,28764.32 22222.12,28752.77 22208.97,28740.61 21070.14,27601.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="466.6"/>
    </edge>
    <edge id="df_east" from="df_east_a" to="df_east_b" priority="1" spreadType="center">
        <lane id="df_east_0" index="0" allow="ship" speed="1.00" length="2000.00" width="50.00" shape="10899.70,64900.20 12899.70,64900.20"/>
    </edge>
    <edge id="df_north" from="df_north_a" to="df_north_b" priority="1" spreadType="center">
        <lane id="df_north_0" index="0" allow="ship" speed="1.00" length="1700.00" width="50.00" shape="11199.70,65400.20 12899.70,65400.20"/>
    </edge>
    <edge id="df_southeast" from="df_southeast_a" to="df_southeast_b" priority="1" spreadType="center">
        <lane id="df_southeast_0" index="0" allow="ship" speed="1.00" length="1979.90" width="50.00" shape="10799.70,64700.20 12199.70,63300.20"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" shape="19667.47,12.60 11332.03,14301.91 11318.16,14327.90 11306.38,14354.65 11296.64,14382.21 11289.02,14410.42 11283.54,14439.12 11280.24,14468.16 11279.13,14497.60 11279.13,17745.24">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="19619.78" width="50.00" shape="19689.06,25.19 11353.86,14314.10 11340.66,14338.84 11329.64,14363.86 11320.53,14389.64 11313.40,14416.03 11308.27,14442.88 11305.19,14470.05 11304.13,14498.07 11304.13,17382.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="657.9"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" shape="2885.42,15099.53 7440.02,19654.13">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="6096.12" width="50.00" shape="2903.10,15081.86 7213.71,19392.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="842.3"/>
    </edge>
    <edge id="e10" from="n9" to="n11" priority="1" shape="27576.12,28763.32 28055.55,29242.75">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="389.52" width="50.00" shape="27797.80,28949.64 28073.23,29225.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="695.3"/>
    </edge>
    <edge id="e11" from="n34" to="n7" priority="1" shape="15267.79,34392.10 15225.77,34530.29 15199.63,34531.32 15177.47,34533.94 15155.58,34538.30 15134.10,34544.35 15113.16,34552.08 15092.89,34561.42 15073.41,34572.33 15054.86,34584.73 15037.33,34598.55 15020.87,34613.76 13907.11,35727.52">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="1460.56" width="20.44" shape="15244.34,34504.34 15233.43,34540.22 15200.43,34541.52 15179.07,34544.04 15157.96,34548.24 15137.26,34554.08 15117.07,34561.53 15097.53,34570.54 15078.76,34581.05 15060.87,34593.00 15043.97,34606.32 15027.95,34621.13 14182.19,35466.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="e12" from="n10" to="n12" priority="1" shape="15830.06,34995.92 16069.78,35235.64">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="162.43" width="50.00" shape="15927.60,35058.11 16042.46,35172.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="e13" from="n12" to="n13" priority="1" shape="16060.94,35242.62 16540.37,35242.62">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="287.33" width="7.43" shape="16253.04,35238.90 16540.37,35238.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="e14" from="n7" to="n14" priority="1" shape="13915.76,35726.36 13676.04,36924.93">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="857.75" width="50.00" shape="13890.79,35978.67 13722.57,36819.77"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1775.3"/>
    </edge>
    <edge id="e15" from="n14" to="n15" priority="1" shape="13668.86,36933.91 11579.50,37862.51 11553.74,37875.11 11529.17,37889.45 11505.72,37905.56 11483.51,37923.34 11462.50,37942.86 10316.60,39088.76">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="3538.53" width="50.00" shape="13518.12,37028.26 11590.07,37885.17 11565.55,37897.16 11542.56,37910.58 11520.63,37925.65 11499.86,37942.28 11479.86,37960.87 10564.72,38876.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1389.4"/>
    </edge>
    <edge id="e16" from="n14" to="n16" priority="1" shape="13676.28,36922.48 13676.28,37162.20">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="25.02" width="50.00" shape="13701.28,37098.56 13701.28,37123.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="e17" from="n16" to="n17" priority="1" shape="13669.37,37151.02 14628.23,37630.45">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="1033.41" width="50.00" shape="13715.10,37145.93 14639.41,37608.09"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="e18" from="n18" to="n19" priority="1" shape="0.00,37397.00 239.72,37397.00">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="229.54" width="19.66" shape="-0.00,37387.17 229.54,37387.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e19" from="n19" to="n20" priority="1" shape="243.19,37398.44 482.91,37638.15">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="192.14" width="19.66" shape="257.34,37398.68 393.21,37534.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e2" from="n4" to="n5" priority="1" shape="21334.68,16319.45 18384.31,16319.45 18353.66,16320.66 18323.45,16324.23 18293.60,16330.17 18264.32,16338.43 18235.78,16348.96 18208.15,16361.69 18181.60,16376.56 18156.30,16393.46 18132.41,16412.30 18109.88,16433.12 16788.92,17754.08">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="4765.71" width="50.00" shape="21334.68,16344.45 18384.80,16344.45 18355.62,16345.60 18327.36,16348.94 18299.44,16354.50 18272.05,16362.22 18245.35,16372.07 18219.50,16383.99 18194.67,16397.89 18171.01,16413.71 18148.66,16431.33 18127.22,16451.15 17045.52,17532.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="510.9"/>
    </edge>
    <edge id="e20" from="n20" to="n15" priority="1" shape="481.69,37635.60 4249.11,39048.39 4276.00,39057.38 4303.35,39064.40 4331.13,39069.44 4359.20,39072.47 4387.53,39073.49 10307.77,39073.49">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="9616.52" width="25.74" shape="581.35,37659.23 4253.42,39036.26 4279.64,39045.03 4306.10,39051.82 4332.97,39056.69 4360.12,39059.62 4387.76,39060.62 9945.27,39060.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="103.0"/>
    </edge>
    <edge id="e21" from="n15" to="n21" priority="1" shape="10320.27,39079.92 10320.27,40592.00 10321.47,40622.65 10325.05,40652.86 10330.98,40682.70 10339.24,40711.99 10349.77,40740.53 10362.51,40768.16 10377.38,40794.71 10394.28,40820.01 10413.12,40843.90 10433.94,40866.42 13672.62,44105.11">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="5705.39" width="50.00" shape="10345.27,39412.10 10345.27,40591.51 10346.41,40620.68 10349.76,40648.95 10355.31,40676.86 10363.04,40704.25 10372.89,40730.96 10384.80,40756.80 10398.71,40781.64 10414.52,40805.30 10432.14,40827.65 10451.96,40849.09 13450.02,43847.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1100.6"/>
    </edge>
    <edge id="e22" from="n22" to="n23" priority="1" shape="29007.08,42675.15 29225.72,43331.08 29230.22,43346.63 29233.45,43362.51 29235.41,43378.60 29236.06,43394.80 29235.41,43411.00 29233.45,43427.09 29230.22,43442.98 29225.72,43458.52 29036.93,44024.90 29026.00,44053.90 29012.85,44082.00 28997.57,44109.00 28980.25,44134.74 28961.00,44159.07 28939.95,44181.82 28886.86,44234.90 28877.44,44245.14 28868.91,44256.09 28861.32,44267.71 28854.72,44279.91 28849.14,44292.62 28844.64,44305.75 28841.23,44319.20 28838.95,44332.89 28837.80,44346.72 28837.80,44360.60 28838.95,44374.43 28841.23,44388.12 28844.64,44401.58 28849.14,44414.70 28854.72,44427.41 28861.32,44439.62 28868.91,44451.24 28877.44,44462.19 28886.86,44472.42 28889.56,44475.12 28910.94,44498.25 28930.46,44523.02 28947.98,44549.23 28963.39,44576.75 28976.59,44605.38 28987.51,44634.97 28996.06,44665.31 29002.22,44696.24 29005.92,44727.56 29007.16,44759.03 29007.16,44966.62 29005.66,45001.29 29001.16,45035.73 28993.71,45069.66 28983.35,45102.81 28970.16,45134.95 28954.26,45165.80 28074.65,46705.12 28060.64,46727.85 28045.13,46749.61 28028.21,46770.30 28009.97,46789.80 27230.42,47569.36 27207.67,47594.10 27187.11,47620.65 27168.86,47648.83 27153.05,47678.45 27139.79,47709.30 27129.17,47741.15 27121.27,47773.78 27116.15,47806.97 27113.84,47840.46 27114.36,47874.04 27117.71,47907.48 27325.12,49359.35 27328.14,49387.65 27329.15,49416.09 27329.15,50276.11 27328.17,50304.07 27325.25,50331.92 27320.39,50359.50 27313.62,50386.68 27304.98,50413.29 26370.19,52983.96">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="10923.34" width="6.34" shape="29010.08,42674.15 29228.75,43330.14 29233.30,43345.87 29236.59,43362.00 29238.57,43378.35 29239.23,43394.80 29238.57,43411.25 29236.59,43427.60 29233.30,43443.73 29228.75,43459.46 29039.92,44025.96 29028.92,44055.13 29015.67,44083.45 29000.27,44110.67 28982.81,44136.61 28963.41,44161.13 28942.23,44184.01 28889.15,44237.10 28879.86,44247.19 28871.50,44257.93 28864.05,44269.33 28857.57,44281.31 28852.10,44293.78 28847.68,44306.65 28844.33,44319.85 28842.09,44333.28 28840.97,44346.85 28840.97,44360.47 28842.09,44374.04 28844.33,44387.47 28847.68,44400.67 28852.10,44413.55 28857.57,44426.02 28864.05,44437.99 28871.50,44449.39 28879.86,44460.14 28889.15,44470.23 28891.84,44472.92 28913.35,44496.19 28933.03,44521.15 28950.69,44547.58 28966.22,44575.31 28979.52,44604.17 28990.52,44633.99 28999.15,44664.57 29005.35,44695.74 29009.08,44727.31 29010.33,44758.97 29010.33,44966.69 29008.82,45001.56 29004.29,45036.28 28996.77,45070.47 28986.33,45103.89 28973.04,45136.28 28957.05,45167.31 28077.38,46706.74 28063.28,46729.60 28047.65,46751.54 28030.60,46772.39 28012.25,46792.00 27232.70,47571.55 27210.10,47596.15 27189.70,47622.48 27171.60,47650.44 27155.91,47679.83 27142.76,47710.43 27132.22,47742.03 27124.39,47774.40 27119.31,47807.32 27117.01,47840.55 27117.53,47873.85 27120.86,47907.10 27328.26,49358.96 27331.31,49387.42 27332.32,49416.03 27332.32,50276.16 27331.34,50304.29 27328.39,50332.36 27323.49,50360.16 27316.67,50387.55 27307.98,50414.32 26498.69,52639.88"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="e23" from="n21" to="n24" priority="1" shape="13663.78,44106.39 14862.36,44106.39">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="810.39" width="30.21" shape="14016.55,44091.29 14826.95,44091.29"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="e24" from="n21" to="n25" priority="1" shape="13675.53,44118.22 10823.10,51962.40 10814.69,51988.31 10808.16,52014.53 10803.47,52041.14 10800.65,52068.02 10799.70,52095.25 10799.70,53462.85">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="9190.46" width="50.00" shape="13582.90,44446.11 10846.75,51970.53 10838.74,51995.20 10832.63,52019.73 10828.24,52044.62 10825.60,52069.76 10824.70,52095.68 10824.70,53151.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1452.4"/>
    </edge>
    <edge id="e25" from="n24" to="n26" priority="1" shape="14866.66,44109.65 15106.37,44349.36">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="170.46" width="24.31" shape="14912.88,44138.68 15033.41,44259.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="97.2"/>
    </edge>
    <edge id="e26" from="n27" to="n26" priority="1" shape="15343.92,44116.07 15104.20,44355.79">
        <lane id="e26_0" index="0" allow="ship" speed="8.00" length="176.21" width="12.03" shape="15348.17,44120.33 15223.57,44244.92"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="e27" from="n26" to="n23" priority="1" shape="15110.91,44344.82 16539.20,45773.11 16559.25,45791.81 22001.60,50524.29 22025.60,50543.55 22050.83,50560.72 22077.34,50575.86 22104.96,50588.86 22133.75,50599.73 22707.31,50790.92 22735.21,50801.36 22762.49,50813.90 22788.78,50828.39 22813.95,50844.76 22837.68,50862.77 25307.04,52883.16 25333.83,52903.22 25362.01,52920.78 25391.59,52935.86 25422.36,52948.35 25454.08,52958.17 25486.52,52965.23 25519.45,52969.49 25552.89,52970.92 26368.70,52970.92">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="13975.66" width="50.00" shape="15210.15,44408.70 16556.57,45755.12 16575.98,45773.23 22017.63,50505.10 22040.48,50523.43 22064.08,50539.50 22088.88,50553.66 22114.72,50565.82 22142.12,50576.17 22715.64,50767.34 22744.83,50778.27 22773.76,50791.57 22801.65,50806.94 22828.34,50824.30 22853.16,50843.14 25322.46,52863.47 25347.96,52882.57 25374.32,52899.00 25401.99,52913.10 25430.77,52924.79 25460.44,52933.97 25490.79,52940.57 25521.60,52944.55 25553.43,52945.92 26039.96,52945.92"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="401.2"/>
    </edge>
    <edge id="e28" from="n23" to="n28" priority="1" shape="26378.19,52975.28 27720.35,54541.13 27740.34,54566.41 27758.42,54593.38 27774.32,54621.69 27787.95,54651.16 27799.22,54681.62 27808.05,54712.86 27814.40,54744.71 27818.23,54776.95 27819.50,54809.15 27819.50,55827.16 27818.10,55860.92 27813.93,55894.46 27579.61,57300.35">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="4558.08" width="50.00" shape="26611.12,53208.62 27739.65,54525.24 27760.56,54551.67 27779.74,54580.28 27796.60,54610.30 27811.06,54641.57 27823.00,54673.87 27832.38,54707.01 27839.11,54740.78 27843.17,54774.98 27844.50,54808.66 27844.50,55827.67 27843.04,55862.99 27838.67,55898.06 27604.27,57304.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="613.3"/>
    </edge>
    <edge id="e29" from="n25" to="n29" priority="1" shape="10788.25,53467.57 6587.17,54401.14 6556.16,54409.37 6526.01,54420.03 6496.82,54433.11 6468.78,54448.50 6442.08,54466.11 6416.89,54485.82 6393.30,54507.57 5873.82,55027.05 5852.69,55049.91 5833.48,55074.27 5816.24,55100.07 5801.08,55127.15 5788.09,55155.32 5777.35,55184.43 5768.93,55214.30 5762.88,55244.73 5759.23,55275.54 5758.01,55306.64 5758.01,55694.41 5756.76,55726.08 5753.03,55757.65 5746.83,55788.83 5738.20,55819.42 5727.19,55849.25 5713.89,55878.11 5698.35,55905.85 5680.69,55932.28 5661.01,55957.24 5639.50,55980.52 5277.16,56342.86">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="6407.19" width="19.34" shape="10421.35,53559.01 6589.46,54410.54 6559.02,54418.61 6529.60,54429.02 6501.13,54441.77 6473.78,54456.79 6447.73,54473.96 6423.16,54493.19 6400.00,54514.54 5880.79,55033.76 5860.05,55056.19 5841.31,55079.96 5824.49,55105.13 5809.70,55131.54 5797.03,55159.03 5786.56,55187.42 5778.34,55216.56 5772.43,55246.24 5768.88,55276.30 5767.68,55306.83 5767.68,55694.60 5766.41,55726.84 5762.59,55759.16 5756.24,55791.09 5747.40,55822.41 5736.14,55852.95 5722.51,55882.51 5706.61,55910.90 5688.52,55937.97 5668.37,55963.53 5646.47,55987.22 5284.00,56349.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="e3" from="n1" to="n3" priority="1" shape="11272.22,17756.42 7436.77,19674.15">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="3591.88" width="50.00" shape="10980.52,17930.22 7767.85,19536.56"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="4.50"/>
        <param key="water_width_m" value="4423.6"/>
    </edge>
    <edge id="e30" from="n25" to="n30" priority="1" shape="10799.50,53465.09 10342.37,55979.29 10334.53,56013.81 10323.66,56047.79 10309.90,56080.70 10293.34,56112.30 10274.12,56142.35 10252.37,56170.63 10228.44,56196.72 9597.46,56827.71">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="3002.98" width="50.00" shape="10761.03,53816.42 10366.87,55984.29 10358.68,56020.40 10347.15,56056.44 10332.55,56091.35 10314.99,56124.86 10294.60,56156.74 10271.53,56186.73 10246.50,56214.02 9867.26,56593.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1334.0"/>
    </edge>
    <edge id="e31" from="n31" to="n30" priority="1" shape="8150.33,56806.37 9588.62,56806.37">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="1108.68" width="50.00" shape="8150.33,56781.37 9259.00,56781.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e32" from="n30" to="n32" priority="1" shape="9598.29,56810.95 16046.31,64691.86 16062.60,64710.53 16079.90,64727.99 16098.42,64744.45 17507.23,65918.45">
        <lane id="e32_0" index="0" allow="ship" speed="8.00" length="11729.28" width="50.00" shape="9843.43,57071.08 16065.41,64675.72 16080.91,64693.49 16097.10,64709.83 16114.73,64725.49 17523.24,65899.25"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_horclr_m" value="210.30"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="water_width_m" value="645.1"/>
    </edge>
    <edge id="e33" from="n6" to="n33" priority="1" shape="21086.83,27583.07 20566.74,27137.28 20570.39,27118.20">
        <lane id="e33_0" index="0" allow="ship" speed="8.00" length="731.04" width="50.00" shape="21068.73,27600.49 20539.45,27146.82 20545.84,27113.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="e34" from="n10" to="n34" priority="1" shape="15819.93,35005.93 15261.61,34391.78">
        <lane id="e34_0" index="0" allow="ship" speed="8.00" length="593.30" width="6.99" shape="15741.37,34924.71 15342.27,34485.71"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="e4" from="n1" to="n5" priority="1" shape="11266.63,17732.74 16780.08,17732.74">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="4805.08" width="50.00" shape="11629.13,17707.74 16434.21,17707.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="e5" from="n5" to="n33" priority="1" shape="16792.01,17741.50 19394.47,26022.05 19404.97,26051.34 19417.67,26079.47 19432.56,26106.50 19449.56,26132.25 19468.56,26156.58 19489.43,26179.31 19512.22,26200.48 20583.01,27118.30">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="9460.18" width="50.00" shape="16919.56,18063.96 19418.17,26014.08 19428.17,26041.96 19440.05,26068.27 19453.98,26093.56 19469.88,26117.65 19487.65,26140.40 19507.17,26161.67 19528.87,26181.83 20229.73,26782.56"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="e6" from="n3" to="n7" priority="1" shape="7442.77,19658.30 13915.09,35719.23">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="16604.00" width="50.00" shape="7599.65,19980.68 13805.83,35381.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2697.9"/>
    </edge>
    <edge id="e7" from="n8" to="n9" priority="1" shape="38354.48,21353.48 38179.92,21353.48 38148.54,21354.74 38117.60,21358.49 38087.07,21364.71 38056.90,21373.44 36770.23,21802.33 36741.99,21812.97 36714.88,21825.66 36688.83,21840.40 36663.99,21857.11 36640.51,21875.69 36618.37,21896.19 35521.73,22992.82 35500.12,23016.27 35480.65,23041.21 35463.14,23067.86 34807.26,24160.99 34791.00,24185.99 34772.81,24209.93 34752.93,24232.47 34731.46,24253.51 34708.70,24272.78 31473.97,26814.36 31447.45,26833.53 31419.28,26850.65 31389.83,26865.46 31359.28,26877.88 31328.09,26887.75 28871.89,27557.62 28839.71,27567.91 28808.79,27580.84 28779.10,27596.39 28750.86,27614.45 28724.29,27634.89 28699.39,27657.72 27576.12,28780.99">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="13213.04" width="50.00" shape="38354.48,21378.48 38180.43,21378.48 38150.55,21379.68 38121.61,21383.19 38093.05,21389.01 38064.32,21397.32 36778.60,21825.89 36751.71,21836.02 36726.35,21847.89 36701.98,21861.68 36678.74,21877.31 36656.79,21894.69 36635.70,21914.21 35539.77,23010.14 35519.20,23032.46 35500.99,23055.79 35484.32,23081.16 34828.47,24174.25 34811.45,24200.39 34792.17,24225.78 34771.08,24249.69 34748.31,24272.00 34724.50,24292.16 31489.02,26834.32 31461.29,26854.37 31431.41,26872.53 31400.17,26888.25 31367.77,26901.42 31335.15,26911.73 28878.99,27581.59 28848.35,27591.39 28819.43,27603.49 28791.66,27618.03 28765.25,27634.93 28740.39,27654.04 28716.69,27675.78 27797.80,28594.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="e8" from="n33" to="n34" priority="1" shape="20574.13,27129.37 18104.74,25965.44 18073.70,25950.42 18041.55,25938.16 18008.46,25928.72 17974.69,25922.17 17940.47,25918.56 17906.07,25917.92 17871.75,25920.25 17837.71,25925.54 16858.05,26121.47 16827.78,26128.77 16798.20,26138.39 16769.47,26150.29 16741.75,26164.40 16715.18,26180.65 15451.98,27022.79 15426.41,27041.34 15402.42,27061.83 15380.12,27084.16 15359.66,27108.18 15341.17,27133.75 15324.76,27160.70 15310.54,27188.87 15298.57,27218.11 13508.27,32141.43 13498.21,32173.19 13490.84,32205.64 13486.20,32238.59 13484.33,32271.81 13485.24,32305.08 13488.92,32338.15 13495.35,32370.80 13504.49,32402.80 13516.27,32433.93 13530.60,32463.96 13547.39,32492.69 13566.52,32519.92 13587.88,32545.48 15264.20,34389.43">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="13504.77" width="6.99" shape="20150.79,26933.69 18103.23,25968.59 18072.31,25953.63 18040.44,25941.48 18007.65,25932.12 17974.17,25925.63 17940.26,25922.05 17906.16,25921.42 17872.13,25923.73 17838.32,25928.98 16858.81,26124.89 16828.73,26132.13 16799.41,26141.67 16770.93,26153.47 16743.45,26167.46 16717.07,26183.60 15453.98,27025.66 15428.57,27044.09 15404.79,27064.40 15382.69,27086.53 15362.41,27110.34 15344.08,27135.69 15327.82,27162.40 15313.72,27190.32 15301.83,27219.37 13511.58,32142.55 13501.58,32174.10 13494.28,32206.27 13489.68,32238.93 13487.83,32271.86 13488.73,32304.84 13492.38,32337.62 13498.76,32369.98 13507.81,32401.70 13519.48,32432.55 13533.69,32462.32 13550.33,32490.80 13569.29,32517.79 13590.51,32543.19 15190.54,34303.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="e9" from="n6" to="n9" priority="1" shape="21103.80,27564.74 22243.63,28704.57 22254.62,28714.72 22266.18,28723.84 22278.42,28732.02 22291.26,28739.21 22304.63,28745.37 22318.44,28750.47 22332.61,28754.47 22347.05,28757.34 22361.67,28759.07 22376.63,28759.66 27567.28,28759.66">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="6676.38" width="50.00" shape="21123.18,27548.76 22260.96,28686.54 22270.87,28695.70 22280.88,28703.60 22291.49,28710.69 22302.62,28716.92 22314.21,28722.26 22326.18,28726.68 22338.45,28730.14 22350.97,28732.63 22363.64,28734.13 22377.12,28734.66 27315.39,28734.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="466.6"/>
    </edge>
    <edge id="sc1000" from="sc1000_a" to="sc1000_b" priority="1" spreadType="center">
        <lane id="sc1000_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="11499.70,65050.20 11499.70,63250.20"/>
    </edge>
    <edge id="sc1700" from="sc1700_a" to="sc1700_b" priority="1" spreadType="center">
        <lane id="sc1700_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="12199.70,65050.20 12199.70,63250.20"/>
    </edge>
    <edge id="sc2200" from="sc2200_a" to="sc2200_b" priority="1" spreadType="center">
        <lane id="sc2200_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="12699.70,65050.20 12699.70,63250.20"/>
    </edge>
    <edge id="sc2700" from="sc2700_a" to="sc2700_b" priority="1" spreadType="center">
        <lane id="sc2700_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="13199.70,65050.20 13199.70,63250.20"/>
    </edge>
    <edge id="sc3100" from="sc3100_a" to="sc3100_b" priority="1" spreadType="center">
        <lane id="sc3100_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="13599.70,65050.20 13599.70,63250.20"/>
    </edge>
    <edge id="sc4000" from="sc4000_a" to="sc4000_b" priority="1" spreadType="center">
        <lane id="sc4000_0" index="0" allow="ship" speed="3.00" length="1800.00" width="50.00" shape="14499.70,65050.20 14499.70,63250.20"/>
    </edge>

    <junction id="df_east_a" type="dead_end" x="10899.70" y="64900.20" incLanes="" intLanes="" shape="10899.70,64925.20 10899.70,64875.20"/>
    <junction id="df_east_b" type="dead_end" x="12899.70" y="64900.20" incLanes="df_east_0" intLanes="" shape="12899.70,64875.20 12899.70,64925.20"/>
    <junction id="df_north_a" type="dead_end" x="11199.70" y="65400.20" incLanes="" intLanes="" shape="11199.70,65425.20 11199.70,65375.20"/>
    <junction id="df_north_b" type="dead_end" x="12899.70" y="65400.20" incLanes="df_north_0" intLanes="" shape="12899.70,65375.20 12899.70,65425.20"/>
    <junction id="df_southeast_a" type="dead_end" x="10799.70" y="64700.20" incLanes="" intLanes="" shape="10817.38,64717.88 10782.02,64682.53"/>
    <junction id="df_southeast_b" type="dead_end" x="12199.70" y="63300.20" incLanes="df_southeast_0" intLanes="" shape="12182.02,63282.53 12217.38,63317.88"/>
    <junction id="n0" type="unregulated" x="19656.67" y="6.30" incLanes="-e0_0" intLanes=":n0_0_0" shape="19667.47,12.60 19602.68,-25.19 19645.87,0.00" radius="164.50">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="11266.63" y="17745.24" incLanes="-e4_0 e0_0 -e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="11629.13,17807.74 11629.13,17682.74 11329.13,17382.74 11204.13,17382.74 10935.80,17840.78 10991.70,17952.58 11097.22,17925.24 11309.42,17875.97 11522.13,17828.80" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="15821.22" y="35004.76" incLanes="-e12_0 -e34_0" intLanes=":n10_0_0 :n10_1_0" shape="15856.89,35128.82 15945.28,35040.43 15909.94,35016.02 15848.17,34978.18 15786.57,34940.18 15751.71,34915.31 15738.78,34927.06 15761.85,34963.91 15797.51,35028.25 15833.34,35092.44" radius="113.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n11" type="unregulated" x="28046.71" y="29251.59" incLanes="e10_0" intLanes=":n11_0_0" shape="28037.87,29260.43 28090.91,29207.39 28055.55,29242.75" radius="173.80">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n12" type="unregulated" x="16060.94" y="35244.47" incLanes="-e13_0 e12_0" intLanes=":n12_0_0 :n12_1_0" shape="16253.04,35253.76 16253.04,35235.19 16214.84,35225.19 16153.84,35201.86 16094.22,35175.23 16060.13,35155.28 15971.75,35243.67 16019.64,35252.71 16109.65,35255.35 16201.02,35254.67" radius="113.00">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n13" type="unregulated" x="16540.37" y="35244.47" incLanes="e13_0" intLanes=":n13_0_0" shape="16540.37,35246.33 16540.37,35235.19 16540.37,35242.62" radius="7.40">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n14" type="unregulated" x="13663.78" y="36922.48" incLanes="-e16_0 e14_0 -e15_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_8_0" shape="13601.28,37098.56 13726.28,37098.56 13728.84,37048.66 13734.84,36961.43 13741.76,36874.29 13747.08,36824.67 13624.51,36800.16 13477.50,36936.88 13528.27,37051.11 13558.33,37043.43 13581.35,37049.32 13596.09,37067.97" radius="79.90">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="10307.77" y="39079.92" incLanes="-e21_0 e15_0 e20_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="10245.27,39412.10 10370.27,39412.10 10582.40,38893.68 10494.01,38805.29 10404.33,38850.63 10222.38,38933.15 10039.07,39012.35 9945.27,39047.75 9945.27,39112.10" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="13663.78" y="37162.20" incLanes="-e17_0 e16_0" intLanes=":n16_0_0 :n16_1_0" shape="13670.38,37235.37 13726.28,37123.57 13601.28,37123.57 13605.60,37159.53 13618.56,37190.15 13640.15,37215.43" radius="79.90">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n17" type="unregulated" x="14622.64" y="37641.63" incLanes="e17_0" intLanes=":n17_0_0" shape="14617.05,37652.81 14650.60,37585.73 14628.23,37630.45" radius="76.60">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n18" type="unregulated" x="0.00" y="37401.91" incLanes="-e18_0" intLanes=":n18_0_0" shape="0.00,37397.00 0.00,37426.49 0.00,37406.83" radius="22.60">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n19" type="unregulated" x="239.72" y="37401.91" incLanes="-e19_0 e18_0" intLanes=":n19_0_0 :n19_1_0" shape="229.54,37426.49 264.29,37391.73 256.72,37385.44 248.40,37380.94 239.34,37378.24 229.54,37377.34" radius="19.70">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n2" type="unregulated" x="2876.59" y="15108.37" incLanes="-e1_0" intLanes=":n2_0_0" shape="2885.42,15099.53 2832.39,15152.57 2867.75,15117.21" radius="210.60">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="479.43" y="37641.63" incLanes="-e20_0 e19_0" intLanes=":n20_0_0 :n20_1_0" shape="563.27,37707.43 585.86,37647.18 549.46,37627.28 490.86,37590.73 433.34,37552.51 400.16,37527.60 365.40,37562.35 400.48,37591.25 462.19,37638.23 524.96,37683.55" radius="113.00">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n21" type="unregulated" x="13663.78" y="44113.95" incLanes="-e23_0 e21_0 -e24_0" intLanes=":n21_0_0 :n21_1_0 :n21_2_0 :n21_3_0 :n21_4_0 :n21_5_0 :n21_6_0 :n21_7_0 :n21_8_0" shape="14016.55,44151.71 14016.55,44076.18 13467.70,43829.47 13379.31,43917.86 13488.92,44411.93 13606.39,44454.65" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n22" type="unregulated" x="29005.57" y="42675.65" incLanes="-e22_0" intLanes=":n22_0_0" shape="29007.08,42675.15 28998.05,42678.16 29004.07,42676.16" radius="153.20">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n23" type="unregulated" x="26368.70" y="52983.42" incLanes="-e28_0 e22_0 e27_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_8_0" shape="26535.19,53273.70 26630.10,53192.35 26501.67,52640.96 26486.77,52635.54 26039.96,52920.92 26039.96,53045.92" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="14862.36" y="44113.95" incLanes="-e25_0 e23_0" intLanes=":n24_0_0 :n24_1_0" shape="14878.50,44173.06 14921.48,44130.09 14895.35,44106.51 14870.89,44089.66 14848.09,44079.55 14826.95,44076.18 14826.95,44151.71 14843.06,44152.56 14855.47,44155.76 14866.50,44162.27" radius="30.20">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n25" type="unregulated" x="10787.20" y="53462.85" incLanes="e24_0 -e29_0 -e30_0" intLanes=":n25_0_0 :n25_1_0 :n25_2_0 :n25_3_0 :n25_4_0 :n25_5_0 :n25_6_0 :n25_7_0 :n25_8_0" shape="10849.70,53151.97 10724.70,53151.97 10412.96,53521.25 10423.45,53568.45 10662.64,53798.53 10785.62,53820.89 10797.52,53709.51 10819.34,53486.58 10840.31,53263.58" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n26" type="unregulated" x="15102.08" y="44353.66" incLanes="-e27_0 e26_0 e25_0" intLanes=":n26_0_0 :n26_1_0 :n26_2_0 :n26_3_0 :n26_4_0 :n26_5_0 :n26_6_0 :n26_7_0 :n26_8_0" shape="15139.44,44479.41 15227.82,44391.02 15227.82,44249.18 15206.56,44227.91 15042.01,44250.62 14999.03,44293.59 15025.94,44327.60 15112.53,44445.41" radius="100.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n27" type="unregulated" x="15341.79" y="44113.95" incLanes="-e26_0" intLanes=":n27_0_0" shape="15343.92,44116.07 15331.16,44103.31 15339.66,44111.82" radius="12.00">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n28" type="unregulated" x="27567.28" y="57298.30" incLanes="e28_0" intLanes=":n28_0_0" shape="27554.95,57296.24 27628.93,57308.57 27579.61,57300.35" radius="180.80">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n29" type="unregulated" x="5273.74" y="56339.44" incLanes="e29_0" intLanes=":n29_0_0" shape="5270.32,56336.02 5290.84,56356.53 5277.16,56342.86" radius="133.80">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n3" type="unregulated" x="7431.18" y="19662.97" incLanes="-e6_0 e3_0 e1_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0" shape="7506.89,20018.06 7622.83,19971.34 7779.03,19558.92 7723.13,19447.12 7231.39,19374.79 7143.00,19463.18 7206.00,19554.07 7328.07,19738.55 7448.58,19924.06" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n30" type="unregulated" x="9588.62" y="56818.87" incLanes="-e32_0 e30_0 e31_0" intLanes=":n30_0_0 :n30_1_0 :n30_2_0 :n30_3_0 :n30_4_0 :n30_5_0 :n30_6_0 :n30_7_0 :n30_8_0" shape="9766.04,57134.41 9862.78,57055.25 9884.94,56610.93 9796.55,56522.55 9259.00,56756.37 9259.00,56881.37" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n31" type="unregulated" x="8150.33" y="56818.87" incLanes="-e31_0" intLanes=":n31_0_0" shape="8150.33,56806.37 8150.33,56881.37 8150.33,56831.37" radius="73.10">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n32" type="unregulated" x="17499.23" y="65928.06" incLanes="e32_0" intLanes=":n32_0_0" shape="17491.23,65937.66 17539.24,65880.04 17507.23,65918.45" radius="175.60">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n33" type="unregulated" x="20574.87" y="27127.79" incLanes="e33_0 e5_0 -e8_0" intLanes=":n33_0_0 :n33_1_0 :n33_2_0 :n33_3_0 :n33_4_0 :n33_5_0 :n33_6_0 :n33_7_0 :n33_8_0" shape="20521.29,27108.79 20570.39,27118.20 20241.61,26759.81 20149.17,26936.79" radius="228.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n34" type="unregulated" x="15262.90" y="34390.61" incLanes="e34_0 e8_0 -e11_0" intLanes=":n34_0_0 :n34_1_0 :n34_2_0 :n34_3_0 :n34_4_0 :n34_5_0 :n34_6_0 :n34_7_0 :n34_8_0" shape="15339.69,34488.06 15352.62,34476.31 15193.13,34300.87 15180.20,34312.62 15205.23,34492.44 15254.12,34507.31 15268.86,34479.57 15289.93,34466.68 15314.48,34469.30" radius="88.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="21334.68" y="16306.95" incLanes="-e2_0" intLanes=":n4_0_0" shape="21334.68,16319.45 21334.68,16244.45 21334.68,16294.45" radius="233.80">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="16780.08" y="17745.24" incLanes="-e5_0 e2_0 e4_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="16824.16,18093.94 16943.41,18056.46 17063.20,17550.52 16974.81,17462.13 16886.40,17504.06 16707.26,17579.07 16526.74,17650.76 16434.21,17682.74 16434.21,17807.74" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n6" type="unregulated" x="21094.96" y="27573.58" incLanes="-e9_0 -e33_0" intLanes=":n6_0_0 :n6_1_0" shape="21052.46,27619.47 21140.85,27531.08 21133.81,27524.56" radius="228.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="13903.50" y="35723.91" incLanes="e11_0 e6_0 -e14_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="14189.41,35474.12 14153.28,35437.99 13829.01,35371.86 13713.08,35418.59 13730.15,35509.37 13758.24,35688.33 13783.67,35867.53 13792.73,35959.06 13915.30,35983.58 13957.71,35896.12 14047.57,35726.29 14139.82,35557.74" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="38354.48" y="21340.98" incLanes="-e7_0" intLanes=":n8_0_0" shape="38354.48,21353.48 38354.48,21278.48 38354.48,21328.48" radius="145.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="27567.28" y="28772.16" incLanes="-e10_0 e7_0 e9_0" intLanes=":n9_0_0 :n9_1_0 :n9_2_0 :n9_3_0 :n9_4_0 :n9_5_0 :n9_6_0 :n9_7_0 :n9_8_0" shape="27727.09,29020.35 27815.47,28931.96 27815.47,28612.35 27727.09,28523.96 27658.82,28560.43 27523.99,28623.44 27387.78,28683.13 27315.39,28709.66 27315.39,28834.66 27387.78,28861.18 27523.99,28920.87 27658.82,28983.88" radius="226.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="sc1000_a" type="dead_end" x="11499.70" y="65050.20" incLanes="" intLanes="" shape="11524.70,65050.20 11474.70,65050.20"/>
    <junction id="sc1000_b" type="dead_end" x="11499.70" y="63250.20" incLanes="sc1000_0" intLanes="" shape="11474.70,63250.20 11524.70,63250.20"/>
    <junction id="sc1700_a" type="dead_end" x="12199.70" y="65050.20" incLanes="" intLanes="" shape="12224.70,65050.20 12174.70,65050.20"/>
    <junction id="sc1700_b" type="dead_end" x="12199.70" y="63250.20" incLanes="sc1700_0" intLanes="" shape="12174.70,63250.20 12224.70,63250.20"/>
    <junction id="sc2200_a" type="dead_end" x="12699.70" y="65050.20" incLanes="" intLanes="" shape="12724.70,65050.20 12674.70,65050.20"/>
    <junction id="sc2200_b" type="dead_end" x="12699.70" y="63250.20" incLanes="sc2200_0" intLanes="" shape="12674.70,63250.20 12724.70,63250.20"/>
    <junction id="sc2700_a" type="dead_end" x="13199.70" y="65050.20" incLanes="" intLanes="" shape="13224.70,65050.20 13174.70,65050.20"/>
    <junction id="sc2700_b" type="dead_end" x="13199.70" y="63250.20" incLanes="sc2700_0" intLanes="" shape="13174.70,63250.20 13224.70,63250.20"/>
    <junction id="sc3100_a" type="dead_end" x="13599.70" y="65050.20" incLanes="" intLanes="" shape="13624.70,65050.20 13574.70,65050.20"/>
    <junction id="sc3100_b" type="dead_end" x="13599.70" y="63250.20" incLanes="sc3100_0" intLanes="" shape="13574.70,63250.20 13624.70,63250.20"/>
    <junction id="sc4000_a" type="dead_end" x="14499.70" y="65050.20" incLanes="" intLanes="" shape="14524.70,65050.20 14474.70,65050.20"/>
    <junction id="sc4000_b" type="dead_end" x="14499.70" y="63250.20" incLanes="sc4000_0" intLanes="" shape="14474.70,63250.20 14524.70,63250.20"/>

    <connection from="-e0" to="e0" fromLane="0" toLane="0" via=":n0_0_0" dir="t" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" via=":n2_0_0" dir="t" state="M"/>
    <connection from="-e10" to="-e9" fromLane="0" toLane="0" via=":n9_0_0" dir="r" state="M"/>
    <connection from="-e10" to="-e7" fromLane="0" toLane="0" via=":n9_1_0" dir="l" state="M"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" via=":n9_2_0" dir="t" state="M"/>
    <connection from="-e11" to="-e8" fromLane="0" toLane="0" via=":n34_6_0" dir="r" state="M"/>
    <connection from="-e11" to="-e34" fromLane="0" toLane="0" via=":n34_7_0" dir="l" state="M"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" via=":n34_8_0" dir="t" state="M"/>
    <connection from="-e12" to="e34" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="-e13" to="-e12" fromLane="0" toLane="0" via=":n12_0_0" dir="l" state="M"/>
    <connection from="-e14" to="-e6" fromLane="0" toLane="0" via=":n7_6_0" dir="R" state="M"/>
    <connection from="-e14" to="-e11" fromLane="0" toLane="0" via=":n7_7_0" dir="s" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" via=":n7_8_0" dir="t" state="M"/>
    <connection from="-e15" to="-e14" fromLane="0" toLane="0" via=":n14_6_0" dir="r" state="M"/>
    <connection from="-e15" to="e16" fromLane="0" toLane="0" via=":n14_7_0" dir="l" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" via=":n14_8_0" dir="t" state="M"/>
    <connection from="-e16" to="e15" fromLane="0" toLane="0" via=":n14_0_0" dir="r" state="M"/>
    <connection from="-e16" to="-e14" fromLane="0" toLane="0" via=":n14_1_0" dir="s" state="M"/>
    <connection from="-e16" to="e16" fromLane="0" toLane="0" via=":n14_2_0" dir="t" state="M"/>
    <connection from="-e17" to="-e16" fromLane="0" toLane="0" via=":n16_0_0" dir="l" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" via=":n18_0_0" dir="t" state="M"/>
    <connection from="-e19" to="-e18" fromLane="0" toLane="0" via=":n19_0_0" dir="r" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" via=":n4_0_0" dir="t" state="M"/>
    <connection from="-e20" to="-e19" fromLane="0" toLane="0" via=":n20_0_0" dir="s" state="M"/>
    <connection from="-e21" to="-e20" fromLane="0" toLane="0" via=":n15_0_0" dir="r" state="M"/>
    <connection from="-e21" to="-e15" fromLane="0" toLane="0" via=":n15_1_0" dir="l" state="M"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" via=":n15_2_0" dir="t" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" via=":n22_0_0" dir="t" state="M"/>
    <connection from="-e23" to="e24" fromLane="0" toLane="0" via=":n21_0_0" dir="r" state="M"/>
    <connection from="-e23" to="-e21" fromLane="0" toLane="0" via=":n21_1_0" dir="l" state="M"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" via=":n21_2_0" dir="t" state="M"/>
    <connection from="-e24" to="-e21" fromLane="0" toLane="0" via=":n21_6_0" dir="r" state="M"/>
    <connection from="-e24" to="e23" fromLane="0" toLane="0" via=":n21_7_0" dir="l" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" via=":n21_8_0" dir="t" state="M"/>
    <connection from="-e25" to="-e23" fromLane="0" toLane="0" via=":n24_0_0" dir="r" state="M"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" via=":n27_0_0" dir="t" state="M"/>
    <connection from="-e27" to="-e25" fromLane="0" toLane="0" via=":n26_0_0" dir="s" state="M"/>
    <connection from="-e27" to="-e26" fromLane="0" toLane="0" via=":n26_1_0" dir="l" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" via=":n26_2_0" dir="t" state="M"/>
    <connection from="-e28" to="-e27" fromLane="0" toLane="0" via=":n23_0_0" dir="r" state="M"/>
    <connection from="-e28" to="-e22" fromLane="0" toLane="0" via=":n23_1_0" dir="l" state="M"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" via=":n23_2_0" dir="t" state="M"/>
    <connection from="-e29" to="-e24" fromLane="0" toLane="0" via=":n25_3_0" dir="r" state="M"/>
    <connection from="-e29" to="e30" fromLane="0" toLane="0" via=":n25_4_0" dir="l" state="M"/>
    <connection from="-e29" to="e29" fromLane="0" toLane="0" via=":n25_5_0" dir="t" state="M"/>
    <connection from="-e3" to="-e0" fromLane="0" toLane="0" via=":n1_6_0" dir="r" state="M"/>
    <connection from="-e3" to="e4" fromLane="0" toLane="0" via=":n1_7_0" dir="s" state="M"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" via=":n1_8_0" dir="t" state="M"/>
    <connection from="-e30" to="e29" fromLane="0" toLane="0" via=":n25_6_0" dir="r" state="M"/>
    <connection from="-e30" to="-e24" fromLane="0" toLane="0" via=":n25_7_0" dir="s" state="M"/>
    <connection from="-e30" to="e30" fromLane="0" toLane="0" via=":n25_8_0" dir="t" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" via=":n31_0_0" dir="t" state="M"/>
    <connection from="-e32" to="-e31" fromLane="0" toLane="0" via=":n30_0_0" dir="r" state="M"/>
    <connection from="-e32" to="-e30" fromLane="0" toLane="0" via=":n30_1_0" dir="l" state="M"/>
    <connection from="-e32" to="e32" fromLane="0" toLane="0" via=":n30_2_0" dir="t" state="M"/>
    <connection from="-e33" to="e9" fromLane="0" toLane="0" via=":n6_1_0" dir="s" state="M"/>
    <connection from="-e34" to="e12" fromLane="0" toLane="0" via=":n10_1_0" dir="s" state="M"/>
    <connection from="-e4" to="e3" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="-e4" to="-e0" fromLane="0" toLane="0" via=":n1_1_0" dir="l" state="M"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" via=":n1_2_0" dir="t" state="M"/>
    <connection from="-e5" to="-e4" fromLane="0" toLane="0" via=":n5_0_0" dir="r" state="M"/>
    <connection from="-e5" to="-e2" fromLane="0" toLane="0" via=":n5_1_0" dir="l" state="M"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" via=":n5_2_0" dir="t" state="M"/>
    <connection from="-e6" to="-e1" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="-e6" to="-e3" fromLane="0" toLane="0" via=":n3_1_0" dir="l" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" via=":n3_2_0" dir="t" state="M"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" via=":n8_0_0" dir="t" state="M"/>
    <connection from="-e8" to="-e5" fromLane="0" toLane="0" via=":n33_6_0" dir="r" state="M"/>
    <connection from="-e8" to="-e33" fromLane="0" toLane="0" via=":n33_7_0" dir="s" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n33_8_0" dir="t" state="M"/>
    <connection from="-e9" to="e33" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="e0" to="e4" fromLane="0" toLane="0" via=":n1_3_0" dir="r" state="M"/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" via=":n1_4_0" dir="l" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" via=":n1_5_0" dir="t" state="M"/>
    <connection from="e1" to="-e3" fromLane="0" toLane="0" via=":n3_6_0" dir="r" state="M"/>
    <connection from="e1" to="e6" fromLane="0" toLane="0" via=":n3_7_0" dir="s" state="M"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" via=":n3_8_0" dir="t" state="M"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" via=":n11_0_0" dir="t" state="M"/>
    <connection from="e11" to="e14" fromLane="0" toLane="0" via=":n7_0_0" dir="s" state="M"/>
    <connection from="e11" to="-e6" fromLane="0" toLane="0" via=":n7_1_0" dir="l" state="M"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" via=":n7_2_0" dir="t" state="M"/>
    <connection from="e12" to="e13" fromLane="0" toLane="0" via=":n12_1_0" dir="r" state="M"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" via=":n13_0_0" dir="t" state="M"/>
    <connection from="e14" to="e16" fromLane="0" toLane="0" via=":n14_3_0" dir="s" state="M"/>
    <connection from="e14" to="e15" fromLane="0" toLane="0" via=":n14_4_0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" via=":n14_5_0" dir="t" state="M"/>
    <connection from="e15" to="e21" fromLane="0" toLane="0" via=":n15_3_0" dir="r" state="M"/>
    <connection from="e15" to="-e20" fromLane="0" toLane="0" via=":n15_4_0" dir="l" state="M"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" via=":n15_5_0" dir="t" state="M"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":n16_1_0" dir="r" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n17_0_0" dir="t" state="M"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" via=":n19_1_0" dir="l" state="M"/>
    <connection from="e19" to="e20" fromLane="0" toLane="0" via=":n20_1_0" dir="s" state="M"/>
    <connection from="e2" to="e5" fromLane="0" toLane="0" via=":n5_3_0" dir="r" state="M"/>
    <connection from="e2" to="-e4" fromLane="0" toLane="0" via=":n5_4_0" dir="l" state="M"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" via=":n5_5_0" dir="t" state="M"/>
    <connection from="e20" to="-e15" fromLane="0" toLane="0" via=":n15_6_0" dir="r" state="M"/>
    <connection from="e20" to="e21" fromLane="0" toLane="0" via=":n15_7_0" dir="l" state="M"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" via=":n15_8_0" dir="t" state="M"/>
    <connection from="e21" to="e23" fromLane="0" toLane="0" via=":n21_3_0" dir="r" state="M"/>
    <connection from="e21" to="e24" fromLane="0" toLane="0" via=":n21_4_0" dir="l" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" via=":n21_5_0" dir="t" state="M"/>
    <connection from="e22" to="e28" fromLane="0" toLane="0" via=":n23_3_0" dir="r" state="M"/>
    <connection from="e22" to="-e27" fromLane="0" toLane="0" via=":n23_4_0" dir="l" state="M"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" via=":n23_5_0" dir="t" state="M"/>
    <connection from="e23" to="e25" fromLane="0" toLane="0" via=":n24_1_0" dir="l" state="M"/>
    <connection from="e24" to="e30" fromLane="0" toLane="0" via=":n25_0_0" dir="s" state="M"/>
    <connection from="e24" to="e29" fromLane="0" toLane="0" via=":n25_1_0" dir="l" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" via=":n25_2_0" dir="t" state="M"/>
    <connection from="e25" to="-e26" fromLane="0" toLane="0" via=":n26_6_0" dir="r" state="M"/>
    <connection from="e25" to="e27" fromLane="0" toLane="0" via=":n26_7_0" dir="s" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" via=":n26_8_0" dir="t" state="M"/>
    <connection from="e26" to="e27" fromLane="0" toLane="0" via=":n26_3_0" dir="r" state="M"/>
    <connection from="e26" to="-e25" fromLane="0" toLane="0" via=":n26_4_0" dir="l" state="M"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" via=":n26_5_0" dir="t" state="M"/>
    <connection from="e27" to="-e22" fromLane="0" toLane="0" via=":n23_6_0" dir="r" state="M"/>
    <connection from="e27" to="e28" fromLane="0" toLane="0" via=":n23_7_0" dir="l" state="M"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" via=":n23_8_0" dir="t" state="M"/>
    <connection from="e28" to="-e28" fromLane="0" toLane="0" via=":n28_0_0" dir="t" state="M"/>
    <connection from="e29" to="-e29" fromLane="0" toLane="0" via=":n29_0_0" dir="t" state="M"/>
    <connection from="e3" to="e6" fromLane="0" toLane="0" via=":n3_3_0" dir="r" state="M"/>
    <connection from="e3" to="-e1" fromLane="0" toLane="0" via=":n3_4_0" dir="l" state="M"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" via=":n3_5_0" dir="t" state="M"/>
    <connection from="e30" to="e32" fromLane="0" toLane="0" via=":n30_3_0" dir="r" state="M"/>
    <connection from="e30" to="-e31" fromLane="0" toLane="0" via=":n30_4_0" dir="l" state="M"/>
    <connection from="e30" to="-e30" fromLane="0" toLane="0" via=":n30_5_0" dir="t" state="M"/>
    <connection from="e31" to="-e30" fromLane="0" toLane="0" via=":n30_6_0" dir="r" state="M"/>
    <connection from="e31" to="e32" fromLane="0" toLane="0" via=":n30_7_0" dir="l" state="M"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" via=":n30_8_0" dir="t" state="M"/>
    <connection from="e32" to="-e32" fromLane="0" toLane="0" via=":n32_0_0" dir="t" state="M"/>
    <connection from="e33" to="e8" fromLane="0" toLane="0" via=":n33_0_0" dir="r" state="M"/>
    <connection from="e33" to="-e5" fromLane="0" toLane="0" via=":n33_1_0" dir="R" state="M"/>
    <connection from="e33" to="-e33" fromLane="0" toLane="0" via=":n33_2_0" dir="l" state="M"/>
    <connection from="e34" to="e11" fromLane="0" toLane="0" via=":n34_0_0" dir="r" state="M"/>
    <connection from="e34" to="-e8" fromLane="0" toLane="0" via=":n34_1_0" dir="s" state="M"/>
    <connection from="e34" to="-e34" fromLane="0" toLane="0" via=":n34_2_0" dir="t" state="M"/>
    <connection from="e4" to="-e2" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="M"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" via=":n5_7_0" dir="l" state="M"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" via=":n5_8_0" dir="t" state="M"/>
    <connection from="e5" to="-e33" fromLane="0" toLane="0" via=":n33_3_0" dir="s" state="M"/>
    <connection from="e5" to="e8" fromLane="0" toLane="0" via=":n33_4_0" dir="l" state="M"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" via=":n33_5_0" dir="t" state="M"/>
    <connection from="e6" to="-e11" fromLane="0" toLane="0" via=":n7_3_0" dir="r" state="M"/>
    <connection from="e6" to="e14" fromLane="0" toLane="0" via=":n7_4_0" dir="s" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n7_5_0" dir="t" state="M"/>
    <connection from="e7" to="e10" fromLane="0" toLane="0" via=":n9_3_0" dir="r" state="M"/>
    <connection from="e7" to="-e9" fromLane="0" toLane="0" via=":n9_4_0" dir="l" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n9_5_0" dir="t" state="M"/>
    <connection from="e8" to="-e34" fromLane="0" toLane="0" via=":n34_3_0" dir="s" state="M"/>
    <connection from="e8" to="e11" fromLane="0" toLane="0" via=":n34_4_0" dir="l" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" via=":n34_5_0" dir="t" state="M"/>
    <connection from="e9" to="-e7" fromLane="0" toLane="0" via=":n9_6_0" dir="r" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" via=":n9_7_0" dir="l" state="M"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" via=":n9_8_0" dir="t" state="M"/>

    <connection from=":n0_0" to="e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="-e0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2" to="e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_3" to="e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4" to="e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_5" to="-e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6" to="-e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_7" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_8" to="e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_0" to="e34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_1" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_0" to="-e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_0" to="-e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_1" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_0" to="-e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_0" to="e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_1" to="-e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_2" to="e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_3" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_4" to="e15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_5" to="-e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_6" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_7" to="e16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_8" to="e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_0" to="-e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_1" to="-e15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_2" to="e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_3" to="e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_4" to="-e20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_5" to="-e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_6" to="-e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_7" to="e21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_8" to="-e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_0" to="-e16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_1" to="e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n17_0" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_0" to="e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_0" to="-e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n19_1" to="e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0" to="e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n20_0" to="-e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_1" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_0" to="e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_1" to="-e21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_2" to="e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_3" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_4" to="e24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_5" to="-e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_6" to="-e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_7" to="e23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_8" to="e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_0" to="e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_0" to="-e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_1" to="-e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_2" to="e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_3" to="e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_4" to="-e27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_5" to="-e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_6" to="-e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_7" to="e28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_8" to="-e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_0" to="-e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n24_1" to="e25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n25_0" to="e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_1" to="e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n25_2" to="-e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n25_3" to="-e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_4" to="e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n25_5" to="e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n25_6" to="e29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_7" to="-e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_8" to="e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_0" to="-e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_1" to="-e26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n26_2" to="e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_3" to="e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n26_4" to="-e25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n26_5" to="-e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_6" to="-e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n26_7" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_8" to="-e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n27_0" to="e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n28_0" to="-e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n29_0" to="-e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0" to="-e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1" to="-e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2" to="e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_3" to="e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4" to="-e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5" to="-e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_6" to="-e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_7" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_8" to="-e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_0" to="-e31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_1" to="-e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_2" to="e32" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_3" to="e32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_4" to="-e31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_5" to="-e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_6" to="-e30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_7" to="e32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_8" to="-e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n31_0" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n32_0" to="-e32" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n33_0" to="e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n33_1" to="-e5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n33_2" to="-e33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n33_3" to="-e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_4" to="e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n33_5" to="-e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n33_6" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n33_7" to="-e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_8" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_0" to="e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n34_1" to="-e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_2" to="-e34" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_3" to="-e34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_4" to="e11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n34_5" to="-e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_6" to="-e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n34_7" to="-e34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n34_8" to="e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0" to="e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_0" to="-e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_1" to="-e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_2" to="e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_3" to="e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4" to="-e4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_5" to="-e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_6" to="-e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_7" to="e5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_8" to="-e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_0" to="e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_1" to="-e6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_2" to="-e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_3" to="-e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_4" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_5" to="-e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_6" to="-e6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n7_7" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_8" to="e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_0" to="-e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n9_1" to="-e7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_2" to="e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_3" to="e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n9_4" to="-e9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_5" to="-e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_6" to="-e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n9_7" to="e10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_8" to="-e9" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
