<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 12:07:20 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="US4MD81M_deep.nod.xml"/>
        <edge-files value="US4MD81M_deep.edg.xml"/>
    </input>

    <output>
        <output-file value="US4MD81M_deep.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <junctions>
        <no-turnarounds.geometry value="false"/>
        <junctions.corner-detail value="3"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="3" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-366007.34,-4251837.82" convBoundary="0.00,0.00,38354.48,65442.33" origBoundary="-76.541681,38.407032,-76.098263,38.996589" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="16276.67,-7.05 16293.95,-21.52 16307.71,-23.98 16317.94,-14.46 16324.64,7.05"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="107.04" width="50.00" shape="15140.38,4033.54 15110.99,4136.47"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="113.31" width="50.00" shape="15140.38,4033.54 15125.07,4045.75 15093.17,4064.28 15060.11,4080.87 15041.32,4087.27"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="15140.38,4033.54 15123.09,4048.00 15109.34,4050.47 15099.11,4040.95 15092.41,4019.43"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="49.92" width="50.00" shape="15052.16,4038.46 15066.87,4039.98 15078.49,4037.32 15087.00,4030.47 15092.41,4019.43"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="115.01" width="50.00" shape="15052.16,4038.46 15065.35,4053.38 15085.72,4084.98 15104.02,4117.81 15110.99,4136.47"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="15052.16,4038.46 15067.76,4054.73 15071.15,4068.29 15062.33,4079.14 15041.32,4087.27"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="48.22" width="50.00" shape="15062.82,4123.09 15064.52,4109.89 15061.50,4099.52 15053.77,4091.98 15041.32,4087.27"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="107.80" width="50.00" shape="15062.82,4123.09 15092.41,4019.43"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="15062.82,4123.09 15079.88,4108.37 15093.60,4105.69 15103.97,4115.06 15110.99,4136.47"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="83.64" width="50.00" shape="4792.72,13740.54 4787.33,13727.07 4776.69,13701.80 4765.67,13676.76 4759.15,13663.97"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="125.93" width="50.00" shape="4792.72,13740.54 4866.90,13638.78"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4792.72,13740.54 4798.89,13718.87 4808.87,13709.09 4822.69,13711.22 4840.32,13725.24"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" allow="ship" speed="8.00" length="56.21" width="50.00" shape="4866.90,13688.78 4850.88,13691.06 4841.11,13697.90 4837.59,13709.29 4840.32,13725.24"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" allow="ship" speed="8.00" length="110.65" width="50.00" shape="4866.90,13688.78 4846.73,13685.33 4810.81,13677.50 4776.00,13669.11 4759.15,13663.97"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4866.90,13688.78 4848.15,13676.28 4841.90,13663.78 4848.15,13651.28 4866.90,13638.78"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" allow="ship" speed="8.00" length="73.21" width="50.00" shape="4794.50,13628.63 4806.60,13631.71 4830.15,13635.03 4853.98,13637.69 4866.90,13638.78"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" allow="ship" speed="8.00" length="106.95" width="50.00" shape="4794.50,13628.63 4802.94,13644.55 4818.17,13676.48 4833.02,13708.63 4840.32,13725.24"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="4794.50,13628.63 4798.92,13650.72 4794.50,13663.98 4781.24,13668.39 4759.15,13663.97"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="62.29" width="50.00" shape="7005.58,20389.46 6992.01,20394.93 6981.82,20404.56 6975.01,20418.35 6971.58,20436.30"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" allow="ship" speed="8.00" length="126.93" width="50.00" shape="7005.58,20389.46 6984.47,20391.70 6942.41,20395.55 6900.33,20399.19 6879.16,20400.82"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" allow="ship" speed="8.00" length="125.41" width="50.00" shape="7005.58,20389.46 6987.18,20379.63 6953.85,20355.71 6921.42,20329.90 6905.73,20314.36"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7005.58,20389.46 6984.56,20381.33 6975.75,20370.48 6979.14,20356.92 6994.73,20340.65"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" allow="ship" speed="8.00" length="64.30" width="50.00" shape="6953.34,20299.06 6961.64,20319.44 6971.30,20333.16 6982.33,20340.23 6994.73,20340.65"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" allow="ship" speed="8.00" length="138.46" width="50.00" shape="6953.34,20299.06 6956.89,20321.81 6963.20,20367.59 6969.13,20413.42 6971.58,20436.30"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" allow="ship" speed="8.00" length="125.93" width="50.00" shape="6953.34,20299.06 6879.16,20400.82"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6953.34,20299.06 6947.17,20320.73 6937.19,20330.51 6923.37,20328.38 6905.73,20314.36"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" allow="ship" speed="8.00" length="56.21" width="50.00" shape="6879.16,20350.82 6895.18,20348.54 6904.95,20341.70 6908.47,20330.31 6905.73,20314.36"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" allow="ship" speed="8.00" length="116.02" width="50.00" shape="6879.16,20350.82 6898.64,20349.38 6936.99,20346.14 6975.32,20342.70 6994.73,20340.65"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" allow="ship" speed="8.00" length="126.56" width="50.00" shape="6879.16,20350.82 6897.46,20362.93 6928.99,20390.24 6958.72,20419.21 6971.58,20436.30"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6879.16,20350.82 6897.91,20363.32 6904.16,20375.82 6897.91,20388.32 6879.16,20400.82"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" allow="ship" speed="8.00" length="60.72" width="50.00" shape="6921.77,20431.97 6920.12,20418.34 6912.47,20408.60 6898.82,20402.76 6879.16,20400.82"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" allow="ship" speed="8.00" length="118.71" width="50.00" shape="6921.77,20431.97 6919.66,20412.16 6914.49,20373.08 6908.95,20334.04 6905.73,20314.36"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" allow="ship" speed="8.00" length="117.27" width="50.00" shape="6921.77,20431.97 6932.43,20414.25 6955.70,20383.66 6980.25,20354.40 6994.73,20340.65"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6921.77,20431.97 6935.85,20414.37 6948.84,20409.23 6960.76,20416.54 6971.58,20436.30"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="38.05" width="50.00" shape="9848.92,14186.62 9839.76,14182.17 9830.86,14181.03 9822.22,14183.18 9813.85,14188.63"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="86.30" width="50.00" shape="9848.92,14186.62 9838.82,14174.21 9823.48,14150.91 9809.47,14127.23 9803.34,14113.66"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" allow="ship" speed="8.00" length="72.15" width="50.00" shape="9848.92,14186.62 9840.50,14166.01 9842.32,14152.32 9854.36,14145.56 9876.62,14145.72"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" allow="ship" speed="8.00" length="41.10" width="50.00" shape="9853.33,14113.67 9854.79,14121.78 9859.16,14129.82 9866.43,14137.80 9876.62,14145.72"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" allow="ship" speed="8.00" length="84.92" width="50.00" shape="9853.33,14113.67 9848.04,14127.34 9835.92,14151.55 9822.64,14175.56 9813.85,14188.63"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="9853.33,14113.67 9840.83,14132.41 9828.33,14138.66 9815.83,14132.41 9803.34,14113.66"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" allow="ship" speed="8.00" length="45.33" width="50.00" shape="9785.18,14155.07 9789.40,14147.70 9795.48,14134.82 9800.96,14121.71 9803.34,14113.66"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" allow="ship" speed="8.00" length="92.61" width="50.00" shape="9785.18,14155.07 9800.81,14150.15 9830.25,14146.08 9860.02,14144.16 9876.62,14145.72"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" allow="ship" speed="8.00" length="64.47" width="50.00" shape="9785.18,14155.07 9804.94,14152.71 9816.30,14157.51 9819.27,14169.49 9813.85,14188.63"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="78.17" width="50.00" shape="13161.93,17309.06 13159.79,17295.61 13155.20,17270.55 13150.33,17245.54 13147.34,17232.27"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="105.67" width="50.00" shape="13161.93,17309.06 13172.09,17293.72 13195.54,17268.64 13220.75,17245.23 13236.16,17234.93"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="65.39" width="50.00" shape="13161.93,17309.06 13174.04,17292.91 13185.52,17287.94 13196.39,17294.14 13206.64,17311.52"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="45.03" width="50.00" shape="13235.77,17284.10 13223.56,17285.90 13214.63,17291.07 13208.99,17299.61 13206.64,17311.52"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" allow="ship" speed="8.00" length="102.88" width="50.00" shape="13235.77,17284.10 13218.56,17276.99 13189.19,17260.77 13161.00,17243.26 13147.34,17232.27"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" allow="ship" speed="8.00" length="71.81" width="50.00" shape="13235.77,17284.10 13217.43,17271.66 13211.38,17259.32 13217.63,17247.07 13236.16,17234.93"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" allow="ship" speed="8.00" length="50.43" width="50.00" shape="13192.73,17215.14 13198.54,17223.69 13207.71,17229.84 13220.26,17233.59 13236.16,17234.93"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" allow="ship" speed="8.00" length="97.40" width="50.00" shape="13192.73,17215.14 13195.77,17231.44 13200.51,17263.19 13204.85,17295.00 13206.64,17311.52"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" allow="ship" speed="8.00" length="70.85" width="50.00" shape="13192.73,17215.14 13187.81,17236.45 13178.60,17246.40 13165.11,17245.01 13147.34,17232.27"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="7.90" width="50.00" shape="9135.38,15582.91 9134.55,15585.10 9134.05,15586.64 9133.75,15588.21 9133.51,15590.54"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="72.53" width="50.00" shape="9135.38,15582.91 9116.69,15595.23 9102.83,15596.12 9093.82,15585.56 9089.63,15563.57"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="23.52" width="50.00" shape="9083.80,15586.31 9084.58,15581.30 9086.11,15574.80 9087.95,15568.37 9089.63,15563.57"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="72.86" width="50.00" shape="9083.80,15586.31 9097.81,15568.73 9110.77,15563.57 9122.67,15570.84 9133.51,15590.54"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="54.50" width="50.00" shape="9109.98,19949.92 9103.61,19939.04 9093.83,19932.43 9080.65,19930.09 9064.06,19932.02"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="105.89" width="50.00" shape="9109.98,19949.92 9104.00,19932.98 9092.42,19899.95 9081.00,19866.87 9075.47,19849.81"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="47.24" width="34.69" shape="9109.98,19949.92 9114.15,19935.95 9120.69,19929.71 9129.61,19931.20 9140.90,19940.42"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="100.69" width="34.69" shape="9122.62,19841.40 9140.90,19940.42"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="108.60" width="50.00" shape="9122.62,19841.40 9115.50,19858.95 9097.31,19889.24 9077.14,19918.27 9064.06,19932.02"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="69.94" width="50.00" shape="9122.62,19841.40 9113.98,19861.19 9103.25,19869.18 9090.41,19865.39 9075.47,19849.81"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="45.36" width="50.00" shape="9053.21,19883.22 9064.78,19878.87 9072.35,19871.85 9075.91,19862.16 9075.47,19849.81"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="105.33" width="34.69" shape="9053.21,19883.22 9070.07,19890.18 9099.21,19907.93 9127.27,19927.63 9140.90,19940.42"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9053.21,19883.22 9074.22,19891.35 9083.04,19902.20 9079.65,19915.75 9064.06,19932.02"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="59.64" width="50.00" shape="17237.28,16860.80 17234.28,16843.57 17226.72,16833.82 17214.59,16831.54 17197.91,16836.74"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="119.81" width="50.00" shape="17237.28,16860.80 17240.48,16839.14 17248.04,16799.92 17256.23,16761.82 17261.30,16743.50"/>
    </edge>
    <edge id=":n16_2" function="internal">
        <lane id=":n16_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17237.28,16860.80 17249.13,16841.63 17261.41,16834.95 17274.11,16840.77 17287.25,16859.07"/>
    </edge>
    <edge id=":n16_3" function="internal">
        <lane id=":n16_3_0" index="0" allow="ship" speed="8.00" length="81.61" width="50.00" shape="17295.58,16778.82 17291.04,16787.97 17288.14,16804.40 17286.88,16828.10 17287.25,16859.07"/>
    </edge>
    <edge id=":n16_4" function="internal">
        <lane id=":n16_4_0" index="0" allow="ship" speed="8.00" length="113.58" width="50.00" shape="17295.58,16778.82 17279.49,16789.08 17247.14,16808.33 17214.59,16827.30 17197.91,16836.74"/>
    </edge>
    <edge id=":n16_5" function="internal">
        <lane id=":n16_5_0" index="0" allow="ship" speed="8.00" length="71.88" width="50.00" shape="17295.58,16778.82 17273.77,16782.84 17260.79,16778.30 17256.63,16765.19 17261.30,16743.50"/>
    </edge>
    <edge id=":n16_6" function="internal">
        <lane id=":n16_6_0" index="0" allow="ship" speed="8.00" length="97.69" width="50.00" shape="17178.21,16794.85 17192.56,16786.33 17220.07,16769.61 17247.43,16752.67 17261.30,16743.50"/>
    </edge>
    <edge id=":n16_7" function="internal">
        <lane id=":n16_7_0" index="0" allow="ship" speed="8.00" length="126.55" width="50.00" shape="17178.21,16794.85 17287.25,16859.07"/>
    </edge>
    <edge id=":n16_8" function="internal">
        <lane id=":n16_8_0" index="0" allow="ship" speed="8.00" length="67.60" width="50.00" shape="17178.21,16794.85 17198.85,16797.94 17209.01,16805.95 17208.69,16818.88 17197.91,16836.74"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="176.25" width="12.85" shape="17474.23,23731.80 17466.88,23703.88 17450.57,23646.98 17433.92,23590.15 17425.54,23562.43"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="177.03" width="50.00" shape="17474.23,23731.80 17468.11,23554.88"/>
    </edge>
    <edge id=":n17_2" function="internal">
        <lane id=":n17_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17474.23,23731.80 17486.74,23713.06 17499.24,23706.82 17511.74,23713.08 17524.23,23731.83"/>
    </edge>
    <edge id=":n17_3" function="internal">
        <lane id=":n17_3_0" index="0" allow="ship" speed="8.00" length="178.78" width="50.00" shape="17518.08,23553.16 17524.23,23731.83"/>
    </edge>
    <edge id=":n17_4" function="internal">
        <lane id=":n17_4_0" index="0" allow="ship" speed="8.00" length="93.01" width="12.85" shape="17518.08,23553.16 17425.54,23562.43"/>
    </edge>
    <edge id=":n17_5" function="internal">
        <lane id=":n17_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17518.08,23553.16 17506.24,23572.33 17493.96,23579.01 17481.25,23573.19 17468.11,23554.88"/>
    </edge>
    <edge id=":n17_6" function="internal">
        <lane id=":n17_6_0" index="0" allow="ship" speed="8.00" length="98.27" width="50.00" shape="17435.78,23558.39 17451.10,23590.95 17461.60,23601.21 17467.27,23589.19 17468.11,23554.88"/>
    </edge>
    <edge id=":n17_7" function="internal">
        <lane id=":n17_7_0" index="0" allow="ship" speed="8.00" length="194.71" width="50.00" shape="17435.78,23558.39 17450.40,23586.74 17480.71,23644.97 17510.68,23703.27 17524.23,23731.83"/>
    </edge>
    <edge id=":n17_8" function="internal">
        <lane id=":n17_8_0" index="0" allow="ship" speed="6.96" length="16.08" width="12.85" shape="17435.78,23558.39 17434.74,23563.24 17432.68,23565.53 17429.61,23565.26 17425.54,23562.43"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="19.44" width="50.00" shape="14138.86,19182.26 14120.02,19187.04"/>
    </edge>
    <edge id=":n18_1" function="internal">
        <lane id=":n18_1_0" index="0" allow="ship" speed="7.32" length="18.73" width="12.85" shape="14138.86,19182.26 14138.90,19176.48 14140.70,19173.38 14144.26,19172.97 14149.58,19175.23"/>
    </edge>
    <edge id=":n18_2" function="internal">
        <lane id=":n18_2_0" index="0" allow="ship" speed="8.00" length="18.93" width="12.85" shape="14163.25,19162.14 14149.58,19175.23"/>
    </edge>
    <edge id=":n18_3" function="internal">
        <lane id=":n18_3_0" index="0" allow="ship" speed="8.00" length="72.87" width="50.00" shape="14163.25,19162.14 14161.78,19184.58 14154.09,19196.21 14140.16,19197.03 14120.02,19187.04"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="7.64" width="34.69" shape="10283.25,23976.66 10290.69,23974.89"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="72.98" width="50.00" shape="10283.25,23976.66 10293.12,23956.41 10304.66,23948.54 10317.88,23953.06 10332.78,23969.95"/>
    </edge>
    <edge id=":n19_2" function="internal">
        <lane id=":n19_2_0" index="0" allow="ship" speed="8.00" length="9.76" width="50.00" shape="10324.08,23965.53 10332.78,23969.95"/>
    </edge>
    <edge id=":n19_3" function="internal">
        <lane id=":n19_3_0" index="0" allow="ship" speed="8.00" length="50.64" width="34.69" shape="10324.08,23965.53 10319.24,23980.39 10312.06,23986.90 10302.55,23985.07 10290.69,23974.89"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="30.99" width="50.00" shape="10816.29,3148.37 10808.15,3147.63 10801.00,3149.25 10794.84,3153.21 10789.66,3159.53"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10816.29,3148.37 10800.69,3132.11 10797.30,3118.55 10806.12,3107.70 10827.13,3099.57"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="ship" speed="8.00" length="92.91" width="50.00" shape="10747.51,3133.19 10762.88,3114.15 10781.27,3102.20 10802.68,3097.34 10827.13,3099.57"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="ship" speed="8.00" length="72.58" width="50.00" shape="10747.51,3133.19 10767.93,3123.97 10781.76,3125.29 10789.00,3137.14 10789.66,3159.53"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="139.32" width="50.00" shape="5499.01,20438.66 5496.98,20398.43 5507.94,20371.18 5532.92,20355.71 5572.90,20350.82"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="5499.01,20438.66 5508.11,20418.05 5519.36,20409.75 5532.74,20413.76 5548.27,20430.10"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" allow="ship" speed="8.00" length="45.59" width="50.00" shape="5572.90,20400.81 5560.22,20402.64 5551.88,20408.13 5547.90,20417.28 5548.27,20430.10"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="5572.90,20400.81 5554.15,20388.31 5547.91,20375.82 5554.15,20363.32 5572.90,20350.82"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="79.96" width="50.00" shape="6500.41,25854.76 6495.79,25867.83 6485.78,25891.99 6475.18,25915.87 6468.82,25928.13"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" allow="ship" speed="8.00" length="58.60" width="50.00" shape="6500.41,25854.76 6442.59,25864.27"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" allow="ship" speed="8.00" length="75.36" width="50.00" shape="6500.41,25854.76 6490.82,25875.95 6479.14,25884.41 6465.37,25880.13 6449.50,25863.13"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" allow="ship" speed="8.00" length="75.89" width="50.00" shape="6491.93,25856.15 6489.61,25869.74 6482.86,25892.89 6474.87,25915.66 6468.82,25928.13"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" allow="ship" speed="8.00" length="171.05" width="50.00" shape="6491.93,25856.15 6478.82,25796.46 6467.38,25777.73 6457.61,25799.95 6449.50,25863.13"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6491.93,25856.15 6482.64,25876.69 6471.32,25884.88 6457.97,25880.74 6442.59,25864.27"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" allow="ship" speed="8.00" length="31.15" width="50.00" shape="6433.46,25892.77 6438.53,25886.49 6441.75,25879.65 6443.10,25872.24 6442.59,25864.27"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" allow="ship" speed="8.00" length="33.85" width="50.00" shape="6433.46,25892.77 6437.40,25887.35 6442.64,25878.50 6447.31,25869.37 6449.50,25863.13"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6433.46,25892.77 6455.56,25888.36 6468.82,25892.77 6473.23,25906.03 6468.82,25928.13"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="8.00" length="71.44" width="50.00" shape="38349.30,20830.79 38367.65,20843.02 38373.77,20855.25 38367.65,20867.48 38349.30,20879.71"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="113.02" width="50.00" shape="29520.98,27127.74 29505.81,27116.19 29475.64,27093.95 29445.55,27071.63 29430.61,27059.88"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="96.48" width="50.00" shape="29520.98,27127.74 29515.85,27110.99 29511.19,27079.87 29508.90,27048.88 29510.91,27032.58"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="4.82" length="8.08" width="5.68" shape="29520.98,27127.74 29520.49,27125.29 29520.99,27123.82 29522.45,27123.34 29524.90,27123.83"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="66.93" width="5.68" shape="29538.07,27064.50 29524.67,27082.80 29518.00,27098.78 29518.08,27112.46 29524.90,27123.83"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="108.40" width="50.00" shape="29538.07,27064.50 29519.61,27067.60 29484.25,27067.32 29448.93,27064.48 29430.61,27059.88"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="8.00" length="61.22" width="50.00" shape="29538.07,27064.50 29519.31,27066.71 29508.53,27062.12 29505.73,27050.75 29510.91,27032.58"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" allow="ship" speed="8.00" length="47.66" width="50.00" shape="29469.66,27028.64 29479.25,27037.66 29489.32,27041.32 29499.87,27039.63 29510.91,27032.58"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" allow="ship" speed="8.00" length="110.06" width="5.68" shape="29469.66,27028.64 29479.11,27044.67 29497.12,27076.37 29515.21,27108.01 29524.90,27123.83"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="29469.66,27028.64 29471.61,27051.09 29465.75,27063.78 29452.09,27066.71 29430.61,27059.88"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="58.71" width="23.47" shape="17504.73,24058.34 17496.58,24042.79 17487.58,24037.86 17477.74,24043.55 17467.05,24059.87"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="89.53" width="50.00" shape="17504.73,24058.34 17499.26,24043.91 17488.90,24016.36 17478.87,23988.75 17474.36,23974.14"/>
    </edge>
    <edge id=":n24_2" function="internal">
        <lane id=":n24_2_0" index="0" allow="ship" speed="8.00" length="64.89" width="50.00" shape="17504.73,24058.34 17510.67,24039.22 17519.76,24030.75 17531.98,24032.94 17547.35,24045.77"/>
    </edge>
    <edge id=":n24_3" function="internal">
        <lane id=":n24_3_0" index="0" allow="ship" speed="8.00" length="75.33" width="50.00" shape="17524.10,23974.14 17527.53,23986.77 17535.19,24010.04 17543.11,24033.26 17547.35,24045.77"/>
    </edge>
    <edge id=":n24_4" function="internal">
        <lane id=":n24_4_0" index="0" allow="ship" speed="8.00" length="103.02" width="23.47" shape="17524.10,23974.14 17515.50,23989.02 17496.43,24017.21 17476.92,24045.30 17467.05,24059.87"/>
    </edge>
    <edge id=":n24_5" function="internal">
        <lane id=":n24_5_0" index="0" allow="ship" speed="8.00" length="72.63" width="50.00" shape="17524.10,23974.14 17511.66,23992.79 17499.23,23999.01 17486.80,23992.79 17474.36,23974.14"/>
    </edge>
    <edge id=":n24_6" function="internal">
        <lane id=":n24_6_0" index="0" allow="ship" speed="8.00" length="80.41" width="50.00" shape="17447.99,24050.07 17453.03,24037.01 17462.00,24012.29 17470.55,23987.48 17474.36,23974.14"/>
    </edge>
    <edge id=":n24_7" function="internal">
        <lane id=":n24_7_0" index="0" allow="ship" speed="8.00" length="99.45" width="50.00" shape="17447.99,24050.07 17547.35,24045.77"/>
    </edge>
    <edge id=":n24_8" function="internal">
        <lane id=":n24_8_0" index="0" allow="ship" speed="8.00" length="31.30" width="23.47" shape="17447.99,24050.07 17456.43,24045.37 17462.42,24045.44 17465.96,24050.27 17467.05,24059.87"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="10762.20,27861.00 10760.39,27848.31 10754.95,27839.25 10745.89,27833.81 10733.20,27832.00"/>
    </edge>
    <edge id=":n25_1" function="internal">
        <lane id=":n25_1_0" index="0" allow="ship" speed="8.00" length="106.65" width="50.00" shape="10762.20,27861.00 10764.94,27754.38"/>
    </edge>
    <edge id=":n25_2" function="internal">
        <lane id=":n25_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10762.20,27861.00 10774.70,27842.25 10787.20,27836.00 10799.70,27842.25 10812.20,27861.00"/>
    </edge>
    <edge id=":n25_3" function="internal">
        <lane id=":n25_3_0" index="0" allow="ship" speed="8.00" length="104.19" width="50.00" shape="10809.58,27756.84 10812.20,27861.00"/>
    </edge>
    <edge id=":n25_4" function="internal">
        <lane id=":n25_4_0" index="0" allow="ship" speed="8.00" length="107.90" width="50.00" shape="10809.58,27756.84 10799.09,27772.33 10774.90,27797.75 10748.95,27821.50 10733.20,27832.00"/>
    </edge>
    <edge id=":n25_5" function="internal">
        <lane id=":n25_5_0" index="0" allow="ship" speed="8.00" length="65.29" width="50.00" shape="10809.58,27756.84 10797.50,27772.97 10786.03,27777.93 10775.18,27771.73 10764.94,27754.38"/>
    </edge>
    <edge id=":n25_6" function="internal">
        <lane id=":n25_6_0" index="0" allow="ship" speed="8.00" length="47.42" width="50.00" shape="10733.20,27782.00 10746.55,27780.27 10756.28,27775.09 10762.42,27766.46 10764.94,27754.38"/>
    </edge>
    <edge id=":n25_7" function="internal">
        <lane id=":n25_7_0" index="0" allow="ship" speed="8.00" length="112.41" width="50.00" shape="10733.20,27782.00 10749.29,27793.09 10776.03,27818.16 10801.10,27844.90 10812.20,27861.00"/>
    </edge>
    <edge id=":n25_8" function="internal">
        <lane id=":n25_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10733.20,27782.00 10751.95,27794.50 10758.20,27807.00 10751.95,27819.50 10733.20,27832.00"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="ship" speed="8.00" length="17.66" width="20.44" shape="15806.38,34539.54 15806.12,34536.02 15808.73,34531.44 15811.35,34526.85 15811.12,34523.29"/>
    </edge>
    <edge id=":n26_1" function="internal">
        <lane id=":n26_1_0" index="0" allow="ship" speed="8.00" length="16.57" width="23.47" shape="15806.38,34539.54 15805.94,34536.19 15808.17,34531.97 15810.48,34527.68 15810.24,34524.15"/>
    </edge>
    <edge id=":n26_2" function="internal">
        <lane id=":n26_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="15806.38,34539.54 15801.96,34517.44 15806.39,34504.19 15819.65,34499.77 15841.74,34504.19"/>
    </edge>
    <edge id=":n26_3" function="internal">
        <lane id=":n26_3_0" index="0" allow="ship" speed="8.00" length="15.90" width="50.00" shape="15827.10,34507.79 15830.25,34508.35 15834.30,34506.10 15838.41,34503.80 15841.74,34504.19"/>
    </edge>
    <edge id=":n26_4" function="internal">
        <lane id=":n26_4_0" index="0" allow="ship" speed="8.00" length="22.26" width="20.44" shape="15827.10,34507.79 15811.12,34523.29"/>
    </edge>
    <edge id=":n26_5" function="internal">
        <lane id=":n26_5_0" index="0" allow="ship" speed="8.00" length="34.30" width="23.47" shape="15827.10,34507.79 15829.01,34518.20 15826.84,34524.40 15820.58,34526.38 15810.24,34524.15"/>
    </edge>
    <edge id=":n26_6" function="internal">
        <lane id=":n26_6_0" index="0" allow="ship" speed="8.00" length="17.53" width="50.00" shape="15825.71,34509.14 15829.23,34509.34 15833.74,34506.65 15838.25,34503.96 15841.74,34504.19"/>
    </edge>
    <edge id=":n26_7" function="internal">
        <lane id=":n26_7_0" index="0" allow="ship" speed="8.00" length="193.76" width="23.47" shape="15825.71,34509.14 15773.02,34459.89 15752.87,34445.98 15765.28,34467.39 15810.24,34524.15"/>
    </edge>
    <edge id=":n26_8" function="internal">
        <lane id=":n26_8_0" index="0" allow="ship" speed="8.00" length="29.68" width="20.44" shape="15825.71,34509.14 15827.36,34518.15 15825.49,34523.51 15820.07,34525.22 15811.12,34523.29"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" allow="ship" speed="8.00" length="76.47" width="50.00" shape="21869.71,28055.41 21834.41,28055.97 21810.43,28057.66 21797.77,28060.46 21796.43,28064.39"/>
    </edge>
    <edge id=":n27_1" function="internal">
        <lane id=":n27_1_0" index="0" allow="ship" speed="8.00" length="25.41" width="17.40" shape="21869.71,28055.41 21863.19,28051.06 21861.01,28046.71 21863.19,28042.36 21869.71,28038.01"/>
    </edge>
    <edge id=":n27_2" function="internal">
        <lane id=":n27_2_0" index="0" allow="ship" speed="8.00" length="38.35" width="17.40" shape="21832.45,28029.67 21839.09,28032.44 21850.56,28035.14 21862.29,28037.20 21869.71,28038.01"/>
    </edge>
    <edge id=":n27_3" function="internal">
        <lane id=":n27_3_0" index="0" allow="ship" speed="8.00" length="73.06" width="50.00" shape="21832.45,28029.67 21836.46,28051.86 21831.80,28065.04 21818.45,28069.22 21796.43,28064.39"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="29462.64,23960.37 29482.21,23949.19 29496.18,23949.19 29504.57,23960.37 29507.36,23982.73"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" allow="ship" speed="8.00" length="43.35" width="50.00" shape="28537.04,25942.91 28528.52,25934.86 28519.29,25931.13 28509.35,25931.72 28498.71,25936.63"/>
    </edge>
    <edge id=":n29_1" function="internal">
        <lane id=":n29_1_0" index="0" allow="ship" speed="8.00" length="98.53" width="50.00" shape="28537.04,25942.91 28531.57,25925.79 28525.14,25894.36 28520.32,25863.04 28519.70,25846.26"/>
    </edge>
    <edge id=":n29_2" function="internal">
        <lane id=":n29_2_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="28537.04,25942.91 28535.09,25920.46 28540.94,25907.77 28554.60,25904.84 28576.08,25911.67"/>
    </edge>
    <edge id=":n29_3" function="internal">
        <lane id=":n29_3_0" index="0" allow="ship" speed="8.00" length="47.01" width="50.00" shape="28564.42,25868.61 28561.86,25877.88 28562.95,25888.15 28567.69,25899.41 28576.08,25911.67"/>
    </edge>
    <edge id=":n29_4" function="internal">
        <lane id=":n29_4_0" index="0" allow="ship" speed="8.00" length="94.61" width="50.00" shape="28564.42,25868.61 28553.80,25880.75 28532.30,25903.28 28510.44,25925.49 28498.71,25936.63"/>
    </edge>
    <edge id=":n29_5" function="internal">
        <lane id=":n29_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="28564.42,25868.61 28544.86,25879.79 28530.88,25879.79 28522.50,25868.61 28519.70,25846.26"/>
    </edge>
    <edge id=":n29_6" function="internal">
        <lane id=":n29_6_0" index="0" allow="ship" speed="8.00" length="68.17" width="50.00" shape="28471.67,25894.57 28480.64,25886.51 28496.43,25871.07 28511.85,25855.31 28519.70,25846.26"/>
    </edge>
    <edge id=":n29_7" function="internal">
        <lane id=":n29_7_0" index="0" allow="ship" speed="8.00" length="106.44" width="50.00" shape="28471.67,25894.57 28490.36,25894.24 28524.60,25898.72 28558.47,25905.40 28576.08,25911.67"/>
    </edge>
    <edge id=":n29_8" function="internal">
        <lane id=":n29_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="28471.67,25894.57 28494.20,25894.94 28506.22,25902.08 28507.72,25915.97 28498.71,25936.63"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="133.02" width="50.00" shape="7030.37,8252.33 7082.28,8129.86"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7030.37,8252.33 7024.49,8230.58 7028.01,8217.06 7040.95,8211.77 7063.29,8214.71"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="78.44" width="50.00" shape="7080.71,8170.84 7055.26,8174.43 7043.87,8182.94 7046.55,8196.36 7063.29,8214.71"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="59.89" width="50.00" shape="7080.71,8170.84 7065.74,8160.01 7061.00,8149.57 7066.52,8139.52 7082.28,8129.86"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" allow="ship" speed="8.00" length="149.42" width="50.00" shape="4679.30,27832.00 4529.88,27831.99"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" allow="ship" speed="8.00" length="141.64" width="50.00" shape="4679.30,27832.00 4625.10,27701.14"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4679.30,27832.00 4660.55,27819.50 4654.30,27807.00 4660.55,27794.50 4679.30,27782.00"/>
    </edge>
    <edge id=":n30_3" function="internal">
        <lane id=":n30_3_0" index="0" allow="ship" speed="8.00" length="79.71" width="50.00" shape="4660.45,27736.49 4644.57,27756.40 4642.41,27770.62 4653.99,27779.15 4679.30,27782.00"/>
    </edge>
    <edge id=":n30_4" function="internal">
        <lane id=":n30_4_0" index="0" allow="ship" speed="8.00" length="161.77" width="50.00" shape="4660.45,27736.49 4529.88,27831.99"/>
    </edge>
    <edge id=":n30_5" function="internal">
        <lane id=":n30_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4660.45,27736.49 4638.36,27740.91 4625.10,27736.49 4620.68,27723.23 4625.10,27701.14"/>
    </edge>
    <edge id=":n30_6" function="internal">
        <lane id=":n30_6_0" index="0" allow="ship" speed="8.00" length="124.99" width="50.00" shape="4529.88,27782.00 4546.37,27769.86 4578.04,27742.89 4609.43,27715.26 4625.10,27701.14"/>
    </edge>
    <edge id=":n30_7" function="internal">
        <lane id=":n30_7_0" index="0" allow="ship" speed="8.00" length="149.42" width="50.00" shape="4529.88,27782.00 4679.30,27782.00"/>
    </edge>
    <edge id=":n30_8" function="internal">
        <lane id=":n30_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4529.88,27782.00 4548.63,27794.50 4554.88,27807.00 4548.63,27819.50 4529.88,27831.99"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" allow="ship" speed="8.00" length="46.63" width="17.40" shape="25155.90,28088.87 25152.74,28074.23 25147.37,28063.78 25139.77,28057.50 25129.95,28055.41"/>
    </edge>
    <edge id=":n31_1" function="internal">
        <lane id=":n31_1_0" index="0" allow="ship" speed="8.00" length="77.61" width="50.00" shape="25155.90,28088.87 25157.78,28073.84 25163.31,28049.17 25169.89,28025.61 25174.91,28013.92"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" allow="ship" speed="8.00" length="55.65" width="38.48" shape="25155.90,28088.87 25163.77,28073.60 25172.70,28067.80 25182.70,28071.47 25193.76,28084.60"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" allow="ship" speed="8.00" length="31.26" width="38.48" shape="25201.94,28055.98 25197.44,28060.33 25194.58,28066.55 25193.35,28074.64 25193.76,28084.60"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" allow="ship" speed="8.00" length="72.07" width="17.40" shape="25201.94,28055.98 25189.62,28057.03 25166.24,28056.71 25142.72,28055.88 25129.95,28055.41"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="25201.94,28055.98 25179.41,28055.60 25167.40,28048.47 25165.90,28034.57 25174.91,28013.92"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" allow="ship" speed="8.00" length="51.09" width="50.00" shape="25129.95,28038.01 25138.49,28034.63 25152.73,28026.98 25166.81,28018.82 25174.91,28013.92"/>
    </edge>
    <edge id=":n31_7" function="internal">
        <lane id=":n31_7_0" index="0" allow="ship" speed="8.00" length="79.73" width="38.48" shape="25129.95,28038.01 25143.54,28044.18 25164.86,28058.36 25184.67,28074.00 25193.76,28084.60"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" allow="ship" speed="8.00" length="25.41" width="17.40" shape="25129.95,28038.01 25136.47,28042.36 25138.65,28046.71 25136.47,28051.06 25129.95,28055.41"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" allow="ship" speed="4.87" length="8.30" width="5.68" shape="32123.88,32359.58 32124.38,32362.09 32123.88,32363.60 32122.38,32364.10 32119.87,32363.60"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" allow="ship" speed="8.00" length="72.92" width="50.00" shape="4075.16,27831.96 4056.44,27819.48 4050.20,27807.00 4056.44,27794.51 4075.16,27782.03"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" allow="ship" speed="8.00" length="50.53" width="50.00" shape="10841.18,28551.14 10825.35,28552.50 10813.12,28556.59 10804.50,28563.40 10799.50,28572.93"/>
    </edge>
    <edge id=":n34_1" function="internal">
        <lane id=":n34_1_0" index="0" allow="ship" speed="8.00" length="112.38" width="50.00" shape="10841.18,28551.14 10825.09,28540.05 10798.36,28514.98 10773.30,28488.24 10762.21,28472.14"/>
    </edge>
    <edge id=":n34_2" function="internal">
        <lane id=":n34_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10841.18,28551.14 10822.43,28538.64 10816.18,28526.14 10822.43,28513.64 10841.18,28501.14"/>
    </edge>
    <edge id=":n34_3" function="internal">
        <lane id=":n34_3_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="10812.18,28472.14 10813.99,28484.83 10819.43,28493.89 10828.49,28499.33 10841.18,28501.14"/>
    </edge>
    <edge id=":n34_4" function="internal">
        <lane id=":n34_4_0" index="0" allow="ship" speed="8.00" length="101.59" width="50.00" shape="10812.18,28472.14 10810.40,28489.32 10806.37,28522.61 10802.07,28555.86 10799.50,28572.93"/>
    </edge>
    <edge id=":n34_5" function="internal">
        <lane id=":n34_5_0" index="0" allow="ship" speed="8.00" length="72.98" width="50.00" shape="10812.18,28472.14 10799.69,28490.88 10787.20,28497.13 10774.70,28490.88 10762.21,28472.14"/>
    </edge>
    <edge id=":n34_6" function="internal">
        <lane id=":n34_6_0" index="0" allow="ship" speed="8.00" length="87.34" width="50.00" shape="10751.53,28558.82 10753.79,28543.95 10757.40,28515.56 10760.74,28487.12 10762.21,28472.14"/>
    </edge>
    <edge id=":n34_7" function="internal">
        <lane id=":n34_7_0" index="0" allow="ship" speed="8.00" length="107.03" width="50.00" shape="10751.53,28558.82 10765.18,28546.76 10793.82,28527.27 10823.72,28509.14 10841.18,28501.14"/>
    </edge>
    <edge id=":n34_8" function="internal">
        <lane id=":n34_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10751.53,28558.82 10768.81,28544.36 10782.57,28541.89 10792.79,28551.41 10799.50,28572.93"/>
    </edge>
    <edge id=":n35_0" function="internal">
        <lane id=":n35_0_0" index="0" allow="ship" speed="8.00" length="56.18" width="38.48" shape="24948.50,34991.91 24943.94,35008.64 24936.34,35016.24 24925.69,35014.72 24912.01,35004.08"/>
    </edge>
    <edge id=":n36_0" function="internal">
        <lane id=":n36_0_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="12704.92,28501.14 12723.67,28513.64 12729.92,28526.14 12723.67,28538.64 12704.92,28551.14"/>
    </edge>
    <edge id=":n37_0" function="internal">
        <lane id=":n37_0_0" index="0" allow="ship" speed="8.00" length="5.60" width="50.00" shape="9614.19,32602.97 9613.73,32604.57 9613.47,32605.68 9613.33,32606.81 9613.22,32608.47"/>
    </edge>
    <edge id=":n37_1" function="internal">
        <lane id=":n37_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9614.19,32602.97 9596.91,32617.43 9583.15,32619.90 9572.92,32610.38 9566.22,32588.86"/>
    </edge>
    <edge id=":n37_2" function="internal">
        <lane id=":n37_2_0" index="0" allow="ship" speed="8.00" length="16.76" width="50.00" shape="9563.32,32605.35 9563.70,32601.34 9564.36,32597.03 9565.22,32592.76 9566.22,32588.86"/>
    </edge>
    <edge id=":n37_3" function="internal">
        <lane id=":n37_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9563.32,32605.35 9576.96,32587.41 9589.83,32581.96 9601.91,32588.97 9613.22,32608.47"/>
    </edge>
    <edge id=":n38_0" function="internal">
        <lane id=":n38_0_0" index="0" allow="ship" speed="8.00" length="112.72" width="50.00" shape="9323.91,36490.75 9327.52,36378.08"/>
    </edge>
    <edge id=":n38_1" function="internal">
        <lane id=":n38_1_0" index="0" allow="ship" speed="8.00" length="114.69" width="50.00" shape="9323.91,36490.75 9335.50,36474.65 9361.68,36447.92 9389.53,36422.85 9406.13,36411.75"/>
    </edge>
    <edge id=":n38_2" function="internal">
        <lane id=":n38_2_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="9323.91,36490.75 9336.41,36472.00 9348.91,36465.75 9361.40,36472.00 9373.90,36490.75"/>
    </edge>
    <edge id=":n38_3" function="internal">
        <lane id=":n38_3_0" index="0" allow="ship" speed="8.00" length="49.40" width="50.00" shape="9406.13,36461.75 9392.03,36463.57 9381.96,36469.00 9375.91,36478.06 9373.90,36490.75"/>
    </edge>
    <edge id=":n38_4" function="internal">
        <lane id=":n38_4_0" index="0" allow="ship" speed="8.00" length="115.51" width="50.00" shape="9406.13,36461.75 9390.02,36449.93 9363.28,36423.24 9338.32,36394.90 9327.52,36378.08"/>
    </edge>
    <edge id=":n38_5" function="internal">
        <lane id=":n38_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9406.13,36461.75 9387.38,36449.25 9381.13,36436.75 9387.38,36424.25 9406.13,36411.75"/>
    </edge>
    <edge id=":n38_6" function="internal">
        <lane id=":n38_6_0" index="0" allow="ship" speed="8.00" length="48.51" width="50.00" shape="9377.42,36381.20 9378.50,36394.57 9383.64,36404.12 9392.85,36409.84 9406.13,36411.75"/>
    </edge>
    <edge id=":n38_7" function="internal">
        <lane id=":n38_7_0" index="0" allow="ship" speed="8.00" length="109.61" width="50.00" shape="9377.42,36381.20 9373.90,36490.75"/>
    </edge>
    <edge id=":n38_8" function="internal">
        <lane id=":n38_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9377.42,36381.20 9363.78,36399.13 9350.91,36404.59 9338.83,36397.58 9327.52,36378.08"/>
    </edge>
    <edge id=":n39_0" function="internal">
        <lane id=":n39_0_0" index="0" allow="ship" speed="8.00" length="9.72" width="50.00" shape="13423.41,36471.44 13424.22,36461.75"/>
    </edge>
    <edge id=":n39_1" function="internal">
        <lane id=":n39_1_0" index="0" allow="ship" speed="8.00" length="85.01" width="20.44" shape="13423.41,36471.44 13424.63,36458.25 13430.97,36431.94 13438.89,36404.90 13444.88,36389.51"/>
    </edge>
    <edge id=":n39_2" function="internal">
        <lane id=":n39_2_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="13423.41,36471.44 13418.99,36449.35 13423.41,36436.09 13436.67,36431.68 13458.76,36436.10"/>
    </edge>
    <edge id=":n39_3" function="internal">
        <lane id=":n39_3_0" index="0" allow="ship" speed="8.00" length="38.37" width="50.00" shape="13461.30,36401.08 13455.37,36411.58 13452.97,36420.91 13454.10,36429.09 13458.76,36436.10"/>
    </edge>
    <edge id=":n39_4" function="internal">
        <lane id=":n39_4_0" index="0" allow="ship" speed="8.00" length="71.11" width="50.00" shape="13461.30,36401.08 13453.50,36413.64 13441.21,36434.16 13429.70,36453.30 13424.22,36461.75"/>
    </edge>
    <edge id=":n39_5" function="internal">
        <lane id=":n39_5_0" index="0" allow="ship" speed="8.00" length="29.33" width="20.44" shape="13461.30,36401.08 13452.85,36404.34 13447.30,36403.50 13444.64,36398.56 13444.88,36389.51"/>
    </edge>
    <edge id=":n39_6" function="internal">
        <lane id=":n39_6_0" index="0" allow="ship" speed="8.00" length="30.75" width="20.44" shape="13424.22,36411.75 13427.38,36410.36 13431.87,36406.19 13437.71,36399.24 13444.88,36389.51"/>
    </edge>
    <edge id=":n39_7" function="internal">
        <lane id=":n39_7_0" index="0" allow="ship" speed="8.00" length="42.39" width="50.00" shape="13424.22,36411.75 13430.09,36414.67 13440.34,36421.57 13451.17,36429.64 13458.76,36436.10"/>
    </edge>
    <edge id=":n39_8" function="internal">
        <lane id=":n39_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13424.22,36411.75 13442.97,36424.25 13449.22,36436.75 13442.97,36449.25 13424.22,36461.75"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="38.23" width="50.00" shape="13931.11,8384.06 13928.03,8390.74 13922.31,8401.02 13916.18,8411.06 13911.88,8417.02"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13931.11,8384.06 13914.04,8398.78 13900.33,8401.46 13889.96,8392.09 13882.93,8370.68"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" allow="ship" speed="8.00" length="12.89" width="50.00" shape="13876.52,8381.66 13878.83,8379.13 13880.55,8376.65 13881.86,8373.93 13882.93,8370.68"/>
    </edge>
    <edge id=":n4_3" function="internal">
        <lane id=":n4_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13876.52,8381.66 13898.62,8377.24 13911.88,8381.66 13916.30,8394.92 13911.88,8417.02"/>
    </edge>
    <edge id=":n40_0" function="internal">
        <lane id=":n40_0_0" index="0" allow="ship" speed="8.00" length="82.69" width="50.00" shape="16125.77,34762.46 16111.48,34765.33 16084.64,34771.39 16058.08,34776.79 16044.61,34777.67"/>
    </edge>
    <edge id=":n40_1" function="internal">
        <lane id=":n40_1_0" index="0" allow="ship" speed="5.56" length="10.85" width="7.43" shape="16125.77,34762.46 16122.98,34760.60 16122.05,34758.74 16122.98,34756.89 16125.77,34755.03"/>
    </edge>
    <edge id=":n40_2" function="internal">
        <lane id=":n40_2_0" index="0" allow="ship" speed="8.00" length="48.67" width="7.43" shape="16079.87,34742.41 16087.46,34747.93 16097.65,34751.88 16110.42,34754.24 16125.77,34755.03"/>
    </edge>
    <edge id=":n40_3" function="internal">
        <lane id=":n40_3_0" index="0" allow="ship" speed="8.00" length="72.82" width="50.00" shape="16079.87,34742.41 16084.27,34764.45 16079.87,34777.67 16066.64,34782.08 16044.61,34777.67"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" allow="ship" speed="5.56" length="10.85" width="7.43" shape="16540.40,34755.03 16543.18,34756.89 16544.11,34758.74 16543.18,34760.60 16540.40,34762.46"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" allow="ship" speed="8.00" length="52.77" width="50.00" shape="9339.53,36962.82 9333.74,36953.36 9324.38,36946.59 9311.44,36942.54 9294.93,36941.18"/>
    </edge>
    <edge id=":n42_1" function="internal">
        <lane id=":n42_1_0" index="0" allow="ship" speed="8.00" length="101.86" width="50.00" shape="9339.53,36962.82 9336.36,36945.82 9331.08,36912.62 9326.13,36879.36 9323.93,36862.18"/>
    </edge>
    <edge id=":n42_2" function="internal">
        <lane id=":n42_2_0" index="0" allow="ship" speed="8.00" length="69.01" width="50.00" shape="9339.53,36962.82 9345.83,36942.48 9355.48,36933.46 9368.48,36935.77 9384.84,36949.41"/>
    </edge>
    <edge id=":n42_3" function="internal">
        <lane id=":n42_3_0" index="0" allow="ship" speed="8.00" length="87.93" width="50.00" shape="9373.87,36862.18 9375.39,36877.24 9378.82,36905.87 9382.53,36934.46 9384.84,36949.41"/>
    </edge>
    <edge id=":n42_4" function="internal">
        <lane id=":n42_4_0" index="0" allow="ship" speed="8.00" length="112.37" width="50.00" shape="9373.87,36862.18 9362.79,36878.27 9337.74,36905.01 9311.02,36930.09 9294.93,36941.18"/>
    </edge>
    <edge id=":n42_5" function="internal">
        <lane id=":n42_5_0" index="0" allow="ship" speed="8.00" length="72.93" width="50.00" shape="9373.87,36862.18 9361.39,36880.91 9348.91,36887.15 9336.42,36880.91 9323.93,36862.18"/>
    </edge>
    <edge id=":n42_6" function="internal">
        <lane id=":n42_6_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="9294.93,36891.18 9307.62,36889.37 9316.68,36883.93 9322.12,36874.87 9323.93,36862.18"/>
    </edge>
    <edge id=":n42_7" function="internal">
        <lane id=":n42_7_0" index="0" allow="ship" speed="8.00" length="107.54" width="50.00" shape="9294.93,36891.18 9312.43,36899.26 9342.41,36917.58 9371.13,36937.25 9384.84,36949.41"/>
    </edge>
    <edge id=":n42_8" function="internal">
        <lane id=":n42_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9294.93,36891.18 9313.68,36903.68 9319.93,36916.18 9313.68,36928.68 9294.93,36941.18"/>
    </edge>
    <edge id=":n43_0" function="internal">
        <lane id=":n43_0_0" index="0" allow="ship" speed="8.00" length="24.03" width="50.00" shape="13659.67,36702.36 13655.25,36699.71 13649.63,36695.79 13644.18,36691.62 13640.29,36688.23"/>
    </edge>
    <edge id=":n43_1" function="internal">
        <lane id=":n43_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13659.67,36702.36 13648.49,36682.80 13648.49,36668.82 13659.67,36660.44 13682.03,36657.64"/>
    </edge>
    <edge id=":n43_2" function="internal">
        <lane id=":n43_2_0" index="0" allow="ship" speed="8.00" length="8.07" width="50.00" shape="13675.54,36652.96 13677.25,36654.64 13678.51,36655.69 13679.91,36656.56 13682.03,36657.64"/>
    </edge>
    <edge id=":n43_3" function="internal">
        <lane id=":n43_3_0" index="0" allow="ship" speed="8.00" length="72.83" width="50.00" shape="13675.54,36652.96 13679.95,36675.00 13675.55,36688.23 13662.32,36692.64 13640.29,36688.23"/>
    </edge>
    <edge id=":n44_0" function="internal">
        <lane id=":n44_0_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="14633.82,37133.54 14645.00,37153.11 14645.00,37167.08 14633.82,37175.46 14611.47,37178.25"/>
    </edge>
    <edge id=":n45_0" function="internal">
        <lane id=":n45_0_0" index="0" allow="ship" speed="8.00" length="28.71" width="19.66" shape="0.00,36926.01 -7.37,36921.10 -9.83,36916.18 -7.37,36911.27 -0.00,36906.35"/>
    </edge>
    <edge id=":n46_0" function="internal">
        <lane id=":n46_0_0" index="0" allow="ship" speed="8.00" length="7.72" width="19.66" shape="238.52,36928.89 237.00,36927.63 235.34,36926.73 233.53,36926.19 231.56,36926.01"/>
    </edge>
    <edge id=":n46_1" function="internal">
        <lane id=":n46_1_0" index="0" allow="ship" speed="8.00" length="28.71" width="19.66" shape="238.52,36928.89 236.78,36920.20 238.52,36914.98 243.73,36913.25 252.42,36914.98"/>
    </edge>
    <edge id=":n46_2" function="internal">
        <lane id=":n46_2_0" index="0" allow="ship" speed="8.00" length="22.82" width="19.66" shape="231.56,36906.36 236.43,36907.21 242.54,36909.35 248.37,36912.15 252.42,36914.98"/>
    </edge>
    <edge id=":n46_3" function="internal">
        <lane id=":n46_3_0" index="0" allow="ship" speed="8.00" length="28.69" width="19.66" shape="231.56,36906.36 238.93,36911.27 241.39,36916.18 238.93,36921.09 231.56,36926.01"/>
    </edge>
    <edge id=":n47_0" function="internal">
        <lane id=":n47_0_0" index="0" allow="ship" speed="8.00" length="15.95" width="19.66" shape="466.23,37177.17 471.90,37162.27"/>
    </edge>
    <edge id=":n47_1" function="internal">
        <lane id=":n47_1_0" index="0" allow="ship" speed="8.00" length="72.96" width="50.00" shape="466.23,37177.17 458.50,37156.02 460.85,37142.26 473.27,37135.87 495.76,37136.87"/>
    </edge>
    <edge id=":n47_2" function="internal">
        <lane id=":n47_2_0" index="0" allow="ship" speed="8.00" length="15.21" width="50.00" shape="485.80,37148.37 495.76,37136.87"/>
    </edge>
    <edge id=":n47_3" function="internal">
        <lane id=":n47_3_0" index="0" allow="ship" speed="8.00" length="28.70" width="19.66" shape="485.80,37148.37 487.53,37157.05 485.80,37162.27 480.59,37164.00 471.90,37162.27"/>
    </edge>
    <edge id=":n48_0" function="internal">
        <lane id=":n48_0_0" index="0" allow="ship" speed="8.00" length="7.93" width="50.00" shape="6480.29,36941.18 6477.94,36941.20 6476.33,36941.34 6474.76,36941.71 6472.52,36942.42"/>
    </edge>
    <edge id=":n48_1" function="internal">
        <lane id=":n48_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="6480.29,36941.18 6461.54,36928.68 6455.29,36916.18 6461.54,36903.68 6480.29,36891.18"/>
    </edge>
    <edge id=":n48_2" function="internal">
        <lane id=":n48_2_0" index="0" allow="ship" speed="8.00" length="23.65" width="50.00" shape="6456.99,36894.99 6461.93,36893.71 6468.54,36892.48 6475.21,36891.55 6480.29,36891.18"/>
    </edge>
    <edge id=":n48_3" function="internal">
        <lane id=":n48_3_0" index="0" allow="ship" speed="8.00" length="72.89" width="50.00" shape="6456.99,36894.99 6478.66,36901.02 6488.47,36910.94 6486.43,36924.74 6472.52,36942.42"/>
    </edge>
    <edge id=":n49_0" function="internal">
        <lane id=":n49_0_0" index="0" allow="ship" speed="8.00" length="6.00" width="50.00" shape="10044.92,41002.52 10044.54,41000.78 10044.25,40999.59 10043.85,40998.44 10043.15,40996.80"/>
    </edge>
    <edge id=":n49_1" function="internal">
        <lane id=":n49_1_0" index="0" allow="ship" speed="8.00" length="72.62" width="50.00" shape="10044.92,41002.52 10053.88,40981.98 10065.02,40973.67 10078.36,40977.60 10093.87,40993.77"/>
    </edge>
    <edge id=":n49_2" function="internal">
        <lane id=":n49_2_0" index="0" allow="ship" speed="8.00" length="17.93" width="50.00" shape="10088.49,40976.73 10090.24,40980.54 10091.77,40985.04 10093.00,40989.64 10093.87,40993.77"/>
    </edge>
    <edge id=":n49_3" function="internal">
        <lane id=":n49_3_0" index="0" allow="ship" speed="8.00" length="72.41" width="50.00" shape="10088.49,40976.73 10084.68,40998.75 10075.86,41009.43 10062.01,41008.79 10043.15,40996.80"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="85.12" width="50.00" shape="10840.60,11488.30 10831.43,11499.79 10814.54,11521.96 10797.88,11544.30 10789.41,11556.30"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="108.60" width="50.00" shape="10840.60,11488.30 10822.03,11492.33 10786.81,11494.65 10751.51,11494.68 10732.71,11491.89"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10840.60,11488.30 10818.50,11492.72 10805.24,11488.30 10800.82,11475.04 10805.24,11452.94"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="44.55" width="50.00" shape="10765.64,11454.26 10775.77,11460.88 10785.75,11462.86 10795.57,11460.22 10805.24,11452.94"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="105.26" width="50.00" shape="10765.64,11454.26 10772.70,11471.67 10781.42,11504.81 10788.20,11538.18 10789.41,11556.30"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10765.64,11454.26 10771.52,11476.02 10767.99,11489.54 10755.06,11494.83 10732.71,11491.89"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="47.65" width="50.00" shape="10746.24,11533.85 10749.22,11523.28 10747.95,11512.76 10742.45,11502.30 10732.71,11491.89"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="100.15" width="50.00" shape="10746.24,11533.85 10755.87,11519.81 10775.23,11493.03 10794.84,11466.44 10805.24,11452.94"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="71.06" width="50.00" shape="10746.24,11533.85 10765.45,11523.27 10779.05,11523.49 10787.03,11534.49 10789.41,11556.30"/>
    </edge>
    <edge id=":n50_0" function="internal">
        <lane id=":n50_0_0" index="0" allow="ship" speed="8.00" length="42.21" width="50.00" shape="11032.62,44638.09 11025.03,44630.17 11016.27,44626.05 11006.34,44625.74 10995.25,44629.23"/>
    </edge>
    <edge id=":n50_1" function="internal">
        <lane id=":n50_1_0" index="0" allow="ship" speed="8.00" length="98.37" width="50.00" shape="11032.62,44638.09 11024.94,44623.20 11010.75,44594.04 10996.84,44564.75 10990.01,44549.44"/>
    </edge>
    <edge id=":n50_2" function="internal">
        <lane id=":n50_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11032.62,44638.09 11031.90,44615.57 11038.44,44603.21 11052.24,44601.04 11073.31,44609.03"/>
    </edge>
    <edge id=":n50_3" function="internal">
        <lane id=":n50_3_0" index="0" allow="ship" speed="8.00" length="81.67" width="50.00" shape="11037.15,44535.82 11043.02,44548.70 11054.70,44572.69 11066.64,44596.54 11073.31,44609.03"/>
    </edge>
    <edge id=":n50_4" function="internal">
        <lane id=":n50_4_0" index="0" allow="ship" speed="8.00" length="103.01" width="50.00" shape="11037.15,44535.82 11032.85,44553.45 11020.21,44584.29 11005.57,44614.25 10995.25,44629.23"/>
    </edge>
    <edge id=":n50_5" function="internal">
        <lane id=":n50_5_0" index="0" allow="ship" speed="8.00" length="71.67" width="50.00" shape="11037.15,44535.82 11030.48,44556.90 11020.39,44566.20 11006.90,44563.72 10990.01,44549.44"/>
    </edge>
    <edge id=":n50_6" function="internal">
        <lane id=":n50_6_0" index="0" allow="ship" speed="8.00" length="41.82" width="50.00" shape="10974.30,44583.83 10983.77,44577.76 10989.54,44570.01 10991.62,44560.57 10990.01,44549.44"/>
    </edge>
    <edge id=":n50_7" function="internal">
        <lane id=":n50_7_0" index="0" allow="ship" speed="8.00" length="102.74" width="50.00" shape="10974.30,44583.83 10992.43,44585.24 11024.92,44592.44 11056.86,44601.64 11073.31,44609.03"/>
    </edge>
    <edge id=":n50_8" function="internal">
        <lane id=":n50_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10974.30,44583.83 10996.56,44587.32 11007.48,44596.05 11007.04,44610.02 10995.25,44629.23"/>
    </edge>
    <edge id=":n51_0" function="internal">
        <lane id=":n51_0_0" index="0" allow="ship" speed="5.25" length="9.61" width="6.58" shape="29003.25,42431.97 29002.67,42429.06 29003.25,42427.31 29004.99,42426.73 29007.90,42427.31"/>
    </edge>
    <edge id=":n52_0" function="internal">
        <lane id=":n52_0_0" index="0" allow="ship" speed="7.92" length="10.96" width="6.34" shape="28291.07,46033.74 28288.62,46032.45 28286.16,46032.24 28283.71,46033.09 28281.24,46035.01"/>
    </edge>
    <edge id=":n52_1" function="internal">
        <lane id=":n52_1_0" index="0" allow="ship" speed="8.00" length="20.38" width="6.58" shape="28291.07,46033.74 28288.27,46030.14 28286.79,46025.11 28286.70,46019.64 28288.10,46014.73"/>
    </edge>
    <edge id=":n52_2" function="internal">
        <lane id=":n52_2_0" index="0" allow="ship" speed="5.72" length="11.42" width="7.88" shape="28291.07,46033.74 28289.90,46030.41 28290.30,46028.26 28292.26,46027.29 28295.78,46027.50"/>
    </edge>
    <edge id=":n52_3" function="internal">
        <lane id=":n52_3_0" index="0" allow="ship" speed="7.93" length="11.00" width="7.88" shape="28293.94,46017.66 28292.91,46020.58 28292.87,46023.19 28293.83,46025.50 28295.78,46027.50"/>
    </edge>
    <edge id=":n52_4" function="internal">
        <lane id=":n52_4_0" index="0" allow="ship" speed="8.00" length="21.55" width="6.34" shape="28293.94,46017.66 28291.51,46021.76 28288.08,46026.69 28284.41,46031.44 28281.24,46035.01"/>
    </edge>
    <edge id=":n52_5" function="internal">
        <lane id=":n52_5_0" index="0" allow="ship" speed="5.23" length="9.55" width="6.58" shape="28293.94,46017.66 28291.38,46019.12 28289.55,46019.11 28288.45,46017.65 28288.10,46014.73"/>
    </edge>
    <edge id=":n52_6" function="internal">
        <lane id=":n52_6_0" index="0" allow="ship" speed="8.00" length="19.49" width="6.58" shape="28276.79,46030.55 28279.73,46027.21 28282.93,46022.98 28285.88,46018.58 28288.10,46014.73"/>
    </edge>
    <edge id=":n52_7" function="internal">
        <lane id=":n52_7_0" index="0" allow="ship" speed="8.00" length="20.42" width="7.88" shape="28276.79,46030.55 28281.03,46027.67 28286.28,46026.03 28291.53,46025.89 28295.78,46027.50"/>
    </edge>
    <edge id=":n52_8" function="internal">
        <lane id=":n52_8_0" index="0" allow="ship" speed="5.13" length="9.20" width="6.34" shape="28276.79,46030.55 28279.58,46030.00 28281.25,46030.56 28281.80,46032.23 28281.24,46035.01"/>
    </edge>
    <edge id=":n53_0" function="internal">
        <lane id=":n53_0_0" index="0" allow="ship" speed="8.00" length="44.12" width="30.21" shape="14847.25,43628.22 14854.81,43616.89 14862.36,43613.11 14869.91,43616.89 14877.46,43628.22"/>
    </edge>
    <edge id=":n54_0" function="internal">
        <lane id=":n54_0_0" index="0" allow="ship" speed="8.00" length="40.05" width="50.00" shape="14904.19,43853.74 14899.03,43859.17 14891.76,43869.19 14884.67,43879.45 14880.04,43885.61"/>
    </edge>
    <edge id=":n54_1" function="internal">
        <lane id=":n54_1_0" index="0" allow="ship" speed="8.00" length="66.12" width="30.21" shape="14904.19,43853.74 14891.94,43851.93 14872.75,43843.40 14855.05,43832.45 14847.28,43823.41"/>
    </edge>
    <edge id=":n54_2" function="internal">
        <lane id=":n54_2_0" index="0" allow="ship" speed="7.08" length="17.57" width="12.03" shape="14904.19,43853.74 14898.81,43853.07 14896.12,43851.05 14896.12,43847.69 14898.81,43842.98"/>
    </edge>
    <edge id=":n54_3" function="internal">
        <lane id=":n54_3_0" index="0" allow="ship" speed="8.00" length="37.94" width="12.03" shape="14877.44,43823.40 14878.77,43835.98 14882.78,43843.43 14889.46,43845.77 14898.81,43842.98"/>
    </edge>
    <edge id=":n54_4" function="internal">
        <lane id=":n54_4_0" index="0" allow="ship" speed="8.00" length="62.40" width="50.00" shape="14877.44,43823.40 14878.34,43834.73 14880.06,43855.06 14881.12,43875.10 14880.04,43885.61"/>
    </edge>
    <edge id=":n54_5" function="internal">
        <lane id=":n54_5_0" index="0" allow="ship" speed="8.00" length="44.05" width="30.21" shape="14877.44,43823.40 14869.90,43834.71 14862.36,43838.48 14854.82,43834.71 14847.28,43823.41"/>
    </edge>
    <edge id=":n54_6" function="internal">
        <lane id=":n54_6_0" index="0" allow="ship" speed="8.00" length="27.16" width="30.21" shape="14844.68,43850.25 14845.82,43847.60 14846.63,43842.24 14847.12,43834.18 14847.28,43823.41"/>
    </edge>
    <edge id=":n54_7" function="internal">
        <lane id=":n54_7_0" index="0" allow="ship" speed="8.00" length="54.70" width="12.03" shape="14844.68,43850.25 14854.00,43847.94 14871.40,43846.13 14888.96,43844.56 14898.81,43842.98"/>
    </edge>
    <edge id=":n54_8" function="internal">
        <lane id=":n54_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="14844.68,43850.25 14866.78,43845.84 14880.04,43850.26 14884.46,43863.51 14880.04,43885.61"/>
    </edge>
    <edge id=":n55_0" function="internal">
        <lane id=":n55_0_0" index="0" allow="ship" speed="7.08" length="17.57" width="12.03" shape="15339.16,43622.81 15344.54,43623.48 15347.23,43625.50 15347.23,43628.86 15344.54,43633.57"/>
    </edge>
    <edge id=":n56_0" function="internal">
        <lane id=":n56_0_0" index="0" allow="ship" speed="8.00" length="50.89" width="50.00" shape="14413.61,44402.71 14400.60,44394.83 14388.72,44392.22 14377.98,44394.87 14368.38,44402.79"/>
    </edge>
    <edge id=":n56_1" function="internal">
        <lane id=":n56_1_0" index="0" allow="ship" speed="8.00" length="115.64" width="50.00" shape="14413.61,44402.71 14408.72,44383.37 14405.29,44345.68 14404.35,44307.82 14406.95,44288.01"/>
    </edge>
    <edge id=":n56_2" function="internal">
        <lane id=":n56_2_0" index="0" allow="ship" speed="8.00" length="70.23" width="50.00" shape="14413.61,44402.71 14407.39,44381.95 14410.42,44368.85 14422.72,44363.43 14444.27,44365.66"/>
    </edge>
    <edge id=":n56_3" function="internal">
        <lane id=":n56_3_0" index="0" allow="ship" speed="8.00" length="49.42" width="50.00" shape="14442.28,44323.35 14434.06,44334.34 14431.65,44345.05 14435.05,44355.49 14444.27,44365.66"/>
    </edge>
    <edge id=":n56_4" function="internal">
        <lane id=":n56_4_0" index="0" allow="ship" speed="8.00" length="108.51" width="50.00" shape="14442.28,44323.35 14368.38,44402.79"/>
    </edge>
    <edge id=":n56_5" function="internal">
        <lane id=":n56_5_0" index="0" allow="ship" speed="8.00" length="72.98" width="50.00" shape="14442.28,44323.35 14420.20,44327.76 14406.95,44323.35 14402.53,44310.10 14406.95,44288.01"/>
    </edge>
    <edge id=":n56_6" function="internal">
        <lane id=":n56_6_0" index="0" allow="ship" speed="8.00" length="112.31" width="50.00" shape="14331.45,44371.16 14344.07,44357.03 14369.05,44329.46 14394.10,44301.95 14406.95,44288.01"/>
    </edge>
    <edge id=":n56_7" function="internal">
        <lane id=":n56_7_0" index="0" allow="ship" speed="8.00" length="113.64" width="50.00" shape="14331.45,44371.16 14350.47,44366.59 14387.39,44363.70 14424.54,44363.16 14444.27,44365.66"/>
    </edge>
    <edge id=":n56_8" function="internal">
        <lane id=":n56_8_0" index="0" allow="ship" speed="8.00" length="71.02" width="50.00" shape="14331.45,44371.16 14352.54,44365.22 14365.73,44368.51 14371.01,44381.04 14368.38,44402.79"/>
    </edge>
    <edge id=":n57_0" function="internal">
        <lane id=":n57_0_0" index="0" allow="ship" speed="8.00" length="59.67" width="50.00" shape="12200.49,46298.52 12197.53,46288.30 12190.81,46270.39 12183.55,46252.65 12178.96,46242.95"/>
    </edge>
    <edge id=":n57_1" function="internal">
        <lane id=":n57_1_0" index="0" allow="ship" speed="8.00" length="93.61" width="50.00" shape="12200.49,46298.52 12207.99,46284.31 12225.09,46259.65 12243.66,46235.61 12255.59,46223.28"/>
    </edge>
    <edge id=":n57_2" function="internal">
        <lane id=":n57_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12200.49,46298.52 12212.99,46279.77 12225.49,46273.52 12237.99,46279.77 12250.49,46298.52"/>
    </edge>
    <edge id=":n57_3" function="internal">
        <lane id=":n57_3_0" index="0" allow="ship" speed="8.00" length="42.85" width="50.00" shape="12275.99,46266.63 12264.83,46273.69 12256.86,46281.35 12252.08,46289.63 12250.49,46298.52"/>
    </edge>
    <edge id=":n57_4" function="internal">
        <lane id=":n57_4_0" index="0" allow="ship" speed="8.00" length="100.52" width="50.00" shape="12275.99,46266.63 12258.28,46265.68 12226.50,46259.04 12195.21,46250.28 12178.96,46242.95"/>
    </edge>
    <edge id=":n57_5" function="internal">
        <lane id=":n57_5_0" index="0" allow="ship" speed="8.00" length="69.97" width="50.00" shape="12275.99,46266.63 12254.63,46263.44 12244.11,46255.15 12244.43,46241.76 12255.59,46223.28"/>
    </edge>
    <edge id=":n57_6" function="internal">
        <lane id=":n57_6_0" index="0" allow="ship" speed="8.00" length="40.89" width="50.00" shape="12219.64,46213.89 12227.16,46221.86 12235.66,46226.09 12245.14,46226.56 12255.59,46223.28"/>
    </edge>
    <edge id=":n57_7" function="internal">
        <lane id=":n57_7_0" index="0" allow="ship" speed="8.00" length="90.12" width="50.00" shape="12219.64,46213.89 12225.69,46228.13 12236.16,46255.86 12246.08,46283.76 12250.49,46298.52"/>
    </edge>
    <edge id=":n57_8" function="internal">
        <lane id=":n57_8_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="12219.64,46213.89 12220.37,46236.41 12213.83,46248.76 12200.03,46250.94 12178.96,46242.95"/>
    </edge>
    <edge id=":n58_0" function="internal">
        <lane id=":n58_0_0" index="0" allow="ship" speed="8.00" length="81.57" width="50.00" shape="19720.17,48936.15 19706.19,48933.54 19679.77,48929.09 19653.54,48924.30 19640.13,48920.70"/>
    </edge>
    <edge id=":n58_1" function="internal">
        <lane id=":n58_1_0" index="0" allow="ship" speed="8.00" length="36.08" width="25.30" shape="19720.17,48936.15 19713.38,48927.33 19712.43,48920.49 19717.33,48915.63 19728.09,48912.74"/>
    </edge>
    <edge id=":n58_2" function="internal">
        <lane id=":n58_2_0" index="0" allow="ship" speed="8.00" length="62.12" width="25.30" shape="19673.38,48883.36 19682.85,48889.12 19700.37,48898.69 19718.07,48907.94 19728.09,48912.74"/>
    </edge>
    <edge id=":n58_3" function="internal">
        <lane id=":n58_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="19673.38,48883.36 19679.07,48905.17 19675.43,48918.66 19662.45,48923.84 19640.13,48920.70"/>
    </edge>
    <edge id=":n59_0" function="internal">
        <lane id=":n59_0_0" index="0" allow="ship" speed="8.00" length="114.57" width="50.00" shape="7903.83,46077.55 7896.89,46047.25 7900.99,46021.43 7916.13,46000.08 7942.32,45983.20"/>
    </edge>
    <edge id=":n59_1" function="internal">
        <lane id=":n59_1_0" index="0" allow="ship" speed="8.00" length="72.56" width="50.00" shape="7903.83,46077.55 7908.91,46055.74 7918.36,46045.56 7932.17,46047.01 7950.35,46060.08"/>
    </edge>
    <edge id=":n59_2" function="internal">
        <lane id=":n59_2_0" index="0" allow="ship" speed="8.00" length="38.22" width="50.00" shape="7963.28,46028.60 7954.56,46034.22 7949.50,46041.34 7948.09,46049.96 7950.35,46060.08"/>
    </edge>
    <edge id=":n59_3" function="internal">
        <lane id=":n59_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7963.28,46028.60 7941.01,46025.11 7930.10,46016.38 7930.54,46002.41 7942.32,45983.20"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="9803.36,13717.78 9801.55,13705.09 9796.12,13696.03 9787.05,13690.59 9774.37,13688.78"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="100.19" width="50.00" shape="9803.36,13717.78 9805.47,13700.85 9810.22,13668.14 9815.30,13635.49 9818.37,13618.74"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="72.93" width="50.00" shape="9803.36,13717.78 9815.85,13699.05 9828.33,13692.81 9840.82,13699.05 9853.30,13717.78"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="83.08" width="50.00" shape="9862.87,13635.26 9860.78,13649.47 9857.55,13676.44 9854.60,13703.45 9853.30,13717.78"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="103.85" width="50.00" shape="9862.87,13635.26 9849.43,13646.54 9821.18,13664.61 9791.66,13681.39 9774.37,13688.78"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="69.32" width="50.00" shape="9862.87,13635.26 9845.55,13647.82 9832.36,13649.25 9823.30,13639.55 9818.37,13618.74"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="51.37" width="50.00" shape="9774.37,13638.78 9790.83,13637.53 9803.66,13633.77 9812.84,13627.51 9818.37,13618.74"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="112.36" width="50.00" shape="9774.37,13638.78 9790.45,13649.88 9817.17,13674.95 9842.22,13701.68 9853.30,13717.78"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9774.37,13638.78 9793.11,13651.28 9799.36,13663.78 9793.11,13676.28 9774.37,13688.78"/>
    </edge>
    <edge id=":n60_0" function="internal">
        <lane id=":n60_0_0" index="0" allow="ship" speed="8.00" length="138.12" width="50.00" shape="10186.71,53481.55 10048.60,53483.12"/>
    </edge>
    <edge id=":n60_1" function="internal">
        <lane id=":n60_1_0" index="0" allow="ship" speed="8.00" length="134.65" width="50.00" shape="10186.71,53481.55 10140.63,53355.03"/>
    </edge>
    <edge id=":n60_2" function="internal">
        <lane id=":n60_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10186.71,53481.55 10167.96,53469.05 10161.71,53456.55 10167.96,53444.05 10186.71,53431.55"/>
    </edge>
    <edge id=":n60_3" function="internal">
        <lane id=":n60_3_0" index="0" allow="ship" speed="8.00" length="78.27" width="50.00" shape="10168.44,53385.19 10153.43,53405.47 10151.47,53419.96 10162.57,53428.65 10186.71,53431.55"/>
    </edge>
    <edge id=":n60_4" function="internal">
        <lane id=":n60_4_0" index="0" allow="ship" speed="8.00" length="154.81" width="50.00" shape="10168.44,53385.19 10148.98,53401.98 10109.11,53435.38 10068.95,53468.17 10048.60,53483.12"/>
    </edge>
    <edge id=":n60_5" function="internal">
        <lane id=":n60_5_0" index="0" allow="ship" speed="8.00" length="59.90" width="50.00" shape="10168.44,53385.19 10150.18,53388.07 10139.46,53384.01 10136.28,53373.00 10140.63,53355.03"/>
    </edge>
    <edge id=":n60_6" function="internal">
        <lane id=":n60_6_0" index="0" allow="ship" speed="8.00" length="123.79" width="50.00" shape="10044.77,53433.27 10061.33,53421.36 10093.20,53395.28 10124.81,53368.64 10140.63,53355.03"/>
    </edge>
    <edge id=":n60_7" function="internal">
        <lane id=":n60_7_0" index="0" allow="ship" speed="8.00" length="141.96" width="50.00" shape="10044.77,53433.27 10186.71,53431.55"/>
    </edge>
    <edge id=":n60_8" function="internal">
        <lane id=":n60_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="10044.77,53433.27 10064.42,53444.29 10071.61,53456.28 10066.34,53469.22 10048.60,53483.12"/>
    </edge>
    <edge id=":n61_0" function="internal">
        <lane id=":n61_0_0" index="0" allow="ship" speed="8.00" length="39.50" width="25.30" shape="25195.12,52484.72 25180.55,52494.73 25170.59,52502.12 25165.23,52506.88 25164.47,52509.00"/>
    </edge>
    <edge id=":n61_1" function="internal">
        <lane id=":n61_1_0" index="0" allow="ship" speed="5.09" length="8.96" width="6.34" shape="25195.12,52484.72 25192.35,52484.71 25190.86,52483.85 25190.66,52482.15 25191.73,52479.60"/>
    </edge>
    <edge id=":n61_2" function="internal">
        <lane id=":n61_2_0" index="0" allow="ship" speed="8.00" length="17.22" width="6.34" shape="25176.32,52486.63 25178.33,52486.68 25181.57,52485.53 25186.04,52483.17 25191.73,52479.60"/>
    </edge>
    <edge id=":n61_3" function="internal">
        <lane id=":n61_3_0" index="0" allow="ship" speed="8.00" length="36.98" width="25.30" shape="25176.32,52486.63 25181.75,52496.67 25181.58,52503.75 25175.82,52507.86 25164.47,52509.00"/>
    </edge>
    <edge id=":n62_0" function="internal">
        <lane id=":n62_0_0" index="0" allow="ship" speed="5.74" length="11.51" width="7.88" shape="31160.23,49858.03 31163.71,49857.34 31165.80,49858.03 31166.50,49860.12 31165.80,49863.61"/>
    </edge>
    <edge id=":n63_0" function="internal">
        <lane id=":n63_0_0" index="0" allow="ship" speed="8.00" length="8.30" width="50.00" shape="12200.95,49147.18 12200.68,49144.73 12200.55,49143.05 12200.50,49141.36 12200.49,49138.90"/>
    </edge>
    <edge id=":n63_1" function="internal">
        <lane id=":n63_1_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12200.95,49147.18 12211.30,49127.16 12223.03,49119.57 12236.15,49124.40 12250.64,49141.66"/>
    </edge>
    <edge id=":n63_2" function="internal">
        <lane id=":n63_2_0" index="0" allow="ship" speed="8.00" length="2.77" width="50.00" shape="12250.49,49138.90 12250.49,49139.72 12250.51,49140.28 12250.55,49140.84 12250.64,49141.66"/>
    </edge>
    <edge id=":n63_3" function="internal">
        <lane id=":n63_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12250.49,49138.90 12237.99,49157.65 12225.49,49163.89 12212.99,49157.65 12200.49,49138.90"/>
    </edge>
    <edge id=":n64_0" function="internal">
        <lane id=":n64_0_0" index="0" allow="ship" speed="8.00" length="64.68" width="50.00" shape="12708.67,53492.72 12697.84,53489.59 12677.32,53485.91 12656.57,53482.84 12645.06,53481.55"/>
    </edge>
    <edge id=":n64_1" function="internal">
        <lane id=":n64_1_0" index="0" allow="ship" speed="8.00" length="99.41" width="50.00" shape="12708.67,53492.72 12701.65,53477.52 12689.85,53446.91 12678.67,53415.97 12673.46,53399.82"/>
    </edge>
    <edge id=":n64_2" function="internal">
        <lane id=":n64_2_0" index="0" allow="ship" speed="8.00" length="66.76" width="50.00" shape="12708.67,53492.72 12706.20,53472.26 12711.17,53460.49 12723.56,53457.39 12743.39,53462.98"/>
    </edge>
    <edge id=":n64_3" function="internal">
        <lane id=":n64_3_0" index="0" allow="ship" speed="8.00" length="71.67" width="50.00" shape="12723.16,53394.30 12726.09,53406.59 12732.26,53429.08 12738.93,53451.35 12743.39,53462.98"/>
    </edge>
    <edge id=":n64_4" function="internal">
        <lane id=":n64_4_0" index="0" allow="ship" speed="8.00" length="117.83" width="50.00" shape="12723.16,53394.30 12712.62,53411.66 12687.81,53441.24 12661.15,53469.16 12645.06,53481.55"/>
    </edge>
    <edge id=":n64_5" function="internal">
        <lane id=":n64_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12723.16,53394.30 12712.80,53414.31 12701.07,53421.90 12687.96,53417.07 12673.46,53399.82"/>
    </edge>
    <edge id=":n64_6" function="internal">
        <lane id=":n64_6_0" index="0" allow="ship" speed="8.00" length="49.90" width="50.00" shape="12645.06,53431.55 12658.81,53429.57 12668.12,53423.62 12673.01,53413.70 12673.46,53399.82"/>
    </edge>
    <edge id=":n64_7" function="internal">
        <lane id=":n64_7_0" index="0" allow="ship" speed="8.00" length="103.38" width="50.00" shape="12645.06,53431.55 12663.68,53435.89 12696.25,53445.74 12727.80,53456.36 12743.39,53462.98"/>
    </edge>
    <edge id=":n64_8" function="internal">
        <lane id=":n64_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12645.06,53431.55 12663.81,53444.05 12670.06,53456.55 12663.81,53469.05 12645.06,53481.55"/>
    </edge>
    <edge id=":n65_0" function="internal">
        <lane id=":n65_0_0" index="0" allow="ship" speed="8.00" length="35.69" width="19.34" shape="6940.90,53719.86 6934.43,53721.61 6924.70,53726.41 6915.11,53731.87 6909.06,53735.58"/>
    </edge>
    <edge id=":n65_1" function="internal">
        <lane id=":n65_1_0" index="0" allow="ship" speed="8.00" length="49.23" width="50.00" shape="6940.90,53719.86 6949.41,53671.37"/>
    </edge>
    <edge id=":n65_2" function="internal">
        <lane id=":n65_2_0" index="0" allow="ship" speed="8.00" length="73.19" width="50.00" shape="6940.90,53719.86 6924.56,53704.28 6920.55,53690.85 6928.89,53679.60 6949.57,53670.50"/>
    </edge>
    <edge id=":n65_3" function="internal">
        <lane id=":n65_3_0" index="0" allow="ship" speed="8.00" length="34.24" width="19.34" shape="6940.49,53722.21 6934.07,53724.07 6924.48,53728.02 6915.03,53732.39 6909.06,53735.58"/>
    </edge>
    <edge id=":n65_4" function="internal">
        <lane id=":n65_4_0" index="0" allow="ship" speed="8.00" length="215.20" width="50.00" shape="6940.49,53722.21 7020.24,53712.88 7048.33,53701.16 7024.78,53687.03 6949.57,53670.50"/>
    </edge>
    <edge id=":n65_5" function="internal">
        <lane id=":n65_5_0" index="0" allow="ship" speed="8.00" length="75.37" width="50.00" shape="6940.49,53722.21 6923.66,53706.15 6919.54,53692.33 6928.12,53680.74 6949.41,53671.37"/>
    </edge>
    <edge id=":n65_6" function="internal">
        <lane id=":n65_6_0" index="0" allow="ship" speed="8.00" length="70.28" width="50.00" shape="6899.21,53720.44 6908.10,53711.64 6923.99,53694.99 6940.05,53678.81 6949.41,53671.37"/>
    </edge>
    <edge id=":n65_7" function="internal">
        <lane id=":n65_7_0" index="0" allow="ship" speed="8.00" length="71.05" width="50.00" shape="6899.21,53720.44 6908.13,53711.33 6924.09,53694.09 6940.20,53677.54 6949.57,53670.50"/>
    </edge>
    <edge id=":n65_8" function="internal">
        <lane id=":n65_8_0" index="0" allow="ship" speed="8.00" length="26.38" width="19.34" shape="6899.21,53720.44 6907.35,53720.53 6911.70,53723.09 6912.27,53728.10 6909.06,53735.58"/>
    </edge>
    <edge id=":n66_0" function="internal">
        <lane id=":n66_0_0" index="0" allow="ship" speed="8.00" length="55.13" width="50.00" shape="13167.86,57571.45 13163.44,57562.54 13154.57,57554.81 13141.24,57548.27 13123.46,57542.92"/>
    </edge>
    <edge id=":n66_1" function="internal">
        <lane id=":n66_1_0" index="0" allow="ship" speed="8.00" length="100.00" width="50.00" shape="13167.86,57571.45 13167.60,57554.47 13168.19,57521.49 13169.16,57488.50 13170.04,57471.49"/>
    </edge>
    <edge id=":n66_2" function="internal">
        <lane id=":n66_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13167.86,57571.45 13175.83,57550.37 13186.60,57541.47 13200.19,57544.75 13216.58,57560.21"/>
    </edge>
    <edge id=":n66_3" function="internal">
        <lane id=":n66_3_0" index="0" allow="ship" speed="8.00" length="80.01" width="50.00" shape="13217.30,57480.22 13216.72,57494.12 13216.24,57520.24 13216.12,57546.35 13216.58,57560.21"/>
    </edge>
    <edge id=":n66_4" function="internal">
        <lane id=":n66_4_0" index="0" allow="ship" speed="8.00" length="113.59" width="50.00" shape="13217.30,57480.22 13203.30,57494.01 13173.13,57515.64 13141.59,57535.23 13123.46,57542.92"/>
    </edge>
    <edge id=":n66_5" function="internal">
        <lane id=":n66_5_0" index="0" allow="ship" speed="8.00" length="70.19" width="50.00" shape="13217.30,57480.22 13202.21,57495.76 13189.30,57499.49 13178.58,57491.40 13170.04,57471.49"/>
    </edge>
    <edge id=":n66_6" function="internal">
        <lane id=":n66_6_0" index="0" allow="ship" speed="8.00" length="48.19" width="50.00" shape="13135.04,57494.28 13148.29,57495.49 13158.54,57492.09 13165.79,57484.09 13170.04,57471.49"/>
    </edge>
    <edge id=":n66_7" function="internal">
        <lane id=":n66_7_0" index="0" allow="ship" speed="8.00" length="105.14" width="50.00" shape="13135.04,57494.28 13151.23,57504.57 13178.52,57525.67 13204.45,57547.55 13216.58,57560.21"/>
    </edge>
    <edge id=":n66_8" function="internal">
        <lane id=":n66_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13135.04,57494.28 13150.39,57510.78 13153.57,57524.39 13144.60,57535.10 13123.46,57542.92"/>
    </edge>
    <edge id=":n67_0" function="internal">
        <lane id=":n67_0_0" index="0" allow="ship" speed="8.00" length="51.63" width="50.00" shape="8154.07,56359.73 8159.42,56308.37"/>
    </edge>
    <edge id=":n67_1" function="internal">
        <lane id=":n67_1_0" index="0" allow="ship" speed="8.00" length="73.64" width="50.00" shape="8154.07,56359.73 8136.57,56345.23 8131.60,56332.04 8139.18,56320.15 8159.29,56309.57"/>
    </edge>
    <edge id=":n67_2" function="internal">
        <lane id=":n67_2_0" index="0" allow="ship" speed="8.00" length="194.57" width="50.00" shape="8154.24,56358.04 8225.06,56353.17 8249.51,56343.47 8227.58,56328.94 8159.29,56309.57"/>
    </edge>
    <edge id=":n67_3" function="internal">
        <lane id=":n67_3_0" index="0" allow="ship" speed="8.00" length="72.92" width="50.00" shape="8154.24,56358.04 8136.91,56343.68 8132.00,56330.62 8139.50,56318.85 8159.42,56308.37"/>
    </edge>
    <edge id=":n68_0" function="internal">
        <lane id=":n68_0_0" index="0" allow="ship" speed="8.00" length="28.23" width="19.34" shape="5280.77,55860.35 5272.23,55862.06 5267.10,55860.35 5265.39,55855.22 5267.10,55846.68"/>
    </edge>
    <edge id=":n69_0" function="internal">
        <lane id=":n69_0_0" index="0" allow="ship" speed="8.00" length="54.45" width="50.00" shape="13917.08,60719.89 13907.32,60707.73 13896.69,60702.70 13885.20,60704.80 13872.84,60714.03"/>
    </edge>
    <edge id=":n69_1" function="internal">
        <lane id=":n69_1_0" index="0" allow="ship" speed="8.00" length="107.11" width="50.00" shape="13917.08,60719.89 13909.12,60703.58 13894.01,60671.53 13879.17,60639.37 13872.01,60622.74"/>
    </edge>
    <edge id=":n69_2" function="internal">
        <lane id=":n69_2_0" index="0" allow="ship" speed="8.00" length="71.51" width="50.00" shape="13917.08,60719.89 13918.57,60697.87 13926.14,60686.47 13939.81,60685.69 13959.56,60695.54"/>
    </edge>
    <edge id=":n69_3" function="internal">
        <lane id=":n69_3_0" index="0" allow="ship" speed="8.00" length="92.59" width="50.00" shape="13920.73,60611.49 13926.92,60626.07 13939.63,60653.72 13952.60,60681.26 13959.56,60695.54"/>
    </edge>
    <edge id=":n69_4" function="internal">
        <lane id=":n69_4_0" index="0" allow="ship" speed="8.00" length="113.34" width="50.00" shape="13920.73,60611.49 13914.64,60628.84 13899.59,60662.37 13883.14,60696.09 13872.84,60714.03"/>
    </edge>
    <edge id=":n69_5" function="internal">
        <lane id=":n69_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13920.73,60611.49 13912.76,60632.57 13901.99,60641.47 13888.40,60638.20 13872.01,60622.74"/>
    </edge>
    <edge id=":n69_6" function="internal">
        <lane id=":n69_6_0" index="0" allow="ship" speed="8.00" length="67.52" width="50.00" shape="13837.48,60678.68 13854.09,60660.73 13865.38,60645.42 13871.36,60632.76 13872.01,60622.74"/>
    </edge>
    <edge id=":n69_7" function="internal">
        <lane id=":n69_7_0" index="0" allow="ship" speed="8.00" length="123.23" width="50.00" shape="13837.48,60678.68 13959.56,60695.54"/>
    </edge>
    <edge id=":n69_8" function="internal">
        <lane id=":n69_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13837.48,60678.68 13859.58,60674.26 13872.84,60678.68 13877.26,60691.93 13872.84,60714.03"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="27.31" width="18.70" shape="23490.69,12216.25 23498.30,12219.88 23501.27,12224.18 23499.62,12229.14 23493.34,12234.76"/>
    </edge>
    <edge id=":n70_0" function="internal">
        <lane id=":n70_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12003.45,62583.42 11981.35,62587.84 11968.10,62583.42 11963.68,62570.16 11968.10,62548.06"/>
    </edge>
    <edge id=":n71_0" function="internal">
        <lane id=":n71_0_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="16085.03,65435.65 16077.45,65456.87 16066.85,65465.96 16053.21,65462.93 16036.54,65447.77"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="16.62" width="50.00" shape="18700.97,15590.40 18696.32,15606.35"/>
    </edge>
    <edge id=":n8_1" function="internal">
        <lane id=":n8_1_0" index="0" allow="ship" speed="8.00" length="27.28" width="18.70" shape="18700.97,15590.40 18693.21,15587.13 18690.04,15582.99 18691.45,15577.96 18697.45,15572.05"/>
    </edge>
    <edge id=":n8_2" function="internal">
        <lane id=":n8_2_0" index="0" allow="ship" speed="8.00" length="16.47" width="18.70" shape="18701.58,15556.11 18697.45,15572.05"/>
    </edge>
    <edge id=":n8_3" function="internal">
        <lane id=":n8_3_0" index="0" allow="ship" speed="8.00" length="73.77" width="50.00" shape="18701.58,15556.11 18719.10,15570.64 18724.07,15583.86 18716.48,15595.76 18696.32,15606.35"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="72.82" width="50.00" shape="4536.96,13441.69 4532.55,13419.66 4536.96,13406.43 4550.18,13402.03 4572.22,13406.43"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" spreadType="center" shape="15078.05,4068.25 16276.67,-7.05">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="4197.03" width="50.00" shape="15092.41,4019.43 16276.67,-7.05"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1560.7"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" spreadType="center" shape="6951.75,8125.33 7670.90,8150.33 10765.94,3103.14">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="6474.31" width="50.00" shape="7082.28,8129.86 7670.90,8150.33 10747.51,3133.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="-e10" from="n11" to="n10" priority="1" spreadType="center" shape="6927.98,20383.55 4770.51,13671.43">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="6905.06" width="50.00" shape="6905.73,20314.36 4792.72,13740.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="-e11" from="n12" to="n6" priority="1" spreadType="center" shape="9803.33,14143.21 9803.37,13662.48">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="395.88" width="50.00" shape="9803.34,14113.66 9803.36,13717.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1267.9"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" spreadType="center" shape="13161.14,17268.80 12704.92,16060.94 9814.47,14164.01">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="4668.21" width="50.00" shape="13147.34,17232.27 12704.92,16060.94 9848.92,14186.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="842.5"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" spreadType="center" shape="9085.98,15572.22 9588.62,14382.93 9810.66,14125.54">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="1582.69" width="50.00" shape="9089.63,15563.57 9588.62,14382.93 9785.18,14155.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="822.6"/>
    </edge>
    <edge id="-e14" from="n15" to="n14" priority="1" spreadType="center" shape="9084.67,19901.29 8869.47,18697.81 9084.26,15579.59">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="4289.15" width="50.00" shape="9075.47,19849.81 8869.47,18697.81 9083.80,15586.31"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="568.7"/>
    </edge>
    <edge id="-e15" from="n16" to="n8" priority="1" spreadType="center" shape="17241.84,16762.41 18458.09,15581.51 18697.81,15556.51">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="1912.90" width="50.00" shape="17261.30,16743.50 18458.09,15581.51 18701.58,15556.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1299.0"/>
    </edge>
    <edge id="-e16" from="n13" to="n16" priority="1" spreadType="center" shape="13184.35,17234.51 16300.65,17259.51 17248.33,16757.72">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="4057.58" width="50.00" shape="13236.16,17234.93 16300.65,17259.51 17178.21,16794.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="-e17" from="n17" to="n16" priority="1" spreadType="center" shape="17474.25,23732.78 17234.53,16780.95">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="6698.07" width="50.00" shape="17468.11,23554.88 17237.28,16860.80"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1778.2"/>
    </edge>
    <edge id="-e18" from="n18" to="n13" priority="1" spreadType="center" shape="14121.78,19190.10 13424.07,17978.66 13184.35,17738.95 13159.35,17259.51">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="2163.95" width="50.00" shape="14120.02,19187.04 13424.07,17978.66 13184.35,17738.95 13161.93,17309.06"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="882.6"/>
    </edge>
    <edge id="-e19" from="n17" to="n18" priority="1" spreadType="center" shape="17493.26,23734.22 17019.80,22533.26 16780.08,22533.26 16540.37,22293.54 15102.08,20615.53 14622.64,19896.38 14137.87,19180.80">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="5621.93" width="12.85" shape="17425.54,23562.43 17019.80,22533.26 16780.08,22533.26 16540.37,22293.54 15102.08,20615.53 14622.64,19896.38 14138.86,19182.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="-e2" from="n1" to="n2" priority="1" spreadType="center" shape="15096.65,4099.57 10781.64,3140.67">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="4328.10" width="50.00" shape="15041.32,4087.27 10816.29,3148.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="940.0"/>
    </edge>
    <edge id="-e20" from="n11" to="n15" priority="1" spreadType="center" shape="6946.33,20351.41 9104.04,19871.92">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="2108.70" width="50.00" shape="6994.73,20340.65 9053.21,19883.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="3542.8"/>
    </edge>
    <edge id="-e21" from="n19" to="n15" priority="1" spreadType="center" shape="10291.09,23976.31 9348.90,20615.53 9092.73,19901.87">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="4196.07" width="34.69" shape="10290.69,23974.89 9348.90,20615.53 9109.98,19949.92"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="138.8"/>
    </edge>
    <edge id="-e22" from="n11" to="n20" priority="1" spreadType="center" shape="6951.75,20400.82 5513.02,20400.81">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="1306.26" width="50.00" shape="6879.16,20400.82 5572.90,20400.81"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="-e23" from="n21" to="n20" priority="1" spreadType="center" shape="6447.71,25893.67 5488.83,20380.10">
        <lane id="-e23_0" index="0" allow="ship" speed="8.00" length="5507.05" width="50.00" shape="6442.59,25864.27 5499.01,20438.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="-e24" from="n21" to="n11" priority="1" spreadType="center" shape="6447.40,25887.22 6926.84,20373.65">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="5451.66" width="50.00" shape="6449.50,25863.13 6921.77,20431.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="2814.6"/>
    </edge>
    <edge id="-e25" from="n23" to="n22" priority="1" spreadType="center" shape="29467.33,27070.17 29724.72,26848.13 31402.73,26368.70 34758.74,23731.83 35477.89,22533.26 36676.47,21334.68 38114.76,20855.25 38354.48,20830.25">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="11140.27" width="50.00" shape="29510.91,27032.58 29724.72,26848.13 31402.73,26368.70 34758.74,23731.83 35477.89,22533.26 36676.47,21334.68 38114.76,20855.25 38349.30,20830.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="-e26" from="n24" to="n17" priority="1" spreadType="center" shape="17474.36,23974.14 17474.23,23731.83">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="242.34" width="50.00" shape="17474.36,23974.14 17474.23,23731.80"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="810.4"/>
    </edge>
    <edge id="-e27" from="n25" to="n19" priority="1" spreadType="center" shape="10762.20,27807.00 10787.20,27327.56 10283.02,23975.08">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="3815.98" width="50.00" shape="10764.94,27754.38 10787.20,27327.56 10283.25,23976.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="682.2"/>
    </edge>
    <edge id="-e28" from="n26" to="n24" priority="1" spreadType="center" shape="15812.21,34526.54 14622.64,33080.74 13424.07,28526.14 17019.80,24930.41 17488.73,23966.30">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="12642.92" width="23.47" shape="15810.24,34524.15 14622.64,33080.74 13424.07,28526.14 17019.80,24930.41 17447.99,24050.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="-e29" from="n27" to="n24" priority="1" spreadType="center" shape="21796.43,28064.39 20855.25,27087.85 19416.95,26608.42 17738.95,24930.41 17738.95,24690.69 17475.51,23979.45">
        <lane id="-e29_0" index="0" allow="ship" speed="8.00" length="6159.47" width="50.00" shape="21796.43,28064.39 20855.25,27087.85 19416.95,26608.42 17738.95,24930.41 17738.95,24690.69 17504.73,24058.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="577.6"/>
    </edge>
    <edge id="-e3" from="n4" to="n1" priority="1" spreadType="center" shape="13879.37,8383.49 15077.99,4068.47">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="4408.42" width="50.00" shape="13882.93,8370.68 15062.82,4123.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="-e30" from="n29" to="n28" priority="1" spreadType="center" shape="28503.65,25878.35 29462.64,23960.37">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="2108.49" width="50.00" shape="28519.70,25846.26 29462.64,23960.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="648.5"/>
    </edge>
    <edge id="-e31" from="n30" to="n21" priority="1" spreadType="center" shape="4536.75,27789.48 6454.64,25871.59">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="2557.41" width="50.00" shape="4625.10,27701.14 6433.46,25892.77"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1048.3"/>
    </edge>
    <edge id="-e32" from="n31" to="n29" priority="1" spreadType="center" shape="25156.47,28025.77 28512.62,25868.24">
        <lane id="-e32_0" index="0" allow="ship" speed="8.00" length="3919.22" width="50.00" shape="25174.91,28013.92 28471.67,25894.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1577.4"/>
    </edge>
    <edge id="-e33" from="n23" to="n29" priority="1" spreadType="center" shape="29465.48,27103.47 28506.37,25904.57">
        <lane id="-e33_0" index="0" allow="ship" speed="8.00" length="1430.42" width="50.00" shape="29430.61,27059.88 28537.04,25942.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2290.3"/>
    </edge>
    <edge id="-e34" from="n32" to="n23" priority="1" spreadType="center" shape="32119.87,32363.60 31402.73,31642.44 30923.30,28526.14 29483.00,27089.86">
        <lane id="-e34_0" index="0" allow="ship" speed="8.00" length="6150.41" width="5.68" shape="32119.87,32363.60 31402.73,31642.44 30923.30,28526.14 29520.98,27127.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="22.7"/>
    </edge>
    <edge id="-e35" from="n30" to="n33" priority="1" spreadType="center" shape="4554.59,27832.00 4073.86,27831.96">
        <lane id="-e35_0" index="0" allow="ship" speed="8.00" length="454.72" width="50.00" shape="4529.88,27831.99 4075.16,27831.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="747.3"/>
    </edge>
    <edge id="-e36" from="n25" to="n30" priority="1" spreadType="center" shape="10787.20,27832.00 4554.49,27832.00">
        <lane id="-e36_0" index="0" allow="ship" speed="8.00" length="6053.89" width="50.00" shape="10733.20,27832.00 4679.30,27832.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1257.9"/>
    </edge>
    <edge id="-e37" from="n34" to="n25" priority="1" spreadType="center" shape="10762.21,28527.01 10762.20,27807.00">
        <lane id="-e37_0" index="0" allow="ship" speed="8.00" length="611.15" width="50.00" shape="10762.21,28472.14 10762.20,27861.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="656.6"/>
    </edge>
    <edge id="-e38" from="n31" to="n27" priority="1" spreadType="center" shape="25170.15,28055.41 21814.11,28055.41">
        <lane id="-e38_0" index="0" allow="ship" speed="8.00" length="3260.23" width="17.40" shape="25129.95,28055.41 21869.71,28055.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="69.6"/>
    </edge>
    <edge id="-e39" from="n35" to="n31" priority="1" spreadType="center" shape="24912.16,35004.54 24450.98,33560.17 25649.56,32121.87 25151.02,28048.96">
        <lane id="-e39_0" index="0" allow="ship" speed="8.00" length="7451.07" width="38.48" shape="24912.01,35004.08 24450.98,33560.17 25649.56,32121.87 25155.90,28088.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="153.9"/>
    </edge>
    <edge id="-e4" from="n5" to="n3" priority="1" spreadType="center" shape="10770.83,11525.24 6935.29,8169.14">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="4919.56" width="50.00" shape="10732.71,11491.89 7030.37,8252.33"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="-e40" from="n36" to="n34" priority="1" spreadType="center" shape="12705.25,28551.14 10787.20,28551.14">
        <lane id="-e40_0" index="0" allow="ship" speed="8.00" length="1863.74" width="50.00" shape="12704.92,28551.14 10841.18,28551.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="583.1"/>
    </edge>
    <edge id="-e41" from="n37" to="n34" priority="1" spreadType="center" shape="9564.59,32594.39 10763.21,28519.09">
        <lane id="-e41_0" index="0" allow="ship" speed="8.00" length="4200.74" width="50.00" shape="9566.22,32588.86 10751.53,28558.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="424.2"/>
    </edge>
    <edge id="-e42" from="n38" to="n37" priority="1" spreadType="center" shape="9323.94,36435.36 9563.67,32599.75">
        <lane id="-e42_0" index="0" allow="ship" speed="8.00" length="3780.10" width="50.00" shape="9327.52,36378.08 9563.32,32605.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1053.4"/>
    </edge>
    <edge id="-e43" from="n39" to="n26" priority="1" spreadType="center" shape="13415.69,36430.89 15102.08,34039.60 15341.79,34039.60 15828.45,34511.80">
        <lane id="-e43_0" index="0" allow="ship" speed="8.00" length="3789.47" width="20.44" shape="13444.88,36389.51 15102.08,34039.60 15341.79,34039.60 15825.71,34509.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="-e44" from="n40" to="n26" priority="1" spreadType="center" shape="16044.61,34777.67 15803.54,34536.71">
        <lane id="-e44_0" index="0" allow="ship" speed="8.00" length="336.84" width="50.00" shape="16044.61,34777.67 15806.38,34539.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="-e45" from="n41" to="n40" priority="1" spreadType="center" shape="16540.40,34762.46 16060.94,34762.46">
        <lane id="-e45_0" index="0" allow="ship" speed="8.00" length="414.63" width="7.43" shape="16540.40,34762.46 16125.77,34762.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="-e46" from="n39" to="n38" priority="1" spreadType="center" shape="13424.22,36461.75 9348.90,36461.75">
        <lane id="-e46_0" index="0" allow="ship" speed="8.00" length="4018.09" width="50.00" shape="13424.22,36461.75 9406.13,36461.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1943.6"/>
    </edge>
    <edge id="-e47" from="n42" to="n38" priority="1" spreadType="center" shape="9323.94,36917.49 9323.90,36436.75">
        <lane id="-e47_0" index="0" allow="ship" speed="8.00" length="371.43" width="50.00" shape="9323.93,36862.18 9323.91,36490.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1147.4"/>
    </edge>
    <edge id="-e48" from="n43" to="n39" priority="1" spreadType="center" shape="13647.45,36695.40 13406.39,36454.43">
        <lane id="-e48_0" index="0" allow="ship" speed="8.00" length="306.65" width="50.00" shape="13640.29,36688.23 13423.41,36471.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="-e49" from="n44" to="n43" priority="1" spreadType="center" shape="14611.99,37178.51 13652.60,36698.83">
        <lane id="-e49_0" index="0" allow="ship" speed="8.00" length="1064.13" width="50.00" shape="14611.47,37178.25 13659.67,36702.36"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="-e5" from="n5" to="n4" priority="1" spreadType="center" shape="10769.42,11488.77 13885.82,8372.36">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="4343.44" width="50.00" shape="10805.24,11452.94 13876.52,8381.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="-e50" from="n46" to="n45" priority="1" spreadType="center" shape="240.12,36926.01 0.00,36926.01">
        <lane id="-e50_0" index="0" allow="ship" speed="8.00" length="231.56" width="19.66" shape="231.56,36926.01 0.00,36926.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e51" from="n47" to="n46" priority="1" spreadType="center" shape="472.68,37163.05 232.76,36923.13">
        <lane id="-e51_0" index="0" allow="ship" speed="8.00" length="330.05" width="19.66" shape="471.90,37162.27 238.52,36928.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e52" from="n42" to="n48" priority="1" spreadType="center" shape="9348.90,36941.18 6472.10,36941.18">
        <lane id="-e52_0" index="0" allow="ship" speed="8.00" length="2814.64" width="50.00" shape="9294.93,36941.18 6480.29,36941.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="537.1"/>
    </edge>
    <edge id="-e53" from="n47" to="n48" priority="1" spreadType="center" shape="493.96,37135.56 2157.44,38354.48 6464.41,36892.47">
        <lane id="-e53_0" index="0" allow="ship" speed="8.00" length="6600.55" width="50.00" shape="495.76,37136.87 2157.44,38354.48 6456.99,36894.99"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="535.0"/>
    </edge>
    <edge id="-e54" from="n49" to="n42" priority="1" spreadType="center" shape="10045.69,41002.53 9828.33,40511.92 9588.62,37635.33 9325.19,36924.09">
        <lane id="-e54_0" index="0" allow="ship" speed="8.00" length="4134.05" width="50.00" shape="10043.15,40996.80 9828.33,40511.92 9588.62,37635.33 9339.53,36962.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1071.8"/>
    </edge>
    <edge id="-e55" from="n50" to="n49" priority="1" spreadType="center" shape="11002.97,44594.26 10307.77,42189.92 10043.54,40996.25">
        <lane id="-e55_0" index="0" allow="ship" speed="8.00" length="3672.32" width="50.00" shape="10990.01,44549.44 10307.77,42189.92 10044.92,41002.52"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="-e56" from="n52" to="n51" priority="1" spreadType="center" shape="28283.48,46023.90 29005.57,44587.08 29005.57,44107.65 28765.86,43867.93 29005.57,43628.22 29245.29,42909.07 29245.29,42669.36 29003.25,42431.97">
        <lane id="-e56_0" index="0" allow="ship" speed="8.00" length="4092.03" width="6.58" shape="28288.10,46014.73 29005.57,44587.08 29005.57,44107.65 28765.86,43867.93 29005.57,43628.22 29245.29,42909.07 29245.29,42669.36 29003.25,42431.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="26.3"/>
    </edge>
    <edge id="-e57" from="n54" to="n53" priority="1" spreadType="center" shape="14847.28,43868.88 14847.25,43628.22">
        <lane id="-e57_0" index="0" allow="ship" speed="8.00" length="195.19" width="30.21" shape="14847.28,43823.41 14847.25,43628.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="-e58" from="n54" to="n55" priority="1" spreadType="center" shape="14859.67,43862.55 15339.16,43622.81">
        <lane id="-e58_0" index="0" allow="ship" speed="8.00" length="492.33" width="12.03" shape="14898.81,43842.98 15339.16,43622.81"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="-e59" from="n56" to="n54" priority="1" spreadType="center" shape="14364.61,44330.35 14844.68,43850.26">
        <lane id="-e59_0" index="0" allow="ship" speed="8.00" length="619.07" width="50.00" shape="14406.95,44288.01 14844.68,43850.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="487.8"/>
    </edge>
    <edge id="-e6" from="n6" to="n5" priority="1" spreadType="center" shape="9804.62,13655.88 10068.05,12944.64 10764.84,11495.16">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="2284.18" width="50.00" shape="9818.37,13618.74 10068.05,12944.64 10746.24,11533.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1399.8"/>
    </edge>
    <edge id="-e60" from="n57" to="n56" priority="1" spreadType="center" shape="12214.31,46242.73 13184.35,45785.66 14363.72,44331.36">
        <lane id="-e60_0" index="0" allow="ship" speed="8.00" length="2847.86" width="50.00" shape="12255.59,46223.28 13184.35,45785.66 14331.45,44371.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="652.9"/>
    </edge>
    <edge id="-e61" from="n58" to="n56" priority="1" spreadType="center" shape="19640.13,48920.70 15581.51,45306.23 14367.31,44366.89">
        <lane id="-e61_0" index="0" allow="ship" speed="8.00" length="6911.37" width="50.00" shape="19640.13,48920.70 15581.51,45306.23 14413.61,44402.71"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="208.8"/>
    </edge>
    <edge id="-e62" from="n59" to="n50" priority="1" spreadType="center" shape="7899.97,46002.75 11016.44,44564.38">
        <lane id="-e62_0" index="0" allow="ship" speed="8.00" length="3339.33" width="50.00" shape="7942.32,45983.20 10974.30,44583.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="-e63" from="n57" to="n50" priority="1" spreadType="center" shape="12205.32,46279.86 11006.57,44601.61">
        <lane id="-e63_0" index="0" allow="ship" speed="8.00" length="1972.22" width="50.00" shape="12178.96,46242.95 11032.62,44638.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="-e64" from="n60" to="n59" priority="1" spreadType="center" shape="10050.37,53438.87 10547.48,52977.12 7887.24,46034.24">
        <lane id="-e64_0" index="0" allow="ship" speed="8.00" length="7943.99" width="50.00" shape="10140.63,53355.03 10547.48,52977.12 7903.83,46077.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="-e65" from="n61" to="n52" priority="1" spreadType="center" shape="25168.37,52495.05 25889.27,52018.26 27327.56,49860.82 27327.56,48901.96 27087.85,47223.95 28284.19,46023.13">
        <lane id="-e65_0" index="0" allow="ship" speed="8.00" length="7767.70" width="6.34" shape="25191.73,52479.60 25889.27,52018.26 27327.56,49860.82 27327.56,48901.96 27087.85,47223.95 28276.79,46030.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="-e66" from="n62" to="n52" priority="1" spreadType="center" shape="31165.80,49863.61 30923.30,50100.54 30443.87,50100.54 30204.15,49860.82 30204.15,49621.10 29485.00,47943.10 29245.29,47703.38 29245.29,46744.52 28284.06,46028.52">
        <lane id="-e66_0" index="0" allow="ship" speed="8.00" length="5710.53" width="7.88" shape="31165.80,49863.61 30923.30,50100.54 30443.87,50100.54 30204.15,49860.82 30204.15,49621.10 29485.00,47943.10 29245.29,47703.38 29245.29,46744.52 28291.07,46033.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="31.5"/>
    </edge>
    <edge id="-e67" from="n63" to="n57" priority="1" spreadType="center" shape="12200.49,49141.89 12200.49,46265.09">
        <lane id="-e67_0" index="0" allow="ship" speed="8.00" length="2840.38" width="50.00" shape="12200.49,49138.90 12200.49,46298.52"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="-e68" from="n61" to="n58" priority="1" spreadType="center" shape="25164.47,52509.00 24690.69,52257.97 23971.55,51538.83 23012.69,50100.54 22533.26,49860.82 19652.67,48913.96">
        <lane id="-e68_0" index="0" allow="ship" speed="8.00" length="6778.98" width="25.30" shape="25164.47,52509.00 24690.69,52257.97 23971.55,51538.83 23012.69,50100.54 22533.26,49860.82 19720.17,48936.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="101.2"/>
    </edge>
    <edge id="-e69" from="n64" to="n63" priority="1" spreadType="center" shape="12680.09,53459.46 12200.64,49144.43">
        <lane id="-e69_0" index="0" allow="ship" speed="8.00" length="4278.81" width="50.00" shape="12673.46,53399.82 12200.95,49147.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="-e7" from="n8" to="n7" priority="1" spreadType="center" shape="18695.97,15572.34 19896.38,15341.79 20375.82,14622.64 20375.82,14143.21 19896.38,13663.78 19896.38,13424.07 20615.53,12704.92 21334.68,12704.92 21814.11,12465.20 23490.79,12216.23">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="7449.48" width="18.70" shape="18697.45,15572.05 19896.38,15341.79 20375.82,14622.64 20375.82,14143.21 19896.38,13663.78 19896.38,13424.07 20615.53,12704.92 21334.68,12704.92 21814.11,12465.20 23490.69,12216.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="74.8"/>
    </edge>
    <edge id="-e70" from="n65" to="n60" priority="1" spreadType="center" shape="6949.63,53671.36 10066.13,53431.63">
        <lane id="-e70_0" index="0" allow="ship" speed="8.00" length="3104.50" width="50.00" shape="6949.41,53671.37 10044.77,53433.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="-e71" from="n64" to="n60" priority="1" spreadType="center" shape="12705.16,53481.55 10068.05,53481.55">
        <lane id="-e71_0" index="0" allow="ship" speed="8.00" length="2458.34" width="50.00" shape="12645.06,53481.55 10186.71,53481.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="817.9"/>
    </edge>
    <edge id="-e72" from="n66" to="n64" priority="1" spreadType="center" shape="13159.69,57527.61 13424.07,56093.42 12944.64,53696.27 12687.24,53474.23">
        <lane id="-e72_0" index="0" allow="ship" speed="8.00" length="4157.54" width="50.00" shape="13170.04,57471.49 13424.07,56093.42 12944.64,53696.27 12708.67,53492.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="-e73" from="n67" to="n65" priority="1" spreadType="center" shape="8150.33,56308.14 9109.19,56333.14 10068.05,55374.28 10068.05,54415.41 9828.33,54175.70 6947.64,53720.93">
        <lane id="-e73_0" index="0" allow="ship" speed="8.00" length="6527.19" width="50.00" shape="8159.42,56308.37 9109.19,56333.14 10068.05,55374.28 10068.05,54415.41 9828.33,54175.70 6940.90,53719.86"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e74" from="n68" to="n65" priority="1" spreadType="center" shape="5266.90,55846.87 5753.17,55374.28 5753.17,54655.13 6232.60,54175.70 6946.38,53688.22">
        <lane id="-e74_0" index="0" allow="ship" speed="8.00" length="2882.21" width="19.34" shape="5267.10,55846.68 5753.17,55374.28 5753.17,54655.13 6232.60,54175.70 6899.21,53720.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="-e75" from="n66" to="n67" priority="1" spreadType="center" shape="13178.56,57556.04 8144.42,56357.43">
        <lane id="-e75_0" index="0" allow="ship" speed="8.00" length="5108.31" width="50.00" shape="13123.46,57542.92 8154.07,56359.73"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e76" from="n69" to="n66" priority="1" spreadType="center" shape="13879.18,60653.83 13159.99,57537.34">
        <lane id="-e76_0" index="0" allow="ship" speed="8.00" length="3131.48" width="50.00" shape="13872.01,60622.74 13167.86,57571.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="-e77" from="n70" to="n69" priority="1" spreadType="center" shape="11967.93,62548.23 13885.82,60630.34">
        <lane id="-e77_0" index="0" allow="ship" speed="8.00" length="2643.71" width="50.00" shape="11968.10,62548.06 13837.48,60678.68"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="818.8"/>
    </edge>
    <edge id="-e78" from="n71" to="n69" priority="1" spreadType="center" shape="16036.68,65448.39 15581.51,63524.60 13881.90,60660.61">
        <lane id="-e78_0" index="0" allow="ship" speed="8.00" length="5237.67" width="50.00" shape="16036.54,65447.77 15581.51,63524.60 13917.08,60719.89"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="484.6"/>
    </edge>
    <edge id="-e8" from="n10" to="n9" priority="1" spreadType="center" shape="4776.63,13681.46 4535.66,13440.40">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="314.28" width="50.00" shape="4759.15,13663.97 4536.96,13441.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="665.3"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" spreadType="center" shape="9828.46,13688.78 4794.31,13688.78">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="4907.46" width="50.00" shape="9774.37,13688.78 4866.90,13688.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" spreadType="center" shape="16324.64,7.05 15126.02,4082.36">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="4197.03" width="50.00" shape="16324.64,7.05 15140.38,4033.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1560.7"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" spreadType="center" shape="10808.45,3129.46 7670.90,8150.33 6951.75,8175.33">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="6475.67" width="50.00" shape="10789.66,3159.53 7670.90,8150.33 7080.71,8170.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="1" spreadType="center" shape="4818.11,13656.13 6975.58,20368.25">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="6905.06" width="50.00" shape="4840.32,13725.24 6953.34,20299.06"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="e11" from="n6" to="n12" priority="1" spreadType="center" shape="9853.30,13662.48 9853.33,14143.21">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="395.89" width="50.00" shape="9853.30,13717.78 9853.33,14113.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1267.9"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" spreadType="center" shape="9842.20,14122.41 12704.92,16060.94 13207.56,17250.23">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="4668.81" width="50.00" shape="9876.62,14145.72 12704.92,16060.94 13192.73,17215.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="842.5"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" spreadType="center" shape="9846.01,14160.89 9588.62,14382.93 9132.40,15590.79">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="1580.19" width="50.00" shape="9813.85,14188.63 9588.62,14382.93 9135.38,15582.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="822.6"/>
    </edge>
    <edge id="e14" from="n14" to="n15" priority="1" spreadType="center" shape="9134.11,15583.42 8869.47,18697.81 9133.70,19891.48">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="4289.75" width="50.00" shape="9133.51,15590.54 8869.47,18697.81 9122.62,19841.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="568.7"/>
    </edge>
    <edge id="e15" from="n8" to="n16" priority="1" spreadType="center" shape="18697.81,15606.51 18458.09,15581.51 17277.19,16797.76">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="1908.35" width="50.00" shape="18696.32,15606.35 18458.09,15581.51 17295.58,16778.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1299.0"/>
    </edge>
    <edge id="e16" from="n16" to="n13" priority="1" spreadType="center" shape="17270.69,16802.44 16300.65,17259.51 13184.35,17284.51">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="4056.85" width="50.00" shape="17197.91,16836.74 16300.65,17259.51 13235.77,17284.10"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="e17" from="n16" to="n17" priority="1" spreadType="center" shape="17284.50,16779.22 17524.22,23731.06">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="6698.07" width="50.00" shape="17287.25,16859.07 17518.08,23553.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1778.2"/>
    </edge>
    <edge id="e18" from="n13" to="n18" priority="1" spreadType="center" shape="13209.35,17259.51 13184.35,17738.95 13424.07,17978.66 14164.65,19164.38">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="2162.37" width="50.00" shape="13206.64,17311.52 13184.35,17738.95 13424.07,17978.66 14163.25,19162.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="882.6"/>
    </edge>
    <edge id="e19" from="n18" to="n17" priority="1" spreadType="center" shape="14148.56,19173.67 14622.64,19896.38 15102.08,20615.53 16540.37,22293.54 16780.08,22533.26 17019.80,22533.26 17505.20,23729.45">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="5621.89" width="12.85" shape="14149.58,19175.23 14622.64,19896.38 15102.08,20615.53 16540.37,22293.54 16780.08,22533.26 17019.80,22533.26 17435.78,23558.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="e2" from="n2" to="n1" priority="1" spreadType="center" shape="10792.48,3091.87 15107.50,4050.76">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="4328.10" width="50.00" shape="10827.13,3099.57 15052.16,4038.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="940.0"/>
    </edge>
    <edge id="e20" from="n15" to="n11" priority="1" spreadType="center" shape="9114.89,19920.73 6957.17,20400.22">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="2108.70" width="50.00" shape="9064.06,19932.02 7005.58,20389.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="3542.8"/>
    </edge>
    <edge id="e21" from="n15" to="n19" priority="1" spreadType="center" shape="9125.64,19890.90 9348.90,20615.53 10324.44,23966.78">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="4195.48" width="34.69" shape="9140.90,19940.42 9348.90,20615.53 10324.08,23965.53"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="138.8"/>
    </edge>
    <edge id="e22" from="n20" to="n11" priority="1" spreadType="center" shape="5513.02,20350.82 6951.75,20350.82">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="1306.26" width="50.00" shape="5572.90,20350.82 6879.16,20350.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="e23" from="n20" to="n21" priority="1" spreadType="center" shape="5538.09,20371.53 6496.97,25885.10">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="5507.50" width="50.00" shape="5548.27,20430.10 6491.93,25856.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="e24" from="n11" to="n21" priority="1" spreadType="center" shape="6976.65,20377.98 6497.21,25891.55">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="5438.91" width="50.00" shape="6971.58,20436.30 6500.41,25854.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="2814.6"/>
    </edge>
    <edge id="e25" from="n22" to="n23" priority="1" spreadType="center" shape="38354.48,20880.25 38114.76,20855.25 36676.47,21334.68 35477.89,22533.26 34758.74,23731.83 31402.73,26368.70 29724.72,26848.13 29502.68,27105.53">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="11143.64" width="50.00" shape="38349.30,20879.71 38114.76,20855.25 36676.47,21334.68 35477.89,22533.26 34758.74,23731.83 31402.73,26368.70 29724.72,26848.13 29538.07,27064.50"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="e26" from="n17" to="n24" priority="1" spreadType="center" shape="17524.23,23731.83 17524.10,23974.14">
        <lane id="e26_0" index="0" allow="ship" speed="8.00" length="242.31" width="50.00" shape="17524.23,23731.83 17524.10,23974.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="810.4"/>
    </edge>
    <edge id="e27" from="n19" to="n25" priority="1" spreadType="center" shape="10332.51,23968.01 10787.20,27327.56 10812.20,27807.00">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="3818.08" width="50.00" shape="10332.78,23969.95 10787.20,27327.56 10809.58,27756.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="682.2"/>
    </edge>
    <edge id="e28" from="n24" to="n26" priority="1" spreadType="center" shape="17509.73,23976.80 17019.80,24930.41 13424.07,28526.14 14622.64,33080.74 15830.24,34511.52">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="12640.91" width="23.47" shape="17467.05,24059.87 17019.80,24930.41 13424.07,28526.14 14622.64,33080.74 15827.10,34507.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="e29" from="n24" to="n27" priority="1" spreadType="center" shape="17522.95,23963.64 17738.95,24690.69 17738.95,24930.41 19416.95,26608.42 20855.25,27087.85 21831.79,28029.03">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="6158.84" width="50.00" shape="17547.35,24045.77 17738.95,24690.69 17738.95,24930.41 19416.95,26608.42 20855.25,27087.85 21832.45,28029.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="577.6"/>
    </edge>
    <edge id="e3" from="n1" to="n4" priority="1" spreadType="center" shape="15126.16,4081.85 13927.55,8396.87">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="4408.42" width="50.00" shape="15110.99,4136.47 13931.11,8384.06"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="e30" from="n28" to="n29" priority="1" spreadType="center" shape="29507.36,23982.73 28548.37,25900.71">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="2108.49" width="50.00" shape="29507.36,23982.73 28564.42,25868.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="648.5"/>
    </edge>
    <edge id="e31" from="n21" to="n30" priority="1" spreadType="center" shape="6490.00,25906.95 4572.11,27824.84">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="2557.41" width="50.00" shape="6468.82,25928.13 4660.45,27736.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1048.3"/>
    </edge>
    <edge id="e32" from="n29" to="n31" priority="1" spreadType="center" shape="28539.66,25910.30 25183.51,28067.82">
        <lane id="e32_0" index="0" allow="ship" speed="8.00" length="3919.22" width="50.00" shape="28498.71,25936.63 25201.94,28055.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1577.4"/>
    </edge>
    <edge id="e33" from="n29" to="n23" priority="1" spreadType="center" shape="28545.41,25873.34 29504.53,27072.23">
        <lane id="e33_0" index="0" allow="ship" speed="8.00" length="1430.42" width="50.00" shape="28576.08,25911.67 29469.66,27028.64"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2290.3"/>
    </edge>
    <edge id="e34" from="n23" to="n32" priority="1" spreadType="center" shape="29487.01,27085.84 30923.30,28526.14 31402.73,31642.44 32123.88,32359.58">
        <lane id="e34_0" index="0" allow="ship" speed="8.00" length="6150.40" width="5.68" shape="29524.90,27123.83 30923.30,28526.14 31402.73,31642.44 32123.88,32359.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="22.7"/>
    </edge>
    <edge id="e35" from="n33" to="n30" priority="1" spreadType="center" shape="4073.86,27782.03 4554.59,27782.00">
        <lane id="e35_0" index="0" allow="ship" speed="8.00" length="454.72" width="50.00" shape="4075.16,27782.03 4529.88,27782.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="747.3"/>
    </edge>
    <edge id="e36" from="n30" to="n25" priority="1" spreadType="center" shape="4554.49,27782.00 10787.20,27782.00">
        <lane id="e36_0" index="0" allow="ship" speed="8.00" length="6053.89" width="50.00" shape="4679.30,27782.00 10733.20,27782.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1257.9"/>
    </edge>
    <edge id="e37" from="n25" to="n34" priority="1" spreadType="center" shape="10812.20,27807.00 10812.18,28527.01">
        <lane id="e37_0" index="0" allow="ship" speed="8.00" length="611.15" width="50.00" shape="10812.20,27861.00 10812.18,28472.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="656.6"/>
    </edge>
    <edge id="e38" from="n27" to="n31" priority="1" spreadType="center" shape="21814.11,28038.01 25170.15,28038.01">
        <lane id="e38_0" index="0" allow="ship" speed="8.00" length="3260.23" width="17.40" shape="21869.71,28038.01 25129.95,28038.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="69.6"/>
    </edge>
    <edge id="e39" from="n31" to="n35" priority="1" spreadType="center" shape="25189.23,28044.46 25649.56,32121.87 24450.98,33560.17 24948.66,34992.38">
        <lane id="e39_0" index="0" allow="ship" speed="8.00" length="7450.89" width="38.48" shape="25193.76,28084.60 25649.56,32121.87 24450.98,33560.17 24948.50,34991.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="153.9"/>
    </edge>
    <edge id="e4" from="n3" to="n5" priority="1" spreadType="center" shape="6968.21,8131.51 10803.75,11487.61">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="4919.56" width="50.00" shape="7063.29,8214.71 10765.64,11454.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="e40" from="n34" to="n36" priority="1" spreadType="center" shape="10787.20,28501.14 12705.25,28501.14">
        <lane id="e40_0" index="0" allow="ship" speed="8.00" length="1863.74" width="50.00" shape="10841.18,28501.14 12704.92,28501.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="583.1"/>
    </edge>
    <edge id="e41" from="n34" to="n37" priority="1" spreadType="center" shape="10811.18,28533.20 9612.56,32608.50">
        <lane id="e41_0" index="0" allow="ship" speed="8.00" length="4200.74" width="50.00" shape="10799.50,28572.93 9614.19,32602.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="424.2"/>
    </edge>
    <edge id="e42" from="n37" to="n38" priority="1" spreadType="center" shape="9613.57,32602.86 9373.84,36438.47">
        <lane id="e42_0" index="0" allow="ship" speed="8.00" length="3780.10" width="50.00" shape="9613.22,32608.47 9377.42,36381.20"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1053.4"/>
    </edge>
    <edge id="e43" from="n26" to="n39" priority="1" spreadType="center" shape="15814.00,34526.26 15341.79,34039.60 15102.08,34039.60 13432.44,36442.61">
        <lane id="e43_0" index="0" allow="ship" speed="8.00" length="3789.22" width="20.44" shape="15811.12,34523.29 15341.79,34039.60 15102.08,34039.60 13461.30,36401.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="e44" from="n26" to="n40" priority="1" spreadType="center" shape="15838.90,34501.35 16079.87,34742.41">
        <lane id="e44_0" index="0" allow="ship" speed="8.00" length="336.83" width="50.00" shape="15841.74,34504.19 16079.87,34742.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="e45" from="n40" to="n41" priority="1" spreadType="center" shape="16060.94,34755.03 16540.40,34755.03">
        <lane id="e45_0" index="0" allow="ship" speed="8.00" length="414.63" width="7.43" shape="16125.77,34755.03 16540.40,34755.03"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="e46" from="n38" to="n39" priority="1" spreadType="center" shape="9348.90,36411.75 13424.22,36411.75">
        <lane id="e46_0" index="0" allow="ship" speed="8.00" length="4018.09" width="50.00" shape="9406.13,36411.75 13424.22,36411.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1943.6"/>
    </edge>
    <edge id="e47" from="n38" to="n42" priority="1" spreadType="center" shape="9373.90,36436.75 9373.87,36917.49">
        <lane id="e47_0" index="0" allow="ship" speed="8.00" length="371.43" width="50.00" shape="9373.90,36490.75 9373.87,36862.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1147.4"/>
    </edge>
    <edge id="e48" from="n39" to="n43" priority="1" spreadType="center" shape="13441.74,36419.08 13682.71,36660.14">
        <lane id="e48_0" index="0" allow="ship" speed="8.00" length="306.63" width="50.00" shape="13458.76,36436.10 13675.54,36652.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="e49" from="n43" to="n44" priority="1" spreadType="center" shape="13674.96,36654.11 14634.34,37133.81">
        <lane id="e49_0" index="0" allow="ship" speed="8.00" length="1064.13" width="50.00" shape="13682.03,36657.64 14633.82,37133.54"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="e5" from="n4" to="n5" priority="1" spreadType="center" shape="13921.18,8407.72 10804.77,11524.12">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="4343.44" width="50.00" shape="13911.88,8417.02 10840.60,11488.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="e50" from="n45" to="n46" priority="1" spreadType="center" shape="-0.00,36906.35 240.12,36906.36">
        <lane id="e50_0" index="0" allow="ship" speed="8.00" length="231.56" width="19.66" shape="-0.00,36906.35 231.56,36906.36"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e51" from="n46" to="n47" priority="1" spreadType="center" shape="246.67,36909.23 486.58,37149.15">
        <lane id="e51_0" index="0" allow="ship" speed="8.00" length="330.05" width="19.66" shape="252.42,36914.98 485.80,37148.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e52" from="n48" to="n42" priority="1" spreadType="center" shape="6472.10,36891.18 9348.90,36891.18">
        <lane id="e52_0" index="0" allow="ship" speed="8.00" length="2814.64" width="50.00" shape="6480.29,36891.18 9294.93,36891.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="537.1"/>
    </edge>
    <edge id="e53" from="n48" to="n47" priority="1" spreadType="center" shape="6480.22,36939.90 2157.44,38354.48 464.90,37176.24">
        <lane id="e53_0" index="0" allow="ship" speed="8.00" length="6600.88" width="50.00" shape="6472.52,36942.42 2157.44,38354.48 466.23,37177.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="535.0"/>
    </edge>
    <edge id="e54" from="n42" to="n49" priority="1" spreadType="center" shape="9372.62,36908.28 9588.62,37635.33 9828.33,40511.92 10090.41,40980.17">
        <lane id="e54_0" index="0" allow="ship" speed="8.00" length="4134.77" width="50.00" shape="9384.84,36949.41 9588.62,37635.33 9828.33,40511.92 10088.49,40976.73"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1071.8"/>
    </edge>
    <edge id="e55" from="n49" to="n50" priority="1" spreadType="center" shape="10092.56,40986.44 10307.77,42189.92 11050.86,44579.90">
        <lane id="e55_0" index="0" allow="ship" speed="8.00" length="3671.80" width="50.00" shape="10093.87,40993.77 10307.77,42189.92 11037.15,44535.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="e56" from="n51" to="n52" priority="1" spreadType="center" shape="29007.90,42427.31 29245.29,42669.36 29245.29,42909.07 29005.57,43628.22 28765.86,43867.93 29005.57,44107.65 29005.57,44587.08 28289.37,46026.84">
        <lane id="e56_0" index="0" allow="ship" speed="8.00" length="4092.04" width="6.58" shape="29007.90,42427.31 29245.29,42669.36 29245.29,42909.07 29005.57,43628.22 28765.86,43867.93 29005.57,44107.65 29005.57,44587.08 28293.94,46017.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="26.3"/>
    </edge>
    <edge id="e57" from="n53" to="n54" priority="1" spreadType="center" shape="14877.46,43628.22 14877.43,43868.88">
        <lane id="e57_0" index="0" allow="ship" speed="8.00" length="195.18" width="30.21" shape="14877.46,43628.22 14877.44,43823.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="e58" from="n55" to="n54" priority="1" spreadType="center" shape="15344.54,43633.57 14865.05,43873.31">
        <lane id="e58_0" index="0" allow="ship" speed="8.00" length="492.33" width="12.03" shape="15344.54,43633.57 14904.19,43853.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="e59" from="n54" to="n56" priority="1" spreadType="center" shape="14880.04,43885.61 14399.94,44365.68">
        <lane id="e59_0" index="0" allow="ship" speed="8.00" length="619.07" width="50.00" shape="14880.04,43885.61 14442.28,44323.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="487.8"/>
    </edge>
    <edge id="e6" from="n5" to="n6" priority="1" spreadType="center" shape="10809.56,11517.52 10068.05,12944.64 9852.05,13671.69">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="2285.02" width="50.00" shape="10789.41,11556.30 10068.05,12944.64 9862.87,13635.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1399.8"/>
    </edge>
    <edge id="e60" from="n56" to="n57" priority="1" spreadType="center" shape="14402.13,44363.37 13184.35,45785.66 12236.67,46287.45">
        <lane id="e60_0" index="0" allow="ship" speed="8.00" length="2848.34" width="50.00" shape="14368.38,44402.79 13184.35,45785.66 12275.99,46266.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="652.9"/>
    </edge>
    <edge id="e61" from="n56" to="n58" priority="1" spreadType="center" shape="14398.55,44327.84 15581.51,45306.23 19673.21,48883.21">
        <lane id="e61_0" index="0" allow="ship" speed="8.00" length="6910.81" width="50.00" shape="14444.27,44365.66 15581.51,45306.23 19673.38,48883.36"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="208.8"/>
    </edge>
    <edge id="e62" from="n50" to="n59" priority="1" spreadType="center" shape="11037.39,44609.78 7920.92,46048.15">
        <lane id="e62_0" index="0" allow="ship" speed="8.00" length="3339.33" width="50.00" shape="10995.25,44629.23 7963.28,46028.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="e63" from="n50" to="n57" priority="1" spreadType="center" shape="11047.26,44572.55 12246.01,46250.80">
        <lane id="e63_0" index="0" allow="ship" speed="8.00" length="1972.22" width="50.00" shape="11073.31,44609.03 12219.64,46213.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="e64" from="n59" to="n60" priority="1" spreadType="center" shape="7933.99,46016.51 10547.48,52977.12 10085.73,53474.23">
        <lane id="e64_0" index="0" allow="ship" speed="8.00" length="7945.49" width="50.00" shape="7950.35,46060.08 10547.48,52977.12 10168.44,53385.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="e65" from="n52" to="n61" priority="1" spreadType="center" shape="28288.67,46027.61 27087.85,47223.95 27327.56,48901.96 27327.56,49860.82 25889.27,52018.26 25171.88,52500.33">
        <lane id="e65_0" index="0" allow="ship" speed="8.00" length="7767.71" width="6.34" shape="28281.24,46035.01 27087.85,47223.95 27327.56,48901.96 27327.56,49860.82 25889.27,52018.26 25195.12,52484.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="e66" from="n52" to="n62" priority="1" spreadType="center" shape="28288.79,46022.22 29245.29,46744.52 29245.29,47703.38 29485.00,47943.10 30204.15,49621.10 30204.15,49860.82 30443.87,50100.54 30923.30,50100.54 31160.23,49858.03">
        <lane id="e66_0" index="0" allow="ship" speed="8.00" length="5710.50" width="7.88" shape="28295.78,46027.50 29245.29,46744.52 29245.29,47703.38 29485.00,47943.10 30204.15,49621.10 30204.15,49860.82 30443.87,50100.54 30923.30,50100.54 31160.23,49858.03"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="31.5"/>
    </edge>
    <edge id="e67" from="n57" to="n63" priority="1" spreadType="center" shape="12250.49,46265.09 12250.49,49141.89">
        <lane id="e67_0" index="0" allow="ship" speed="8.00" length="2840.38" width="50.00" shape="12250.49,46298.52 12250.49,49138.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="e68" from="n58" to="n61" priority="1" spreadType="center" shape="19660.67,48889.96 22533.26,49860.82 23012.69,50100.54 23971.55,51538.83 24690.69,52257.97 25175.78,52486.38">
        <lane id="e68_0" index="0" allow="ship" speed="8.00" length="6779.48" width="25.30" shape="19728.09,48912.74 22533.26,49860.82 23012.69,50100.54 23971.55,51538.83 24690.69,52257.97 25176.32,52486.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="101.2"/>
    </edge>
    <edge id="e69" from="n63" to="n64" priority="1" spreadType="center" shape="12250.34,49138.91 12729.78,53453.93">
        <lane id="e69_0" index="0" allow="ship" speed="8.00" length="4278.81" width="50.00" shape="12250.64,49141.66 12723.16,53394.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="e7" from="n7" to="n8" priority="1" spreadType="center" shape="23493.44,12234.75 21814.11,12465.20 21334.68,12704.92 20615.53,12704.92 19896.38,13424.07 19896.38,13663.78 20375.82,14143.21 20375.82,14622.64 19896.38,15341.79 18699.64,15590.67">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="7449.62" width="18.70" shape="23493.34,12234.76 21814.11,12465.20 21334.68,12704.92 20615.53,12704.92 19896.38,13424.07 19896.38,13663.78 20375.82,14143.21 20375.82,14622.64 19896.38,15341.79 18700.97,15590.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="74.8"/>
    </edge>
    <edge id="e70" from="n60" to="n65" priority="1" spreadType="center" shape="10069.97,53481.48 6953.47,53721.21">
        <lane id="e70_0" index="0" allow="ship" speed="8.00" length="3117.29" width="50.00" shape="10048.60,53483.12 6940.49,53722.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="e71" from="n60" to="n64" priority="1" spreadType="center" shape="10068.05,53431.55 12705.16,53431.55">
        <lane id="e71_0" index="0" allow="ship" speed="8.00" length="2458.34" width="50.00" shape="10186.71,53431.55 12645.06,53431.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="817.9"/>
    </edge>
    <edge id="e72" from="n64" to="n66" priority="1" spreadType="center" shape="12722.60,53438.87 12944.64,53696.27 13424.07,56093.42 13209.01,57535.83">
        <lane id="e72_0" index="0" allow="ship" speed="8.00" length="4154.85" width="50.00" shape="12743.39,53462.98 12944.64,53696.27 13424.07,56093.42 13217.30,57480.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="e73" from="n65" to="n67" priority="1" spreadType="center" shape="6955.86,53671.61 9828.33,54175.70 10068.05,54415.41 10068.05,55374.28 9109.19,56333.14 8150.33,56358.14">
        <lane id="e73_0" index="0" allow="ship" speed="8.00" length="6531.94" width="50.00" shape="6949.57,53670.50 9828.33,54175.70 10068.05,54415.41 10068.05,55374.28 9109.19,56333.14 8154.24,56358.04"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e74" from="n65" to="n68" priority="1" spreadType="center" shape="6957.11,53704.31 6232.60,54175.70 5753.17,54655.13 5753.17,55374.28 5280.58,55860.54">
        <lane id="e74_0" index="0" allow="ship" speed="8.00" length="2882.00" width="19.34" shape="6909.06,53735.58 6232.60,54175.70 5753.17,54655.13 5753.17,55374.28 5280.77,55860.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="e75" from="n67" to="n66" priority="1" spreadType="center" shape="8156.00,56308.79 13190.14,57507.40">
        <lane id="e75_0" index="0" allow="ship" speed="8.00" length="5114.84" width="50.00" shape="8159.29,56309.57 13135.04,57494.28"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e76" from="n66" to="n69" priority="1" spreadType="center" shape="13208.71,57526.09 13927.90,60642.59">
        <lane id="e76_0" index="0" allow="ship" speed="8.00" length="3131.48" width="50.00" shape="13216.58,57560.21 13920.73,60611.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="e77" from="n69" to="n70" priority="1" spreadType="center" shape="13921.18,60665.69 12003.29,62583.58">
        <lane id="e77_0" index="0" allow="ship" speed="8.00" length="2643.71" width="50.00" shape="13872.84,60714.03 12003.45,62583.42"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="818.8"/>
    </edge>
    <edge id="e78" from="n69" to="n71" priority="1" spreadType="center" shape="13925.09,60635.42 15581.51,63524.60 16085.19,65436.26">
        <lane id="e78_0" index="0" allow="ship" speed="8.00" length="5237.30" width="50.00" shape="13959.56,60695.54 15581.51,63524.60 16085.03,65435.65"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="484.6"/>
    </edge>
    <edge id="e8" from="n9" to="n10" priority="1" spreadType="center" shape="4570.92,13405.14 4811.99,13646.10">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="314.29" width="50.00" shape="4572.22,13406.43 4794.50,13628.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="665.3"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" spreadType="center" shape="4794.31,13638.78 9828.46,13638.78">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="4907.46" width="50.00" shape="4866.90,13638.78 9774.37,13638.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>

    <junction id="n0" type="unregulated" x="16300.65" y="0.00" incLanes="-e0_0" intLanes=":n0_0_0" shape="16300.65,0.00 16252.68,-14.11 16300.65,-0.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="15102.08" y="4075.16" incLanes="e0_0 e2_0 -e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="15164.36,4040.59 15068.42,4012.38 15065.15,4014.72 15061.91,4014.76 15057.59,4014.06 15035.89,4111.68 15038.55,4113.29 15038.95,4114.66 15038.73,4116.40 15135.08,4143.16">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="4794.31" y="13663.78" incLanes="-e10_0 -e9_0 e8_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_7_0 :n10_8_0" shape="4768.92,13748.19 4864.12,13717.59 4864.21,13714.73 4865.23,13714.02 4866.90,13713.78 4866.90,13613.78 4850.29,13615.83 4836.80,13619.00 4824.68,13618.85 4812.19,13610.95 4741.47,13681.64 4752.14,13696.15 4758.95,13712.62">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n11" type="unregulated" x="6951.75" y="20375.82" incLanes="e20_0 e10_0 e22_0 -e24_0" intLanes=":n11_0_0 :n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_8_0 :n11_9_0 :n11_10_0 :n11_11_0 :n11_12_0 :n11_13_0 :n11_14_0 :n11_15_0" shape="7011.00,20413.87 6989.31,20316.25 6987.08,20315.02 6984.31,20310.47 6981.00,20302.60 6977.14,20291.41 6881.93,20322.01 6881.85,20324.86 6880.83,20325.58 6879.16,20325.82 6879.16,20425.82 6887.04,20426.06 6892.61,20426.81 6895.89,20428.06 6896.87,20429.80 6996.49,20438.46 6998.11,20428.75 7001.06,20421.42 7005.36,20416.46">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n12" type="unregulated" x="9828.33" y="14143.21" incLanes="-e12_0 e11_0 -e13_0" intLanes=":n12_0_0 :n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_8_0" shape="9834.90,14207.33 9890.64,14125.02 9885.26,14121.18 9881.41,14118.01 9879.10,14115.51 9878.33,14113.67 9778.34,14113.66 9777.95,14120.94 9776.50,14125.85 9773.58,14130.21 9768.76,14135.83 9830.09,14207.64 9832.44,14206.58 9833.65,14206.73">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n13" type="unregulated" x="13184.35" y="17259.51" incLanes="-e18_0 e16_0 e12_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_8_0" shape="13136.83,17307.67 13231.60,17312.90 13232.69,17310.07 13233.90,17309.35 13235.56,17309.10 13236.37,17209.93 13228.07,17209.65 13221.93,17208.95 13217.96,17207.84 13216.14,17206.31 13123.95,17241.10 13129.51,17257.86 13133.22,17273.79 13135.51,17290.03">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="9109.19" y="15581.51" incLanes="e13_0 -e14_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0" shape="9158.42,15592.65 9066.60,15553.84 9062.98,15562.47 9060.86,15568.57 9059.69,15574.89 9058.89,15584.20">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n15" type="unregulated" x="9109.19" y="19896.38" incLanes="-e21_0 e14_0 -e20_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="9093.38,19955.01 9157.48,19935.32 9153.54,19913.31 9151.63,19886.36 9150.09,19859.31 9147.25,19837.01 9050.86,19854.20 9050.43,19857.24 9049.38,19858.21 9047.79,19858.81 9069.48,19956.43 9079.45,19954.45 9086.76,19953.56 9091.40,19953.75">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="17259.51" y="16780.08" incLanes="-e17_0 e15_0 -e16_0" intLanes=":n16_0_0 :n16_1_0 :n16_2_0 :n16_3_0 :n16_4_0 :n16_5_0 :n16_6_0 :n16_7_0 :n16_8_0" shape="17212.30,16861.66 17312.24,16858.21 17311.53,16832.41 17311.42,16813.56 17311.91,16801.68 17313.00,16796.77 17243.89,16725.57 17227.51,16738.55 17207.29,16751.03 17186.29,16762.43 17167.57,16772.20 17208.54,16859.37 17211.29,16859.09 17212.01,16860.02">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n17" type="unregulated" x="17499.23" y="23731.83" incLanes="-e26_0 e17_0 e19_0" intLanes=":n17_0_0 :n17_1_0 :n17_2_0 :n17_3_0 :n17_4_0 :n17_5_0 :n17_6_0 :n17_7_0 :n17_8_0" shape="17449.23,23731.79 17549.23,23731.85 17543.07,23552.30 17443.13,23555.75 17441.76,23556.04 17419.56,23564.78 17428.06,23597.17 17437.83,23647.63 17445.88,23698.42">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n18" type="unregulated" x="14143.21" y="19177.24" incLanes="-e19_0 e18_0" intLanes=":n18_0_0 :n18_1_0 :n18_2_0 :n18_3_0" shape="14133.48,19185.79 14154.95,19171.70 14156.72,19163.91 14169.81,19160.76 14182.97,19157.57 14184.93,19149.66 14098.35,19199.52 14106.32,19202.07 14115.48,19192.93 14124.85,19183.64">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n19" type="unregulated" x="10307.77" y="23971.55" incLanes="-e27_0 e21_0" intLanes=":n19_0_0 :n19_1_0 :n19_2_0 :n19_3_0" shape="10258.48,23980.01 10357.55,23966.60 10354.78,23963.19 10349.65,23963.62 10344.28,23964.10 10340.78,23960.84 10273.99,23979.57">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n2" type="unregulated" x="10787.20" y="3116.30" incLanes="-e2_0 -e1_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0" shape="10810.86,3172.78 10832.56,3075.16 10799.91,3072.18 10771.33,3078.65 10746.79,3094.57 10726.31,3119.94">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="5513.46" y="20375.82" incLanes="-e23_0 -e22_0" intLanes=":n20_0_0 :n20_1_0 :n20_2_0 :n20_3_0" shape="5474.38,20442.95 5572.90,20425.81 5572.90,20325.82">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n21" type="unregulated" x="6472.32" y="25889.27" incLanes="e24_0 e23_0 -e31_0" intLanes=":n21_0_0 :n21_1_0 :n21_2_0 :n21_3_0 :n21_4_0 :n21_5_0 :n21_6_0 :n21_7_0 :n21_8_0" shape="6525.87,25850.57 6417.93,25868.33 6417.73,25871.99 6416.98,25873.61 6415.78,25875.10 6486.49,25945.81 6499.80,25926.97 6512.00,25900.90 6521.29,25873.47">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n22" type="unregulated" x="38354.48" y="20855.25" incLanes="-e25_0" intLanes=":n22_0_0" shape="38354.49,20855.11 38349.30,20904.84 38349.30,20805.65 38354.49,20855.38">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n23" type="unregulated" x="29485.00" y="27087.85" incLanes="-e34_0 e25_0 e33_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_8_0" shape="29518.97,27129.74 29526.91,27121.83 29527.57,27118.38 29532.38,27110.90 29541.35,27099.36 29554.47,27083.77 29494.70,27013.54 29491.81,27014.72 29490.46,27014.23 29489.18,27013.03 29411.09,27075.50 29432.05,27089.72 29464.25,27103.32 29496.84,27116.56">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="17499.23" y="23971.55" incLanes="-e29_0 e26_0 -e28_0" intLanes=":n24_0_0 :n24_1_0 :n24_2_0 :n24_3_0 :n24_4_0 :n24_5_0 :n24_6_0 :n24_7_0 :n24_8_0" shape="17480.70,24065.43 17571.33,24038.70 17564.85,24022.01 17557.54,24006.79 17551.56,23991.37 17549.10,23974.10 17449.36,23974.16 17449.06,23992.56 17447.56,24010.37 17444.01,24027.71 17437.55,24044.70 17477.48,24065.24 17479.20,24063.51 17479.98,24064.01">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n25" type="unregulated" x="10787.20" y="27807.00" incLanes="-e37_0 e27_0 e36_0" intLanes=":n25_0_0 :n25_1_0 :n25_2_0 :n25_3_0 :n25_4_0 :n25_5_0 :n25_6_0 :n25_7_0 :n25_8_0" shape="10737.20,27861.00 10837.20,27861.00 10834.69,27758.23 10739.98,27753.00 10738.18,27756.00 10736.09,27756.75 10733.20,27757.00 10733.20,27857.00 10736.20,27858.00 10736.95,27859.25">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n26" type="unregulated" x="15821.22" y="34519.03" incLanes="-e44_0 e28_0 -e43_0" intLanes=":n26_0_0 :n26_1_0 :n26_2_0 :n26_3_0 :n26_4_0 :n26_5_0 :n26_6_0 :n26_7_0 :n26_8_0" shape="15788.70,34557.22 15859.42,34486.52 15852.86,34485.96 15847.16,34493.35 15841.62,34500.60 15835.54,34499.61 15803.78,34530.41 15804.41,34537.72 15796.18,34543.87 15787.97,34549.99">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n27" type="unregulated" x="21814.11" y="28046.71" incLanes="-e38_0 e29_0" intLanes=":n27_0_0 :n27_1_0 :n27_2_0 :n27_3_0" shape="21869.71,28064.11 21869.71,28029.31 21862.59,28027.91 21858.74,28024.15 21855.57,28018.73 21850.46,28012.31 21778.43,28081.74">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n28" type="unregulated" x="29485.00" y="23971.55" incLanes="-e30_0" intLanes=":n28_0_0" shape="29485.00,23971.55 29440.28,23949.19 29485.00,23971.55">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n29" type="unregulated" x="28526.14" y="25889.27" incLanes="-e33_0 e30_0 -e32_0" intLanes=":n29_0_0 :n29_1_0 :n29_2_0 :n29_3_0 :n29_4_0 :n29_5_0 :n29_6_0 :n29_7_0 :n29_8_0" shape="28517.52,25958.52 28595.60,25896.06 28591.14,25890.15 28588.18,25885.47 28586.73,25882.02 28586.78,25879.79 28497.34,25835.07 28489.46,25848.62 28481.44,25857.62 28471.58,25864.97 28458.15,25873.54 28512.23,25957.66 28515.07,25956.90 28516.34,25957.41">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n3" type="unregulated" x="6951.75" y="8150.33" incLanes="-e4_0 e1_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0" shape="7013.90,8271.15 7079.75,8195.89 7083.23,8104.88">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n30" type="unregulated" x="4554.59" y="27807.00" incLanes="-e36_0 e31_0 e35_0" intLanes=":n30_0_0 :n30_1_0 :n30_2_0 :n30_3_0 :n30_4_0 :n30_5_0 :n30_6_0 :n30_7_0 :n30_8_0" shape="4679.30,27857.00 4679.30,27757.00 4677.01,27756.29 4677.14,27755.40 4678.13,27754.17 4607.42,27683.46 4591.36,27702.41 4571.40,27726.86 4550.06,27747.99 4529.88,27757.00 4529.88,27856.99">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n31" type="unregulated" x="25170.13" y="28046.71" incLanes="-e39_0 e32_0 e38_0" intLanes=":n31_0_0 :n31_1_0 :n31_2_0 :n31_3_0 :n31_4_0 :n31_5_0 :n31_6_0 :n31_7_0 :n31_8_0" shape="25136.78,28091.03 25212.88,28082.44 25213.33,28079.32 25214.19,28078.06 25215.46,28077.00 25161.39,27992.89 25151.32,28004.07 25147.10,28015.98 25142.16,28025.45 25129.95,28029.31 25129.95,28064.11 25131.70,28065.79 25133.43,28070.84 25135.12,28079.25">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n32" type="unregulated" x="32121.87" y="32361.59" incLanes="e34_0" intLanes=":n32_0_0" shape="32121.87,32361.59 32117.85,32365.59 32125.88,32357.56">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n33" type="unregulated" x="4075.16" y="27807.00" incLanes="-e35_0" intLanes=":n33_0_0" shape="4075.16,27807.03 4075.16,27757.03 4075.16,27856.96">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n34" type="unregulated" x="10787.20" y="28526.14" incLanes="-e40_0 e37_0 -e41_0" intLanes=":n34_0_0 :n34_1_0 :n34_2_0 :n34_3_0 :n34_4_0 :n34_5_0 :n34_6_0 :n34_7_0 :n34_8_0" shape="10841.18,28576.14 10841.18,28476.14 10838.18,28475.14 10837.43,28473.89 10837.18,28472.14 10737.21,28472.14 10736.69,28491.76 10735.02,28512.33 10732.03,28532.72 10727.54,28551.76 10823.48,28579.98 10825.01,28578.30 10828.47,28577.10 10833.86,28576.38">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n35" type="unregulated" x="24930.41" y="34998.46" incLanes="e39_0" intLanes=":n35_0_0" shape="24930.41,34998.46 24893.75,35010.16 24966.76,34985.83">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n36" type="unregulated" x="12704.92" y="28526.14" incLanes="e40_0" intLanes=":n36_0_0" shape="12704.92,28526.14 12704.92,28476.14 12704.92,28526.14">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n37" type="unregulated" x="9588.62" y="32601.31" incLanes="e41_0 -e42_0" intLanes=":n37_0_0 :n37_1_0 :n37_2_0 :n37_3_0" shape="9638.17,32610.03 9542.24,32581.81 9540.40,32588.19 9539.38,32592.64 9538.82,32597.16 9538.37,32603.79">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n38" type="unregulated" x="9348.90" y="36436.75" incLanes="-e47_0 -e46_0 e42_0" intLanes=":n38_0_0 :n38_1_0 :n38_2_0 :n38_3_0 :n38_4_0 :n38_5_0 :n38_6_0 :n38_7_0 :n38_8_0" shape="9298.91,36490.75 9398.90,36490.75 9400.71,36487.75 9402.96,36487.00 9406.13,36486.75 9406.13,36386.75 9403.19,36385.75 9402.52,36384.51 9402.38,36382.76 9302.57,36376.52">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n39" type="unregulated" x="13424.07" y="36436.75" incLanes="-e48_0 e43_0 e46_0" intLanes=":n39_0_0 :n39_1_0 :n39_2_0 :n39_3_0 :n39_4_0 :n39_5_0 :n39_6_0 :n39_7_0 :n39_8_0" shape="13405.73,36489.12 13476.44,36418.43 13472.76,36414.45 13470.39,36411.21 13469.36,36408.72 13469.65,36406.97 13436.53,36383.62 13434.93,36384.99 13432.35,36385.97 13428.78,36386.56 13424.22,36386.75 13424.22,36486.75">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="13903.50" y="8390.04" incLanes="e3_0 -e5_0" intLanes=":n4_0_0 :n4_1_0 :n4_2_0 :n4_3_0" shape="13955.19,8390.75 13858.84,8363.99 13929.55,8434.70 13940.08,8423.76 13946.49,8415.13 13950.85,8405.29">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n40" type="unregulated" x="16060.94" y="34758.74" incLanes="-e45_0 e44_0" intLanes=":n40_0_0 :n40_1_0 :n40_2_0 :n40_3_0" shape="16125.77,34766.17 16125.77,34751.31 16123.38,34749.65 16117.88,34744.67 16109.27,34736.36 16097.53,34724.73 16026.93,34795.36 16046.32,34798.25 16073.61,34787.39 16102.27,34773.22">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n41" type="unregulated" x="16540.37" y="34758.74" incLanes="e45_0" intLanes=":n41_0_0" shape="16540.37,34758.74 16540.37,34751.31 16540.37,34758.74">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n42" type="unregulated" x="9348.90" y="36916.18" incLanes="-e54_0 e47_0 e52_0" intLanes=":n42_0_0 :n42_1_0 :n42_2_0 :n42_3_0 :n42_4_0 :n42_5_0 :n42_6_0 :n42_7_0 :n42_8_0" shape="9315.51,36969.93 9408.81,36942.31 9404.26,36923.20 9401.17,36902.63 9399.42,36881.88 9398.87,36862.18 9298.93,36862.18 9297.93,36865.18 9296.68,36865.93 9294.93,36866.18 9294.93,36966.18 9303.41,36966.42 9309.67,36967.12 9313.70,36968.29">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n43" type="unregulated" x="13663.78" y="36676.47" incLanes="-e49_0 e48_0" intLanes=":n43_0_0 :n43_1_0 :n43_2_0 :n43_3_0" shape="13648.49,36724.73 13693.21,36635.28 13622.61,36705.91 13629.42,36712.62 13634.43,36716.88 13640.00,36720.36">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n44" type="unregulated" x="14622.64" y="37155.90" incLanes="e49_0" intLanes=":n44_0_0" shape="14622.65,37155.89 14645.00,37111.18 14622.64,37155.91">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n45" type="unregulated" x="0.00" y="36916.18" incLanes="-e50_0" intLanes=":n45_0_0" shape="-0.00,36916.18 0.00,36896.52 0.00,36935.84">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n46" type="unregulated" x="239.72" y="36916.18" incLanes="-e51_0 e50_0" intLanes=":n46_0_0 :n46_1_0 :n46_2_0 :n46_3_0" shape="231.56,36935.84 259.37,36908.03 252.65,36901.75 247.12,36898.29 240.76,36896.83 231.56,36896.53">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n47" type="unregulated" x="479.43" y="37155.90" incLanes="e53_0 e51_0" intLanes=":n47_0_0 :n47_1_0 :n47_2_0 :n47_3_0" shape="451.45,37197.34 510.54,37116.71 492.75,37141.42 464.95,37169.22 465.69,37177.01 457.54,37184.07 449.71,37190.74">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n48" type="unregulated" x="6472.32" y="36916.18" incLanes="-e52_0 -e53_0" intLanes=":n48_0_0 :n48_1_0 :n48_2_0 :n48_3_0" shape="6480.29,36966.18 6480.29,36866.18 6470.89,36866.26 6464.44,36866.81 6458.15,36868.30 6449.22,36871.22">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n49" type="unregulated" x="10068.05" y="40991.35" incLanes="-e55_0 e54_0" intLanes=":n49_0_0 :n49_1_0 :n49_2_0 :n49_3_0" shape="10020.29,41006.92 10118.48,40989.37 10117.32,40982.32 10116.36,40977.47 10114.71,40972.87 10111.45,40966.57">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="10787.20" y="11506.34" incLanes="e5_0 e4_0 -e6_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="10858.27,11505.98 10787.56,11435.27 10784.88,11436.63 10783.50,11436.36 10782.10,11435.45 10716.25,11510.70 10720.27,11514.52 10722.91,11517.73 10724.17,11520.32 10724.04,11522.31 10811.59,11567.83 10821.26,11551.29 10832.63,11535.21 10845.14,11519.98">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n50" type="unregulated" x="11026.91" y="44587.08" incLanes="-e63_0 e55_0 -e62_0" intLanes=":n50_0_0 :n50_1_0 :n50_2_0 :n50_3_0 :n50_4_0 :n50_5_0 :n50_6_0 :n50_7_0 :n50_8_0" shape="11012.28,44652.62 11093.65,44594.50 11083.49,44579.02 11074.75,44563.01 11067.34,44546.34 11061.17,44528.87 10965.99,44556.39 10965.93,44559.22 10965.13,44560.29 10963.82,44561.13 11005.73,44651.92 11007.85,44651.18 11009.64,44651.05 11011.12,44651.53">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n51" type="unregulated" x="29005.57" y="42429.64" incLanes="-e56_0" intLanes=":n51_0_0" shape="29005.57,42429.64 29010.27,42425.03 29000.97,42434.34">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n52" type="unregulated" x="28286.43" y="46025.37" incLanes="-e66_0 e56_0 -e65_0" intLanes=":n52_0_0 :n52_1_0 :n52_2_0 :n52_3_0 :n52_4_0 :n52_5_0 :n52_6_0 :n52_7_0 :n52_8_0" shape="28288.69,46036.88 28298.15,46024.35 28296.43,46021.99 28296.38,46020.62 28296.88,46019.14 28285.16,46013.25 28282.67,46018.15 28280.74,46021.41 28278.37,46024.36 28274.56,46028.30 28283.48,46037.26 28286.00,46035.95 28287.33,46036.14">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n53" type="unregulated" x="14862.36" y="43628.22" incLanes="-e57_0" intLanes=":n53_0_0" shape="14862.36,43628.22 14892.57,43628.22 14832.15,43628.22">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n54" type="unregulated" x="14862.36" y="43867.93" incLanes="e58_0 e57_0 -e59_0" intLanes=":n54_0_0 :n54_1_0 :n54_2_0 :n54_3_0 :n54_4_0 :n54_5_0 :n54_6_0 :n54_7_0 :n54_8_0" shape="14906.88,43859.12 14896.12,43837.60 14893.44,43834.95 14892.77,43830.28 14892.55,43823.40 14832.17,43823.41 14831.85,43825.48 14830.88,43827.70 14829.27,43830.06 14827.01,43832.58 14897.71,43903.29 14903.04,43891.08 14900.71,43879.01 14899.18,43868.04">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n55" type="unregulated" x="15341.79" y="43628.22" incLanes="-e58_0" intLanes=":n55_0_0" shape="15341.79,43628.22 15336.41,43617.46 15341.79,43628.22">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n56" type="unregulated" x="14382.93" y="44347.36" incLanes="-e61_0 e59_0 -e60_0" intLanes=":n56_0_0 :n56_1_0 :n56_2_0 :n56_3_0 :n56_4_0 :n56_5_0 :n56_6_0 :n56_7_0 :n56_8_0" shape="14397.67,44421.98 14460.21,44346.40 14458.61,44343.78 14458.91,44342.42 14459.96,44341.02 14389.27,44270.34 14372.02,44288.28 14350.14,44311.96 14328.61,44335.97 14312.45,44354.89 14387.36,44419.06 14391.24,44418.27 14394.13,44419.56">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n57" type="unregulated" x="12225.49" y="46265.09" incLanes="-e67_0 e60_0 e63_0" intLanes=":n57_0_0 :n57_1_0 :n57_2_0 :n57_3_0 :n57_4_0 :n57_5_0 :n57_6_0 :n57_7_0 :n57_8_0" shape="12175.49,46298.52 12275.49,46298.52 12278.28,46294.54 12281.77,46292.07 12286.65,46289.27 12244.95,46200.66 12242.20,46201.04 12241.02,46200.46 12239.99,46199.36 12158.62,46257.48 12166.69,46268.39 12171.89,46276.45 12174.67,46285.29">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n58" type="unregulated" x="19656.67" y="48901.96" incLanes="-e68_0 e61_0" intLanes=":n58_0_0 :n58_1_0 :n58_2_0 :n58_3_0" shape="19716.12,48948.13 19732.14,48900.76 19718.21,48894.06 19709.25,48885.89 19701.20,48876.14 19690.01,48864.69 19623.50,48939.37 19642.51,48946.66 19667.91,48947.06 19694.26,48945.81">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n59" type="unregulated" x="7910.61" y="46025.37" incLanes="-e64_0 e62_0" intLanes=":n59_0_0 :n59_1_0 :n59_2_0 :n59_3_0" shape="7880.43,46086.34 7973.75,46051.30 7931.85,45960.50 7896.88,45983.02 7876.66,46011.50 7871.17,46045.94">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n6" type="unregulated" x="9828.33" y="13663.78" incLanes="-e11_0 e6_0 e9_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="9778.36,13717.78 9878.30,13717.78 9878.56,13699.07 9879.66,13680.49 9882.10,13662.11 9886.36,13643.99 9794.94,13610.03 9793.13,13611.67 9789.10,13612.85 9782.84,13613.55 9774.37,13613.78 9774.37,13713.78 9777.36,13714.78 9778.11,13716.03">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n60" type="unregulated" x="10068.05" y="53456.55" incLanes="-e71_0 e64_0 -e70_0" intLanes=":n60_0_0 :n60_1_0 :n60_2_0 :n60_3_0 :n60_4_0 :n60_5_0 :n60_6_0 :n60_7_0 :n60_8_0" shape="10186.71,53506.55 10186.71,53406.55 10184.39,53405.82 10184.49,53404.90 10185.44,53403.62 10123.69,53336.65 10106.83,53354.76 10085.75,53378.16 10063.42,53398.73 10042.85,53408.34 10050.52,53508.05">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n61" type="unregulated" x="25170.13" y="52497.69" incLanes="e65_0 e68_0" intLanes=":n61_0_0 :n61_1_0 :n61_2_0 :n61_3_0" shape="25196.86,52487.36 25189.98,52476.96 25187.11,52477.20 25184.93,52476.57 25182.25,52475.44 25158.55,52520.18 25158.73,52516.96 25165.18,52510.42 25177.89,52500.55">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n62" type="unregulated" x="31163.01" y="49860.82" incLanes="e66_0" intLanes=":n62_0_0" shape="31163.01,49860.82 31168.52,49866.46 31157.38,49855.31">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n63" type="unregulated" x="12225.49" y="49141.67" incLanes="-e69_0 e67_0" intLanes=":n63_0_0 :n63_1_0 :n63_2_0 :n63_3_0" shape="12176.10,49149.94 12275.49,49138.90 12175.49,49138.90 12175.50,49142.18 12175.57,49144.43 12175.75,49146.67">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n64" type="unregulated" x="12704.92" y="53456.55" incLanes="-e72_0 e69_0 e71_0" intLanes=":n64_0_0 :n64_1_0 :n64_2_0 :n64_3_0 :n64_4_0 :n64_5_0 :n64_6_0 :n64_7_0 :n64_8_0" shape="12689.47,53509.16 12762.38,53446.72 12753.63,53433.60 12750.10,53421.35 12749.12,53407.98 12748.00,53391.53 12648.62,53402.58 12647.95,53405.56 12646.78,53406.30 12645.06,53406.55 12645.06,53506.55 12659.01,53504.92 12669.29,53502.41 12678.55,53502.63">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n65" type="unregulated" x="6951.75" y="53696.27" incLanes="-e73_0 e70_0 -e74_0" intLanes=":n65_0_0 :n65_1_0 :n65_2_0 :n65_3_0 :n65_4_0 :n65_5_0 :n65_6_0 :n65_7_0 :n65_8_0" shape="6936.58,53744.49 6953.89,53645.88 6937.03,53652.46 6922.42,53672.20 6908.54,53695.40 6893.93,53712.34 6914.33,53743.69 6920.19,53741.01 6924.83,53741.16 6929.78,53742.78">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n66" type="unregulated" x="13184.35" y="57531.72" incLanes="-e76_0 e72_0 e75_0" intLanes=":n66_0_0 :n66_1_0 :n66_2_0 :n66_3_0 :n66_4_0 :n66_5_0 :n66_6_0 :n66_7_0 :n66_8_0" shape="13143.50,57577.07 13240.94,57554.59 13238.20,57536.88 13237.93,57519.81 13239.41,57502.68 13241.90,57484.76 13145.45,57466.95 13143.93,57469.67 13142.58,57470.12 13140.84,57469.96 13117.67,57567.24 13128.64,57570.08 13136.60,57572.66 13141.55,57574.99">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n67" type="unregulated" x="8150.33" y="56333.14" incLanes="-e75_0 e73_0" intLanes=":n67_0_0 :n67_1_0 :n67_2_0 :n67_3_0" shape="8138.75,56381.78 8161.91,56284.50 8151.63,56383.11 8150.33,56333.13 8151.63,56283.16">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n68" type="unregulated" x="5273.74" y="55853.71" incLanes="e74_0" intLanes=":n68_0_0" shape="5273.74,55853.71 5260.26,55839.84 5287.61,55867.19">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n69" type="unregulated" x="13903.50" y="60648.02" incLanes="-e78_0 e76_0 -e77_0" intLanes=":n69_0_0 :n69_1_0 :n69_2_0 :n69_3_0 :n69_4_0 :n69_5_0 :n69_6_0 :n69_7_0 :n69_8_0" shape="13895.39,60732.32 13981.25,60683.10 13971.14,60665.31 13960.61,60645.49 13951.36,60625.17 13945.09,60605.87 13847.65,60628.36 13846.25,60631.86 13841.14,60638.47 13832.32,60648.18 13819.81,60661.00 13890.52,60731.71 13893.15,60730.45 13894.32,60730.99">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="23492.12" y="12225.49" incLanes="-e7_0" intLanes=":n7_0_0" shape="23492.12,12225.49 23494.66,12244.02 23489.37,12206.99">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n70" type="unregulated" x="11985.77" y="62565.74" incLanes="e77_0" intLanes=":n70_0_0" shape="11985.77,62565.74 12021.13,62601.10 11985.77,62565.74">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n71" type="unregulated" x="16060.94" y="65442.33" incLanes="e78_0" intLanes=":n71_0_0" shape="16060.94,65442.33 16012.28,65453.84 16109.29,65429.59">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n8" type="unregulated" x="18697.81" y="15581.51" incLanes="e7_0 -e15_0" intLanes=":n8_0_0 :n8_1_0 :n8_2_0 :n8_3_0" shape="18702.73,15599.58 18695.68,15562.87 18704.24,15530.70 18693.72,15631.22 18699.77,15627.46 18698.32,15617.29 18696.83,15606.18">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="4554.59" y="13424.07" incLanes="-e8_0" intLanes=":n9_0_0" shape="4554.55,13424.11 4589.89,13388.75 4519.28,13459.37">
        <param key="kind" value="terminal:deep_water"/>
    </junction>

    <connection from="-e0" to="e0" fromLane="0" toLane="0" via=":n0_0_0" dir="t" state="M"/>
    <connection from="-e1" to="e2" fromLane="0" toLane="0" via=":n2_2_0" dir="l" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" via=":n2_3_0" dir="t" state="M"/>
    <connection from="-e10" to="-e8" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="-e10" to="e9" fromLane="0" toLane="0" via=":n10_1_0" dir="l" state="M"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" via=":n10_2_0" dir="t" state="M"/>
    <connection from="-e11" to="-e9" fromLane="0" toLane="0" via=":n6_0_0" dir="r" state="M"/>
    <connection from="-e11" to="-e6" fromLane="0" toLane="0" via=":n6_1_0" dir="s" state="M"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" via=":n6_2_0" dir="t" state="M"/>
    <connection from="-e12" to="e13" fromLane="0" toLane="0" via=":n12_0_0" dir="r" state="M"/>
    <connection from="-e12" to="-e11" fromLane="0" toLane="0" via=":n12_1_0" dir="l" state="M"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" via=":n12_2_0" dir="t" state="M"/>
    <connection from="-e13" to="-e11" fromLane="0" toLane="0" via=":n12_6_0" dir="s" state="M"/>
    <connection from="-e13" to="e12" fromLane="0" toLane="0" via=":n12_7_0" dir="l" state="M"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" via=":n12_8_0" dir="t" state="M"/>
    <connection from="-e14" to="-e13" fromLane="0" toLane="0" via=":n14_2_0" dir="s" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" via=":n14_3_0" dir="t" state="M"/>
    <connection from="-e15" to="-e7" fromLane="0" toLane="0" via=":n8_2_0" dir="s" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" via=":n8_3_0" dir="t" state="M"/>
    <connection from="-e16" to="-e15" fromLane="0" toLane="0" via=":n16_6_0" dir="s" state="M"/>
    <connection from="-e16" to="e17" fromLane="0" toLane="0" via=":n16_7_0" dir="l" state="M"/>
    <connection from="-e16" to="e16" fromLane="0" toLane="0" via=":n16_8_0" dir="t" state="M"/>
    <connection from="-e17" to="e16" fromLane="0" toLane="0" via=":n16_0_0" dir="r" state="M"/>
    <connection from="-e17" to="-e15" fromLane="0" toLane="0" via=":n16_1_0" dir="l" state="M"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" via=":n16_2_0" dir="t" state="M"/>
    <connection from="-e18" to="-e12" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="-e18" to="-e16" fromLane="0" toLane="0" via=":n13_1_0" dir="l" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" via=":n13_2_0" dir="t" state="M"/>
    <connection from="-e19" to="-e18" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" via=":n18_1_0" dir="t" state="M"/>
    <connection from="-e2" to="e1" fromLane="0" toLane="0" via=":n2_0_0" dir="r" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" via=":n2_1_0" dir="t" state="M"/>
    <connection from="-e20" to="-e14" fromLane="0" toLane="0" via=":n15_6_0" dir="r" state="M"/>
    <connection from="-e20" to="e21" fromLane="0" toLane="0" via=":n15_7_0" dir="l" state="M"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" via=":n15_8_0" dir="t" state="M"/>
    <connection from="-e21" to="e20" fromLane="0" toLane="0" via=":n15_0_0" dir="r" state="M"/>
    <connection from="-e21" to="-e14" fromLane="0" toLane="0" via=":n15_1_0" dir="s" state="M"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" via=":n15_2_0" dir="t" state="M"/>
    <connection from="-e22" to="e23" fromLane="0" toLane="0" via=":n20_2_0" dir="r" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" via=":n20_3_0" dir="t" state="M"/>
    <connection from="-e23" to="e22" fromLane="0" toLane="0" via=":n20_0_0" dir="l" state="M"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" via=":n20_1_0" dir="t" state="M"/>
    <connection from="-e24" to="-e22" fromLane="0" toLane="0" via=":n11_12_0" dir="r" state="M"/>
    <connection from="-e24" to="-e10" fromLane="0" toLane="0" via=":n11_13_0" dir="s" state="M"/>
    <connection from="-e24" to="-e20" fromLane="0" toLane="0" via=":n11_14_0" dir="l" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" via=":n11_15_0" dir="t" state="M"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" via=":n22_0_0" dir="t" state="M"/>
    <connection from="-e26" to="-e19" fromLane="0" toLane="0" via=":n17_0_0" dir="R" state="M"/>
    <connection from="-e26" to="-e17" fromLane="0" toLane="0" via=":n17_1_0" dir="s" state="M"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" via=":n17_2_0" dir="t" state="M"/>
    <connection from="-e27" to="-e21" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" via=":n19_1_0" dir="t" state="M"/>
    <connection from="-e28" to="-e26" fromLane="0" toLane="0" via=":n24_6_0" dir="s" state="M"/>
    <connection from="-e28" to="e29" fromLane="0" toLane="0" via=":n24_7_0" dir="l" state="M"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" via=":n24_8_0" dir="t" state="M"/>
    <connection from="-e29" to="e28" fromLane="0" toLane="0" via=":n24_0_0" dir="r" state="M"/>
    <connection from="-e29" to="-e26" fromLane="0" toLane="0" via=":n24_1_0" dir="s" state="M"/>
    <connection from="-e29" to="e29" fromLane="0" toLane="0" via=":n24_2_0" dir="t" state="M"/>
    <connection from="-e3" to="-e2" fromLane="0" toLane="0" via=":n1_6_0" dir="r" state="M"/>
    <connection from="-e3" to="-e0" fromLane="0" toLane="0" via=":n1_7_0" dir="s" state="M"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" via=":n1_8_0" dir="t" state="M"/>
    <connection from="-e30" to="e30" fromLane="0" toLane="0" via=":n28_0_0" dir="t" state="M"/>
    <connection from="-e31" to="-e23" fromLane="0" toLane="0" via=":n21_6_0" dir="r" state="M"/>
    <connection from="-e31" to="-e24" fromLane="0" toLane="0" via=":n21_7_0" dir="s" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" via=":n21_8_0" dir="t" state="M"/>
    <connection from="-e32" to="-e30" fromLane="0" toLane="0" via=":n29_6_0" dir="s" state="M"/>
    <connection from="-e32" to="e33" fromLane="0" toLane="0" via=":n29_7_0" dir="l" state="M"/>
    <connection from="-e32" to="e32" fromLane="0" toLane="0" via=":n29_8_0" dir="t" state="M"/>
    <connection from="-e33" to="e32" fromLane="0" toLane="0" via=":n29_0_0" dir="r" state="M"/>
    <connection from="-e33" to="-e30" fromLane="0" toLane="0" via=":n29_1_0" dir="l" state="M"/>
    <connection from="-e33" to="e33" fromLane="0" toLane="0" via=":n29_2_0" dir="t" state="M"/>
    <connection from="-e34" to="-e33" fromLane="0" toLane="0" via=":n23_0_0" dir="s" state="M"/>
    <connection from="-e34" to="-e25" fromLane="0" toLane="0" via=":n23_1_0" dir="l" state="M"/>
    <connection from="-e34" to="e34" fromLane="0" toLane="0" via=":n23_2_0" dir="t" state="M"/>
    <connection from="-e35" to="e35" fromLane="0" toLane="0" via=":n33_0_0" dir="t" state="M"/>
    <connection from="-e36" to="-e35" fromLane="0" toLane="0" via=":n30_0_0" dir="s" state="M"/>
    <connection from="-e36" to="-e31" fromLane="0" toLane="0" via=":n30_1_0" dir="l" state="M"/>
    <connection from="-e36" to="e36" fromLane="0" toLane="0" via=":n30_2_0" dir="t" state="M"/>
    <connection from="-e37" to="-e36" fromLane="0" toLane="0" via=":n25_0_0" dir="r" state="M"/>
    <connection from="-e37" to="-e27" fromLane="0" toLane="0" via=":n25_1_0" dir="s" state="M"/>
    <connection from="-e37" to="e37" fromLane="0" toLane="0" via=":n25_2_0" dir="t" state="M"/>
    <connection from="-e38" to="-e29" fromLane="0" toLane="0" via=":n27_0_0" dir="l" state="M"/>
    <connection from="-e38" to="e38" fromLane="0" toLane="0" via=":n27_1_0" dir="t" state="M"/>
    <connection from="-e39" to="-e38" fromLane="0" toLane="0" via=":n31_0_0" dir="r" state="M"/>
    <connection from="-e39" to="-e32" fromLane="0" toLane="0" via=":n31_1_0" dir="l" state="M"/>
    <connection from="-e39" to="e39" fromLane="0" toLane="0" via=":n31_2_0" dir="t" state="M"/>
    <connection from="-e4" to="-e1" fromLane="0" toLane="0" via=":n3_0_0" dir="l" state="M"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" via=":n3_1_0" dir="t" state="M"/>
    <connection from="-e40" to="e41" fromLane="0" toLane="0" via=":n34_0_0" dir="r" state="M"/>
    <connection from="-e40" to="-e37" fromLane="0" toLane="0" via=":n34_1_0" dir="l" state="M"/>
    <connection from="-e40" to="e40" fromLane="0" toLane="0" via=":n34_2_0" dir="t" state="M"/>
    <connection from="-e41" to="-e37" fromLane="0" toLane="0" via=":n34_6_0" dir="s" state="M"/>
    <connection from="-e41" to="e40" fromLane="0" toLane="0" via=":n34_7_0" dir="l" state="M"/>
    <connection from="-e41" to="e41" fromLane="0" toLane="0" via=":n34_8_0" dir="t" state="M"/>
    <connection from="-e42" to="-e41" fromLane="0" toLane="0" via=":n37_2_0" dir="s" state="M"/>
    <connection from="-e42" to="e42" fromLane="0" toLane="0" via=":n37_3_0" dir="t" state="M"/>
    <connection from="-e43" to="e44" fromLane="0" toLane="0" via=":n26_6_0" dir="s" state="M"/>
    <connection from="-e43" to="-e28" fromLane="0" toLane="0" via=":n26_7_0" dir="r" state="M"/>
    <connection from="-e43" to="e43" fromLane="0" toLane="0" via=":n26_8_0" dir="t" state="M"/>
    <connection from="-e44" to="e43" fromLane="0" toLane="0" via=":n26_0_0" dir="s" state="M"/>
    <connection from="-e44" to="-e28" fromLane="0" toLane="0" via=":n26_1_0" dir="s" state="M"/>
    <connection from="-e44" to="e44" fromLane="0" toLane="0" via=":n26_2_0" dir="t" state="M"/>
    <connection from="-e45" to="-e44" fromLane="0" toLane="0" via=":n40_0_0" dir="l" state="M"/>
    <connection from="-e45" to="e45" fromLane="0" toLane="0" via=":n40_1_0" dir="t" state="M"/>
    <connection from="-e46" to="e47" fromLane="0" toLane="0" via=":n38_3_0" dir="r" state="M"/>
    <connection from="-e46" to="-e42" fromLane="0" toLane="0" via=":n38_4_0" dir="l" state="M"/>
    <connection from="-e46" to="e46" fromLane="0" toLane="0" via=":n38_5_0" dir="t" state="M"/>
    <connection from="-e47" to="-e42" fromLane="0" toLane="0" via=":n38_0_0" dir="s" state="M"/>
    <connection from="-e47" to="e46" fromLane="0" toLane="0" via=":n38_1_0" dir="l" state="M"/>
    <connection from="-e47" to="e47" fromLane="0" toLane="0" via=":n38_2_0" dir="t" state="M"/>
    <connection from="-e48" to="-e46" fromLane="0" toLane="0" via=":n39_0_0" dir="r" state="M"/>
    <connection from="-e48" to="-e43" fromLane="0" toLane="0" via=":n39_1_0" dir="l" state="M"/>
    <connection from="-e48" to="e48" fromLane="0" toLane="0" via=":n39_2_0" dir="t" state="M"/>
    <connection from="-e49" to="-e48" fromLane="0" toLane="0" via=":n43_0_0" dir="s" state="M"/>
    <connection from="-e49" to="e49" fromLane="0" toLane="0" via=":n43_1_0" dir="t" state="M"/>
    <connection from="-e5" to="-e3" fromLane="0" toLane="0" via=":n4_2_0" dir="s" state="M"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" via=":n4_3_0" dir="t" state="M"/>
    <connection from="-e50" to="e50" fromLane="0" toLane="0" via=":n45_0_0" dir="t" state="M"/>
    <connection from="-e51" to="-e50" fromLane="0" toLane="0" via=":n46_0_0" dir="r" state="M"/>
    <connection from="-e51" to="e51" fromLane="0" toLane="0" via=":n46_1_0" dir="t" state="M"/>
    <connection from="-e52" to="e53" fromLane="0" toLane="0" via=":n48_0_0" dir="s" state="M"/>
    <connection from="-e52" to="e52" fromLane="0" toLane="0" via=":n48_1_0" dir="t" state="M"/>
    <connection from="-e53" to="e52" fromLane="0" toLane="0" via=":n48_2_0" dir="s" state="M"/>
    <connection from="-e53" to="e53" fromLane="0" toLane="0" via=":n48_3_0" dir="t" state="M"/>
    <connection from="-e54" to="-e52" fromLane="0" toLane="0" via=":n42_0_0" dir="r" state="M"/>
    <connection from="-e54" to="-e47" fromLane="0" toLane="0" via=":n42_1_0" dir="s" state="M"/>
    <connection from="-e54" to="e54" fromLane="0" toLane="0" via=":n42_2_0" dir="t" state="M"/>
    <connection from="-e55" to="-e54" fromLane="0" toLane="0" via=":n49_0_0" dir="s" state="M"/>
    <connection from="-e55" to="e55" fromLane="0" toLane="0" via=":n49_1_0" dir="t" state="M"/>
    <connection from="-e56" to="e56" fromLane="0" toLane="0" via=":n51_0_0" dir="t" state="M"/>
    <connection from="-e57" to="e57" fromLane="0" toLane="0" via=":n53_0_0" dir="t" state="M"/>
    <connection from="-e58" to="e58" fromLane="0" toLane="0" via=":n55_0_0" dir="t" state="M"/>
    <connection from="-e59" to="-e57" fromLane="0" toLane="0" via=":n54_6_0" dir="r" state="M"/>
    <connection from="-e59" to="-e58" fromLane="0" toLane="0" via=":n54_7_0" dir="s" state="M"/>
    <connection from="-e59" to="e59" fromLane="0" toLane="0" via=":n54_8_0" dir="t" state="M"/>
    <connection from="-e6" to="-e4" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="M"/>
    <connection from="-e6" to="-e5" fromLane="0" toLane="0" via=":n5_7_0" dir="s" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" via=":n5_8_0" dir="t" state="M"/>
    <connection from="-e60" to="-e59" fromLane="0" toLane="0" via=":n56_6_0" dir="s" state="M"/>
    <connection from="-e60" to="e61" fromLane="0" toLane="0" via=":n56_7_0" dir="l" state="M"/>
    <connection from="-e60" to="e60" fromLane="0" toLane="0" via=":n56_8_0" dir="t" state="M"/>
    <connection from="-e61" to="e60" fromLane="0" toLane="0" via=":n56_0_0" dir="r" state="M"/>
    <connection from="-e61" to="-e59" fromLane="0" toLane="0" via=":n56_1_0" dir="l" state="M"/>
    <connection from="-e61" to="e61" fromLane="0" toLane="0" via=":n56_2_0" dir="t" state="M"/>
    <connection from="-e62" to="-e55" fromLane="0" toLane="0" via=":n50_6_0" dir="r" state="M"/>
    <connection from="-e62" to="e63" fromLane="0" toLane="0" via=":n50_7_0" dir="l" state="M"/>
    <connection from="-e62" to="e62" fromLane="0" toLane="0" via=":n50_8_0" dir="t" state="M"/>
    <connection from="-e63" to="e62" fromLane="0" toLane="0" via=":n50_0_0" dir="r" state="M"/>
    <connection from="-e63" to="-e55" fromLane="0" toLane="0" via=":n50_1_0" dir="s" state="M"/>
    <connection from="-e63" to="e63" fromLane="0" toLane="0" via=":n50_2_0" dir="t" state="M"/>
    <connection from="-e64" to="-e62" fromLane="0" toLane="0" via=":n59_0_0" dir="l" state="M"/>
    <connection from="-e64" to="e64" fromLane="0" toLane="0" via=":n59_1_0" dir="t" state="M"/>
    <connection from="-e65" to="-e56" fromLane="0" toLane="0" via=":n52_6_0" dir="s" state="M"/>
    <connection from="-e65" to="e66" fromLane="0" toLane="0" via=":n52_7_0" dir="l" state="M"/>
    <connection from="-e65" to="e65" fromLane="0" toLane="0" via=":n52_8_0" dir="t" state="M"/>
    <connection from="-e66" to="e65" fromLane="0" toLane="0" via=":n52_0_0" dir="r" state="M"/>
    <connection from="-e66" to="-e56" fromLane="0" toLane="0" via=":n52_1_0" dir="l" state="M"/>
    <connection from="-e66" to="e66" fromLane="0" toLane="0" via=":n52_2_0" dir="t" state="M"/>
    <connection from="-e67" to="-e63" fromLane="0" toLane="0" via=":n57_0_0" dir="s" state="M"/>
    <connection from="-e67" to="-e60" fromLane="0" toLane="0" via=":n57_1_0" dir="l" state="M"/>
    <connection from="-e67" to="e67" fromLane="0" toLane="0" via=":n57_2_0" dir="t" state="M"/>
    <connection from="-e68" to="-e61" fromLane="0" toLane="0" via=":n58_0_0" dir="s" state="M"/>
    <connection from="-e68" to="e68" fromLane="0" toLane="0" via=":n58_1_0" dir="t" state="M"/>
    <connection from="-e69" to="-e67" fromLane="0" toLane="0" via=":n63_0_0" dir="s" state="M"/>
    <connection from="-e69" to="e69" fromLane="0" toLane="0" via=":n63_1_0" dir="t" state="M"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" via=":n7_0_0" dir="t" state="M"/>
    <connection from="-e70" to="-e64" fromLane="0" toLane="0" via=":n60_6_0" dir="R" state="M"/>
    <connection from="-e70" to="e71" fromLane="0" toLane="0" via=":n60_7_0" dir="s" state="M"/>
    <connection from="-e70" to="e70" fromLane="0" toLane="0" via=":n60_8_0" dir="t" state="M"/>
    <connection from="-e71" to="e70" fromLane="0" toLane="0" via=":n60_0_0" dir="s" state="M"/>
    <connection from="-e71" to="-e64" fromLane="0" toLane="0" via=":n60_1_0" dir="l" state="M"/>
    <connection from="-e71" to="e71" fromLane="0" toLane="0" via=":n60_2_0" dir="t" state="M"/>
    <connection from="-e72" to="-e71" fromLane="0" toLane="0" via=":n64_0_0" dir="R" state="M"/>
    <connection from="-e72" to="-e69" fromLane="0" toLane="0" via=":n64_1_0" dir="s" state="M"/>
    <connection from="-e72" to="e72" fromLane="0" toLane="0" via=":n64_2_0" dir="t" state="M"/>
    <connection from="-e73" to="e74" fromLane="0" toLane="0" via=":n65_0_0" dir="s" state="M"/>
    <connection from="-e73" to="-e70" fromLane="0" toLane="0" via=":n65_1_0" dir="l" state="M"/>
    <connection from="-e73" to="e73" fromLane="0" toLane="0" via=":n65_2_0" dir="t" state="M"/>
    <connection from="-e74" to="-e70" fromLane="0" toLane="0" via=":n65_6_0" dir="s" state="M"/>
    <connection from="-e74" to="e73" fromLane="0" toLane="0" via=":n65_7_0" dir="L" state="M"/>
    <connection from="-e74" to="e74" fromLane="0" toLane="0" via=":n65_8_0" dir="t" state="M"/>
    <connection from="-e75" to="-e73" fromLane="0" toLane="0" via=":n67_0_0" dir="l" state="M"/>
    <connection from="-e75" to="e75" fromLane="0" toLane="0" via=":n67_1_0" dir="t" state="M"/>
    <connection from="-e76" to="-e75" fromLane="0" toLane="0" via=":n66_0_0" dir="r" state="M"/>
    <connection from="-e76" to="-e72" fromLane="0" toLane="0" via=":n66_1_0" dir="s" state="M"/>
    <connection from="-e76" to="e76" fromLane="0" toLane="0" via=":n66_2_0" dir="t" state="M"/>
    <connection from="-e77" to="-e76" fromLane="0" toLane="0" via=":n69_6_0" dir="r" state="M"/>
    <connection from="-e77" to="e78" fromLane="0" toLane="0" via=":n69_7_0" dir="l" state="M"/>
    <connection from="-e77" to="e77" fromLane="0" toLane="0" via=":n69_8_0" dir="t" state="M"/>
    <connection from="-e78" to="e77" fromLane="0" toLane="0" via=":n69_0_0" dir="r" state="M"/>
    <connection from="-e78" to="-e76" fromLane="0" toLane="0" via=":n69_1_0" dir="s" state="M"/>
    <connection from="-e78" to="e78" fromLane="0" toLane="0" via=":n69_2_0" dir="t" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n9_0_0" dir="t" state="M"/>
    <connection from="-e9" to="e10" fromLane="0" toLane="0" via=":n10_3_0" dir="r" state="M"/>
    <connection from="-e9" to="-e8" fromLane="0" toLane="0" via=":n10_4_0" dir="l" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" via=":n10_5_0" dir="t" state="M"/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="e0" to="-e2" fromLane="0" toLane="0" via=":n1_1_0" dir="l" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" via=":n1_2_0" dir="t" state="M"/>
    <connection from="e1" to="e4" fromLane="0" toLane="0" via=":n3_2_0" dir="r" state="M"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" via=":n3_3_0" dir="t" state="M"/>
    <connection from="e10" to="-e20" fromLane="0" toLane="0" via=":n11_4_0" dir="r" state="M"/>
    <connection from="e10" to="e24" fromLane="0" toLane="0" via=":n11_5_0" dir="s" state="M"/>
    <connection from="e10" to="-e22" fromLane="0" toLane="0" via=":n11_6_0" dir="l" state="M"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" via=":n11_7_0" dir="t" state="M"/>
    <connection from="e11" to="e12" fromLane="0" toLane="0" via=":n12_3_0" dir="r" state="M"/>
    <connection from="e11" to="e13" fromLane="0" toLane="0" via=":n12_4_0" dir="l" state="M"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" via=":n12_5_0" dir="t" state="M"/>
    <connection from="e12" to="-e16" fromLane="0" toLane="0" via=":n13_6_0" dir="r" state="M"/>
    <connection from="e12" to="e18" fromLane="0" toLane="0" via=":n13_7_0" dir="s" state="M"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" via=":n13_8_0" dir="t" state="M"/>
    <connection from="e13" to="e14" fromLane="0" toLane="0" via=":n14_0_0" dir="s" state="M"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" via=":n14_1_0" dir="t" state="M"/>
    <connection from="e14" to="e21" fromLane="0" toLane="0" via=":n15_3_0" dir="s" state="M"/>
    <connection from="e14" to="e20" fromLane="0" toLane="0" via=":n15_4_0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" via=":n15_5_0" dir="t" state="M"/>
    <connection from="e15" to="e17" fromLane="0" toLane="0" via=":n16_3_0" dir="r" state="M"/>
    <connection from="e15" to="e16" fromLane="0" toLane="0" via=":n16_4_0" dir="s" state="M"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" via=":n16_5_0" dir="t" state="M"/>
    <connection from="e16" to="e18" fromLane="0" toLane="0" via=":n13_3_0" dir="r" state="M"/>
    <connection from="e16" to="-e12" fromLane="0" toLane="0" via=":n13_4_0" dir="l" state="M"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" via=":n13_5_0" dir="t" state="M"/>
    <connection from="e17" to="e26" fromLane="0" toLane="0" via=":n17_3_0" dir="s" state="M"/>
    <connection from="e17" to="-e19" fromLane="0" toLane="0" via=":n17_4_0" dir="l" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n17_5_0" dir="t" state="M"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" via=":n18_2_0" dir="s" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" via=":n18_3_0" dir="t" state="M"/>
    <connection from="e19" to="-e17" fromLane="0" toLane="0" via=":n17_6_0" dir="r" state="M"/>
    <connection from="e19" to="e26" fromLane="0" toLane="0" via=":n17_7_0" dir="s" state="M"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" via=":n17_8_0" dir="t" state="M"/>
    <connection from="e2" to="-e0" fromLane="0" toLane="0" via=":n1_3_0" dir="r" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" via=":n1_4_0" dir="l" state="M"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" via=":n1_5_0" dir="t" state="M"/>
    <connection from="e20" to="e24" fromLane="0" toLane="0" via=":n11_0_0" dir="r" state="M"/>
    <connection from="e20" to="-e22" fromLane="0" toLane="0" via=":n11_1_0" dir="s" state="M"/>
    <connection from="e20" to="-e10" fromLane="0" toLane="0" via=":n11_2_0" dir="l" state="M"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" via=":n11_3_0" dir="t" state="M"/>
    <connection from="e21" to="e27" fromLane="0" toLane="0" via=":n19_2_0" dir="s" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" via=":n19_3_0" dir="t" state="M"/>
    <connection from="e22" to="-e10" fromLane="0" toLane="0" via=":n11_8_0" dir="r" state="M"/>
    <connection from="e22" to="-e20" fromLane="0" toLane="0" via=":n11_9_0" dir="s" state="M"/>
    <connection from="e22" to="e24" fromLane="0" toLane="0" via=":n11_10_0" dir="l" state="M"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" via=":n11_11_0" dir="t" state="M"/>
    <connection from="e23" to="e31" fromLane="0" toLane="0" via=":n21_3_0" dir="l" state="M"/>
    <connection from="e23" to="-e24" fromLane="0" toLane="0" via=":n21_4_0" dir="r" state="M"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" via=":n21_5_0" dir="t" state="M"/>
    <connection from="e24" to="e31" fromLane="0" toLane="0" via=":n21_0_0" dir="s" state="M"/>
    <connection from="e24" to="-e23" fromLane="0" toLane="0" via=":n21_1_0" dir="l" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" via=":n21_2_0" dir="t" state="M"/>
    <connection from="e25" to="e34" fromLane="0" toLane="0" via=":n23_3_0" dir="r" state="M"/>
    <connection from="e25" to="-e33" fromLane="0" toLane="0" via=":n23_4_0" dir="l" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" via=":n23_5_0" dir="t" state="M"/>
    <connection from="e26" to="e29" fromLane="0" toLane="0" via=":n24_3_0" dir="s" state="M"/>
    <connection from="e26" to="e28" fromLane="0" toLane="0" via=":n24_4_0" dir="L" state="M"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" via=":n24_5_0" dir="t" state="M"/>
    <connection from="e27" to="e37" fromLane="0" toLane="0" via=":n25_3_0" dir="s" state="M"/>
    <connection from="e27" to="-e36" fromLane="0" toLane="0" via=":n25_4_0" dir="l" state="M"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" via=":n25_5_0" dir="t" state="M"/>
    <connection from="e28" to="e44" fromLane="0" toLane="0" via=":n26_3_0" dir="s" state="M"/>
    <connection from="e28" to="e43" fromLane="0" toLane="0" via=":n26_4_0" dir="l" state="M"/>
    <connection from="e28" to="-e28" fromLane="0" toLane="0" via=":n26_5_0" dir="t" state="M"/>
    <connection from="e29" to="e38" fromLane="0" toLane="0" via=":n27_2_0" dir="s" state="M"/>
    <connection from="e29" to="-e29" fromLane="0" toLane="0" via=":n27_3_0" dir="t" state="M"/>
    <connection from="e3" to="e5" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" via=":n4_1_0" dir="t" state="M"/>
    <connection from="e30" to="e33" fromLane="0" toLane="0" via=":n29_3_0" dir="r" state="M"/>
    <connection from="e30" to="e32" fromLane="0" toLane="0" via=":n29_4_0" dir="s" state="M"/>
    <connection from="e30" to="-e30" fromLane="0" toLane="0" via=":n29_5_0" dir="t" state="M"/>
    <connection from="e31" to="e36" fromLane="0" toLane="0" via=":n30_3_0" dir="r" state="M"/>
    <connection from="e31" to="-e35" fromLane="0" toLane="0" via=":n30_4_0" dir="l" state="M"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" via=":n30_5_0" dir="t" state="M"/>
    <connection from="e32" to="e39" fromLane="0" toLane="0" via=":n31_3_0" dir="r" state="M"/>
    <connection from="e32" to="-e38" fromLane="0" toLane="0" via=":n31_4_0" dir="s" state="M"/>
    <connection from="e32" to="-e32" fromLane="0" toLane="0" via=":n31_5_0" dir="t" state="M"/>
    <connection from="e33" to="-e25" fromLane="0" toLane="0" via=":n23_6_0" dir="r" state="M"/>
    <connection from="e33" to="e34" fromLane="0" toLane="0" via=":n23_7_0" dir="s" state="M"/>
    <connection from="e33" to="-e33" fromLane="0" toLane="0" via=":n23_8_0" dir="t" state="M"/>
    <connection from="e34" to="-e34" fromLane="0" toLane="0" via=":n32_0_0" dir="t" state="M"/>
    <connection from="e35" to="-e31" fromLane="0" toLane="0" via=":n30_6_0" dir="r" state="M"/>
    <connection from="e35" to="e36" fromLane="0" toLane="0" via=":n30_7_0" dir="s" state="M"/>
    <connection from="e35" to="-e35" fromLane="0" toLane="0" via=":n30_8_0" dir="t" state="M"/>
    <connection from="e36" to="-e27" fromLane="0" toLane="0" via=":n25_6_0" dir="r" state="M"/>
    <connection from="e36" to="e37" fromLane="0" toLane="0" via=":n25_7_0" dir="l" state="M"/>
    <connection from="e36" to="-e36" fromLane="0" toLane="0" via=":n25_8_0" dir="t" state="M"/>
    <connection from="e37" to="e40" fromLane="0" toLane="0" via=":n34_3_0" dir="r" state="M"/>
    <connection from="e37" to="e41" fromLane="0" toLane="0" via=":n34_4_0" dir="s" state="M"/>
    <connection from="e37" to="-e37" fromLane="0" toLane="0" via=":n34_5_0" dir="t" state="M"/>
    <connection from="e38" to="-e32" fromLane="0" toLane="0" via=":n31_6_0" dir="s" state="M"/>
    <connection from="e38" to="e39" fromLane="0" toLane="0" via=":n31_7_0" dir="l" state="M"/>
    <connection from="e38" to="-e38" fromLane="0" toLane="0" via=":n31_8_0" dir="t" state="M"/>
    <connection from="e39" to="-e39" fromLane="0" toLane="0" via=":n35_0_0" dir="t" state="M"/>
    <connection from="e4" to="-e5" fromLane="0" toLane="0" via=":n5_3_0" dir="r" state="M"/>
    <connection from="e4" to="e6" fromLane="0" toLane="0" via=":n5_4_0" dir="l" state="M"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" via=":n5_5_0" dir="t" state="M"/>
    <connection from="e40" to="-e40" fromLane="0" toLane="0" via=":n36_0_0" dir="t" state="M"/>
    <connection from="e41" to="e42" fromLane="0" toLane="0" via=":n37_0_0" dir="s" state="M"/>
    <connection from="e41" to="-e41" fromLane="0" toLane="0" via=":n37_1_0" dir="t" state="M"/>
    <connection from="e42" to="e46" fromLane="0" toLane="0" via=":n38_6_0" dir="r" state="M"/>
    <connection from="e42" to="e47" fromLane="0" toLane="0" via=":n38_7_0" dir="s" state="M"/>
    <connection from="e42" to="-e42" fromLane="0" toLane="0" via=":n38_8_0" dir="t" state="M"/>
    <connection from="e43" to="e48" fromLane="0" toLane="0" via=":n39_3_0" dir="r" state="M"/>
    <connection from="e43" to="-e46" fromLane="0" toLane="0" via=":n39_4_0" dir="l" state="M"/>
    <connection from="e43" to="-e43" fromLane="0" toLane="0" via=":n39_5_0" dir="t" state="M"/>
    <connection from="e44" to="e45" fromLane="0" toLane="0" via=":n40_2_0" dir="r" state="M"/>
    <connection from="e44" to="-e44" fromLane="0" toLane="0" via=":n40_3_0" dir="t" state="M"/>
    <connection from="e45" to="-e45" fromLane="0" toLane="0" via=":n41_0_0" dir="t" state="M"/>
    <connection from="e46" to="-e43" fromLane="0" toLane="0" via=":n39_6_0" dir="r" state="M"/>
    <connection from="e46" to="e48" fromLane="0" toLane="0" via=":n39_7_0" dir="l" state="M"/>
    <connection from="e46" to="-e46" fromLane="0" toLane="0" via=":n39_8_0" dir="t" state="M"/>
    <connection from="e47" to="e54" fromLane="0" toLane="0" via=":n42_3_0" dir="s" state="M"/>
    <connection from="e47" to="-e52" fromLane="0" toLane="0" via=":n42_4_0" dir="l" state="M"/>
    <connection from="e47" to="-e47" fromLane="0" toLane="0" via=":n42_5_0" dir="t" state="M"/>
    <connection from="e48" to="e49" fromLane="0" toLane="0" via=":n43_2_0" dir="s" state="M"/>
    <connection from="e48" to="-e48" fromLane="0" toLane="0" via=":n43_3_0" dir="t" state="M"/>
    <connection from="e49" to="-e49" fromLane="0" toLane="0" via=":n44_0_0" dir="t" state="M"/>
    <connection from="e5" to="e6" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="e5" to="-e4" fromLane="0" toLane="0" via=":n5_1_0" dir="l" state="M"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" via=":n5_2_0" dir="t" state="M"/>
    <connection from="e50" to="e51" fromLane="0" toLane="0" via=":n46_2_0" dir="l" state="M"/>
    <connection from="e50" to="-e50" fromLane="0" toLane="0" via=":n46_3_0" dir="t" state="M"/>
    <connection from="e51" to="-e53" fromLane="0" toLane="0" via=":n47_2_0" dir="s" state="M"/>
    <connection from="e51" to="-e51" fromLane="0" toLane="0" via=":n47_3_0" dir="t" state="M"/>
    <connection from="e52" to="-e47" fromLane="0" toLane="0" via=":n42_6_0" dir="r" state="M"/>
    <connection from="e52" to="e54" fromLane="0" toLane="0" via=":n42_7_0" dir="l" state="M"/>
    <connection from="e52" to="-e52" fromLane="0" toLane="0" via=":n42_8_0" dir="t" state="M"/>
    <connection from="e53" to="-e51" fromLane="0" toLane="0" via=":n47_0_0" dir="s" state="M"/>
    <connection from="e53" to="-e53" fromLane="0" toLane="0" via=":n47_1_0" dir="t" state="M"/>
    <connection from="e54" to="e55" fromLane="0" toLane="0" via=":n49_2_0" dir="s" state="M"/>
    <connection from="e54" to="-e54" fromLane="0" toLane="0" via=":n49_3_0" dir="t" state="M"/>
    <connection from="e55" to="e63" fromLane="0" toLane="0" via=":n50_3_0" dir="s" state="M"/>
    <connection from="e55" to="e62" fromLane="0" toLane="0" via=":n50_4_0" dir="l" state="M"/>
    <connection from="e55" to="-e55" fromLane="0" toLane="0" via=":n50_5_0" dir="t" state="M"/>
    <connection from="e56" to="e66" fromLane="0" toLane="0" via=":n52_3_0" dir="r" state="M"/>
    <connection from="e56" to="e65" fromLane="0" toLane="0" via=":n52_4_0" dir="s" state="M"/>
    <connection from="e56" to="-e56" fromLane="0" toLane="0" via=":n52_5_0" dir="t" state="M"/>
    <connection from="e57" to="-e58" fromLane="0" toLane="0" via=":n54_3_0" dir="r" state="M"/>
    <connection from="e57" to="e59" fromLane="0" toLane="0" via=":n54_4_0" dir="l" state="M"/>
    <connection from="e57" to="-e57" fromLane="0" toLane="0" via=":n54_5_0" dir="t" state="M"/>
    <connection from="e58" to="e59" fromLane="0" toLane="0" via=":n54_0_0" dir="s" state="M"/>
    <connection from="e58" to="-e57" fromLane="0" toLane="0" via=":n54_1_0" dir="l" state="M"/>
    <connection from="e58" to="-e58" fromLane="0" toLane="0" via=":n54_2_0" dir="t" state="M"/>
    <connection from="e59" to="e61" fromLane="0" toLane="0" via=":n56_3_0" dir="r" state="M"/>
    <connection from="e59" to="e60" fromLane="0" toLane="0" via=":n56_4_0" dir="s" state="M"/>
    <connection from="e59" to="-e59" fromLane="0" toLane="0" via=":n56_5_0" dir="t" state="M"/>
    <connection from="e6" to="e11" fromLane="0" toLane="0" via=":n6_3_0" dir="s" state="M"/>
    <connection from="e6" to="-e9" fromLane="0" toLane="0" via=":n6_4_0" dir="l" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n6_5_0" dir="t" state="M"/>
    <connection from="e60" to="e67" fromLane="0" toLane="0" via=":n57_3_0" dir="r" state="M"/>
    <connection from="e60" to="-e63" fromLane="0" toLane="0" via=":n57_4_0" dir="l" state="M"/>
    <connection from="e60" to="-e60" fromLane="0" toLane="0" via=":n57_5_0" dir="t" state="M"/>
    <connection from="e61" to="e68" fromLane="0" toLane="0" via=":n58_2_0" dir="s" state="M"/>
    <connection from="e61" to="-e61" fromLane="0" toLane="0" via=":n58_3_0" dir="t" state="M"/>
    <connection from="e62" to="e64" fromLane="0" toLane="0" via=":n59_2_0" dir="r" state="M"/>
    <connection from="e62" to="-e62" fromLane="0" toLane="0" via=":n59_3_0" dir="t" state="M"/>
    <connection from="e63" to="-e60" fromLane="0" toLane="0" via=":n57_6_0" dir="r" state="M"/>
    <connection from="e63" to="e67" fromLane="0" toLane="0" via=":n57_7_0" dir="s" state="M"/>
    <connection from="e63" to="-e63" fromLane="0" toLane="0" via=":n57_8_0" dir="t" state="M"/>
    <connection from="e64" to="e71" fromLane="0" toLane="0" via=":n60_3_0" dir="r" state="M"/>
    <connection from="e64" to="e70" fromLane="0" toLane="0" via=":n60_4_0" dir="s" state="M"/>
    <connection from="e64" to="-e64" fromLane="0" toLane="0" via=":n60_5_0" dir="t" state="M"/>
    <connection from="e65" to="-e68" fromLane="0" toLane="0" via=":n61_0_0" dir="l" state="M"/>
    <connection from="e65" to="-e65" fromLane="0" toLane="0" via=":n61_1_0" dir="t" state="M"/>
    <connection from="e66" to="-e66" fromLane="0" toLane="0" via=":n62_0_0" dir="t" state="M"/>
    <connection from="e67" to="e69" fromLane="0" toLane="0" via=":n63_2_0" dir="s" state="M"/>
    <connection from="e67" to="-e67" fromLane="0" toLane="0" via=":n63_3_0" dir="t" state="M"/>
    <connection from="e68" to="-e65" fromLane="0" toLane="0" via=":n61_2_0" dir="r" state="M"/>
    <connection from="e68" to="-e68" fromLane="0" toLane="0" via=":n61_3_0" dir="t" state="M"/>
    <connection from="e69" to="e72" fromLane="0" toLane="0" via=":n64_3_0" dir="s" state="M"/>
    <connection from="e69" to="-e71" fromLane="0" toLane="0" via=":n64_4_0" dir="l" state="M"/>
    <connection from="e69" to="-e69" fromLane="0" toLane="0" via=":n64_5_0" dir="t" state="M"/>
    <connection from="e7" to="e15" fromLane="0" toLane="0" via=":n8_0_0" dir="s" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n8_1_0" dir="t" state="M"/>
    <connection from="e70" to="e74" fromLane="0" toLane="0" via=":n65_3_0" dir="s" state="M"/>
    <connection from="e70" to="e73" fromLane="0" toLane="0" via=":n65_4_0" dir="r" state="M"/>
    <connection from="e70" to="-e70" fromLane="0" toLane="0" via=":n65_5_0" dir="t" state="M"/>
    <connection from="e71" to="-e69" fromLane="0" toLane="0" via=":n64_6_0" dir="r" state="M"/>
    <connection from="e71" to="e72" fromLane="0" toLane="0" via=":n64_7_0" dir="l" state="M"/>
    <connection from="e71" to="-e71" fromLane="0" toLane="0" via=":n64_8_0" dir="t" state="M"/>
    <connection from="e72" to="e76" fromLane="0" toLane="0" via=":n66_3_0" dir="s" state="M"/>
    <connection from="e72" to="-e75" fromLane="0" toLane="0" via=":n66_4_0" dir="l" state="M"/>
    <connection from="e72" to="-e72" fromLane="0" toLane="0" via=":n66_5_0" dir="t" state="M"/>
    <connection from="e73" to="e75" fromLane="0" toLane="0" via=":n67_2_0" dir="r" state="M"/>
    <connection from="e73" to="-e73" fromLane="0" toLane="0" via=":n67_3_0" dir="t" state="M"/>
    <connection from="e74" to="-e74" fromLane="0" toLane="0" via=":n68_0_0" dir="t" state="M"/>
    <connection from="e75" to="-e72" fromLane="0" toLane="0" via=":n66_6_0" dir="r" state="M"/>
    <connection from="e75" to="e76" fromLane="0" toLane="0" via=":n66_7_0" dir="l" state="M"/>
    <connection from="e75" to="-e75" fromLane="0" toLane="0" via=":n66_8_0" dir="t" state="M"/>
    <connection from="e76" to="e78" fromLane="0" toLane="0" via=":n69_3_0" dir="s" state="M"/>
    <connection from="e76" to="e77" fromLane="0" toLane="0" via=":n69_4_0" dir="l" state="M"/>
    <connection from="e76" to="-e76" fromLane="0" toLane="0" via=":n69_5_0" dir="t" state="M"/>
    <connection from="e77" to="-e77" fromLane="0" toLane="0" via=":n70_0_0" dir="t" state="M"/>
    <connection from="e78" to="-e78" fromLane="0" toLane="0" via=":n71_0_0" dir="t" state="M"/>
    <connection from="e8" to="e9" fromLane="0" toLane="0" via=":n10_6_0" dir="r" state="M"/>
    <connection from="e8" to="e10" fromLane="0" toLane="0" via=":n10_7_0" dir="s" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" via=":n10_8_0" dir="t" state="M"/>
    <connection from="e9" to="-e6" fromLane="0" toLane="0" via=":n6_6_0" dir="r" state="M"/>
    <connection from="e9" to="e11" fromLane="0" toLane="0" via=":n6_7_0" dir="l" state="M"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" via=":n6_8_0" dir="t" state="M"/>

    <connection from=":n0_0" to="e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="-e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2" to="-e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_3" to="-e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4" to="e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_5" to="-e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6" to="-e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_7" to="-e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_8" to="e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_0" to="-e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_1" to="e9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_2" to="e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_3" to="e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_4" to="-e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_5" to="e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_6" to="e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_7" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_8" to="-e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_0" to="e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_1" to="-e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_2" to="-e10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_3" to="-e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_4" to="-e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_5" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_6" to="-e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_7" to="-e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_8" to="-e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_9" to="-e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_10" to="e24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_11" to="-e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_12" to="-e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_13" to="-e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_14" to="-e20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_15" to="e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_0" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_1" to="-e11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_2" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_3" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_4" to="e13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_5" to="-e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_6" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_7" to="e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_8" to="e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_0" to="-e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_1" to="-e16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_2" to="e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_3" to="e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_4" to="-e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_5" to="-e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_6" to="-e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_7" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_8" to="-e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_0" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_1" to="-e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_2" to="-e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_3" to="e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_0" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_1" to="-e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_2" to="e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_3" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_4" to="e20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_5" to="-e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_6" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_7" to="e21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_8" to="e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_0" to="e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n16_1" to="-e15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_2" to="e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_3" to="e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n16_4" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_5" to="-e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_6" to="-e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_7" to="e17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_8" to="e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_0" to="-e19" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n17_1" to="-e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_2" to="e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_3" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_4" to="-e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n17_5" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_6" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n17_7" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_8" to="-e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_0" to="-e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_1" to="e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_2" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_3" to="-e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_0" to="-e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_1" to="e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_2" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_3" to="-e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_0" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1" to="e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_2" to="e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_3" to="e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n20_0" to="e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n20_1" to="e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n20_2" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_3" to="e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_0" to="e31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_1" to="-e23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_2" to="-e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_3" to="e31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_4" to="-e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_5" to="-e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_6" to="-e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_7" to="-e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_8" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_0" to="e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_0" to="-e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_1" to="-e25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_2" to="e34" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_3" to="e34" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_4" to="-e33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_5" to="-e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_6" to="-e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_7" to="e34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_8" to="-e33" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_0" to="e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n24_1" to="-e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_2" to="e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_3" to="e29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_4" to="e28" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n24_5" to="-e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_6" to="-e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_7" to="e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n24_8" to="e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n25_0" to="-e36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_1" to="-e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_2" to="e37" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n25_3" to="e37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_4" to="-e36" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n25_5" to="-e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n25_6" to="-e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_7" to="e37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n25_8" to="-e36" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_0" to="e43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_1" to="-e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_2" to="e44" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_3" to="e44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_4" to="e43" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n26_5" to="-e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_6" to="e44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_7" to="-e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n26_8" to="e43" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n27_0" to="-e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n27_1" to="e38" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n27_2" to="e38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_3" to="-e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n28_0" to="e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n29_0" to="e32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n29_1" to="-e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n29_2" to="e33" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n29_3" to="e33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n29_4" to="e32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n29_5" to="-e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n29_6" to="-e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n29_7" to="e33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n29_8" to="e32" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0" to="-e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1" to="e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_2" to="e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3" to="-e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_0" to="-e35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_1" to="-e31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_2" to="e36" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_3" to="e36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_4" to="-e35" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_5" to="-e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n30_6" to="-e31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_7" to="e36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_8" to="-e35" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n31_0" to="-e38" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n31_1" to="-e32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n31_2" to="e39" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n31_3" to="e39" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n31_4" to="-e38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_5" to="-e32" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n31_6" to="-e32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_7" to="e39" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n31_8" to="-e38" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n32_0" to="-e34" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n33_0" to="e35" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_0" to="e41" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n34_1" to="-e37" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n34_2" to="e40" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_3" to="e40" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n34_4" to="e41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_5" to="-e37" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n34_6" to="-e37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_7" to="e40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n34_8" to="e41" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n35_0" to="-e39" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n36_0" to="-e40" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n37_0" to="e42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n37_1" to="-e41" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n37_2" to="-e41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n37_3" to="e42" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n38_0" to="-e42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n38_1" to="e46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n38_2" to="e47" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n38_3" to="e47" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n38_4" to="-e42" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n38_5" to="e46" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n38_6" to="e46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n38_7" to="e47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n38_8" to="-e42" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n39_0" to="-e46" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n39_1" to="-e43" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n39_2" to="e48" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n39_3" to="e48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n39_4" to="-e46" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n39_5" to="-e43" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n39_6" to="-e43" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n39_7" to="e48" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n39_8" to="-e46" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1" to="-e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_2" to="-e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3" to="e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n40_0" to="-e44" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n40_1" to="e45" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n40_2" to="e45" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n40_3" to="-e44" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n41_0" to="-e45" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n42_0" to="-e52" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n42_1" to="-e47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_2" to="e54" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n42_3" to="e54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_4" to="-e52" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n42_5" to="-e47" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n42_6" to="-e47" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n42_7" to="e54" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n42_8" to="-e52" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n43_0" to="-e48" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_1" to="e49" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n43_2" to="e49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_3" to="-e48" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n44_0" to="-e49" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n45_0" to="e50" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n46_0" to="-e50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n46_1" to="e51" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n46_2" to="e51" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n46_3" to="-e50" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n47_0" to="-e51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n47_1" to="-e53" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n47_2" to="-e53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n47_3" to="-e51" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n48_0" to="e53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n48_1" to="e52" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n48_2" to="e52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n48_3" to="e53" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n49_0" to="-e54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n49_1" to="e55" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n49_2" to="e55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n49_3" to="-e54" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_0" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1" to="-e4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_2" to="-e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_3" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4" to="e6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_5" to="-e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_6" to="-e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_7" to="-e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_8" to="e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n50_0" to="e62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n50_1" to="-e55" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n50_2" to="e63" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n50_3" to="e63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n50_4" to="e62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n50_5" to="-e55" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n50_6" to="-e55" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n50_7" to="e63" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n50_8" to="e62" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n51_0" to="e56" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n52_0" to="e65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n52_1" to="-e56" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n52_2" to="e66" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n52_3" to="e66" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n52_4" to="e65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_5" to="-e56" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n52_6" to="-e56" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_7" to="e66" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n52_8" to="e65" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n53_0" to="e57" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n54_0" to="e59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_1" to="-e57" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n54_2" to="-e58" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n54_3" to="-e58" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n54_4" to="e59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n54_5" to="-e57" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n54_6" to="-e57" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n54_7" to="-e58" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_8" to="e59" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n55_0" to="e58" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n56_0" to="e60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n56_1" to="-e59" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n56_2" to="e61" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n56_3" to="e61" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n56_4" to="e60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n56_5" to="-e59" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n56_6" to="-e59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n56_7" to="e61" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n56_8" to="e60" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n57_0" to="-e63" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n57_1" to="-e60" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n57_2" to="e67" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n57_3" to="e67" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n57_4" to="-e63" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n57_5" to="-e60" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n57_6" to="-e60" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n57_7" to="e67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n57_8" to="-e63" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n58_0" to="-e61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n58_1" to="e68" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n58_2" to="e68" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n58_3" to="-e61" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n59_0" to="-e62" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n59_1" to="e64" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n59_2" to="e64" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n59_3" to="-e62" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_0" to="-e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_1" to="-e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_2" to="e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_3" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_4" to="-e9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_5" to="-e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_6" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_7" to="e11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_8" to="-e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n60_0" to="e70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n60_1" to="-e64" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n60_2" to="e71" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n60_3" to="e71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n60_4" to="e70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n60_5" to="-e64" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n60_6" to="-e64" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n60_7" to="e71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n60_8" to="e70" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n61_0" to="-e68" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n61_1" to="-e65" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n61_2" to="-e65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n61_3" to="-e68" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n62_0" to="-e66" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n63_0" to="-e67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n63_1" to="e69" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n63_2" to="e69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n63_3" to="-e67" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n64_0" to="-e71" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n64_1" to="-e69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n64_2" to="e72" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n64_3" to="e72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n64_4" to="-e71" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n64_5" to="-e69" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n64_6" to="-e69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n64_7" to="e72" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n64_8" to="-e71" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n65_0" to="e74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n65_1" to="-e70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n65_2" to="e73" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n65_3" to="e74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n65_4" to="e73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n65_5" to="-e70" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n65_6" to="-e70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n65_7" to="e73" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n65_8" to="e74" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_0" to="-e75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n66_1" to="-e72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n66_2" to="e76" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_3" to="e76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n66_4" to="-e75" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n66_5" to="-e72" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_6" to="-e72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n66_7" to="e76" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n66_8" to="-e75" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n67_0" to="-e73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n67_1" to="e75" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n67_2" to="e75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n67_3" to="-e73" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n68_0" to="-e74" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n69_0" to="e77" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n69_1" to="-e76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n69_2" to="e78" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n69_3" to="e78" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n69_4" to="e77" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n69_5" to="-e76" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n69_6" to="-e76" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n69_7" to="e78" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n69_8" to="e77" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_0" to="e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n70_0" to="-e77" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n71_0" to="-e78" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_1" to="-e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_2" to="-e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_3" to="e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_0" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
