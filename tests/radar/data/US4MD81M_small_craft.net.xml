<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 14:39:12 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="-366007.34,-4251358.38" convBoundary="0.00,0.00,38354.48,65921.76" origBoundary="-76.541681,38.403148,-76.098263,38.996782" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="19635.07,-12.60 19655.32,-22.49 19669.27,-21.59 19676.91,-9.90 19678.26,12.60"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="74.53" width="50.00" shape="11320.23,17763.95 11307.28,17765.64 11283.34,17769.53 11259.50,17773.84 11246.85,17776.79"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="112.22" width="50.00" shape="11320.23,17763.95 11304.25,17752.77 11277.77,17727.52 11252.97,17700.59 11242.03,17684.42"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11320.23,17763.95 11301.48,17751.45 11295.23,17738.95 11301.48,17726.45 11320.23,17713.95"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="46.82" width="50.00" shape="11291.22,17684.79 11293.12,17697.54 11298.58,17706.66 11307.62,17712.12 11320.23,17713.95"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="102.44" width="50.00" shape="11291.22,17684.79 11285.14,17702.50 11271.26,17733.02 11256.26,17762.43 11246.85,17776.79"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="71.84" width="50.00" shape="11291.22,17684.79 11278.79,17703.14 11266.44,17709.20 11254.19,17702.96 11242.03,17684.42"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="53.05" width="50.00" shape="11224.49,17732.06 11232.05,17725.85 11237.50,17715.84 11240.83,17702.03 11242.03,17684.42"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="97.47" width="50.00" shape="11224.49,17732.06 11240.63,17728.29 11272.16,17722.17 11303.79,17716.46 11320.23,17713.95"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11224.49,17732.06 11246.85,17734.86 11258.03,17743.25 11258.03,17757.22 11246.85,17776.79"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="17.92" width="20.44" shape="15806.38,35018.97 15806.05,35015.38 15808.52,35010.65 15811.00,35005.91 15810.70,35002.29"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="23.99" width="6.99" shape="15806.38,35018.97 15806.81,35014.65 15810.94,35008.30 15815.11,35001.92 15815.63,34997.50"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="15806.38,35018.97 15801.96,34996.87 15806.39,34983.62 15819.64,34979.20 15841.74,34983.62"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" allow="ship" speed="8.00" length="17.79" width="50.00" shape="15825.27,34988.15 15828.86,34988.41 15833.53,34985.87 15838.18,34983.33 15841.74,34983.62"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" allow="ship" speed="8.00" length="211.52" width="6.99" shape="15825.27,34988.15 15767.87,34933.62 15747.13,34917.00 15763.05,34938.30 15815.63,34997.50"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" allow="ship" speed="8.00" length="29.65" width="20.44" shape="15825.27,34988.15 15826.93,34997.15 15825.05,35002.51 15819.64,35004.22 15810.70,35002.29"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" allow="ship" speed="8.00" length="23.59" width="50.00" shape="15820.65,34992.64 15824.87,34992.29 15831.13,34988.19 15837.43,34984.06 15841.74,34983.62"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" allow="ship" speed="6.03" length="13.86" width="20.44" shape="15820.65,34992.64 15810.70,35002.29"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" allow="ship" speed="5.40" length="10.20" width="6.99" shape="15820.65,34992.64 15821.22,34995.73 15820.57,34997.58 15818.71,34998.17 15815.63,34997.50"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="28064.39,29227.61 28068.81,29249.71 28064.39,29262.97 28051.13,29267.39 28029.03,29262.97"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="82.69" width="50.00" shape="16125.77,35241.89 16111.48,35244.76 16084.64,35250.82 16058.08,35256.22 16044.61,35257.11"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="48.67" width="7.43" shape="16079.87,35221.85 16087.46,35227.36 16097.65,35231.31 16110.42,35233.67 16125.77,35234.46"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="5.56" length="10.85" width="7.43" shape="16540.40,35234.46 16543.18,35236.32 16544.11,35238.18 16543.18,35240.03 16540.40,35241.89"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="59.72" width="50.00" shape="13638.83,36996.23 13636.41,36978.88 13629.17,36968.87 13617.12,36966.19 13600.25,36970.85"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="114.09" width="50.00" shape="13638.83,36996.23 13639.66,36977.01 13641.58,36939.24 13643.67,36901.48 13645.06,36882.31"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="72.89" width="50.00" shape="13638.83,36996.23 13651.32,36977.52 13663.80,36971.29 13676.27,36977.54 13688.74,36996.26"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="104.28" width="50.00" shape="13694.09,36892.12 13692.84,36909.76 13691.05,36944.15 13689.44,36978.57 13688.74,36996.26"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" allow="ship" speed="8.00" length="122.62" width="50.00" shape="13694.09,36892.12 13680.19,36905.85 13649.89,36931.87 13618.22,36957.70 13600.25,36970.85"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13694.09,36892.12 13678.16,36908.05 13664.67,36911.73 13653.64,36903.15 13645.06,36882.31"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" allow="ship" speed="8.00" length="79.14" width="50.00" shape="13581.10,36926.50 13607.85,36913.33 13627.43,36901.58 13639.83,36891.24 13645.06,36882.31"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" allow="ship" speed="8.00" length="128.27" width="50.00" shape="13581.10,36926.50 13688.74,36996.26"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" allow="ship" speed="8.00" length="70.55" width="50.00" shape="13581.10,36926.50 13602.52,36930.41 13612.85,36939.10 13612.09,36952.58 13600.25,36970.85"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="37.60" width="25.74" shape="10283.21,39103.56 10281.31,39096.07 10275.84,39090.71 10266.82,39087.48 10254.24,39086.38"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="48.21" width="50.00" shape="10283.21,39103.56 10283.94,39092.66 10285.82,39077.18 10288.12,39062.99 10290.09,39055.95"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="71.71" width="50.00" shape="10283.21,39103.56 10295.76,39085.34 10308.13,39079.39 10320.31,39085.71 10332.31,39104.30"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="15.33" width="50.00" shape="10324.93,39091.83 10324.62,39094.59 10327.34,39097.54 10330.70,39100.75 10332.31,39104.30"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="70.91" width="25.74" shape="10324.93,39091.83 10314.73,39091.40 10292.56,39089.48 10268.90,39087.38 10254.24,39086.38"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="73.04" width="50.00" shape="10324.93,39091.83 10302.76,39095.92 10289.57,39091.31 10285.34,39077.98 10290.09,39055.95"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="36.32" width="50.00" shape="10254.30,39060.87 10261.49,39060.58 10272.72,39059.71 10283.69,39058.18 10290.09,39055.95"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="89.85" width="50.00" shape="10254.30,39060.87 10270.25,39066.73 10296.67,39080.14 10321.41,39094.77 10332.31,39104.30"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="37.26" width="25.74" shape="10254.30,39060.87 10263.85,39067.27 10267.02,39073.65 10263.82,39080.02 10254.24,39086.38"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="83.19" width="50.00" shape="13680.12,37192.02 13662.10,37180.11 13649.22,37164.96 13641.48,37146.59 13638.90,37124.98"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="27.77" width="50.00" shape="13688.67,37124.95 13689.53,37132.14 13692.12,37138.26 13696.44,37143.31 13702.49,37147.30"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="14633.82,37612.98 14645.00,37632.54 14645.00,37646.51 14633.82,37654.89 14611.47,37657.69"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="28.71" width="19.66" shape="0.00,37405.44 -7.37,37400.53 -9.83,37395.61 -7.37,37390.70 -0.00,37385.78"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="7.72" width="19.66" shape="238.52,37408.32 237.00,37407.06 235.34,37406.16 233.53,37405.62 231.56,37405.44"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="22.82" width="19.66" shape="231.56,37385.79 236.43,37386.64 242.54,37388.78 248.37,37391.58 252.42,37394.41"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2858.91,15119.75 2854.49,15097.66 2858.91,15084.40 2872.17,15079.98 2894.26,15084.40"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="25.97" width="19.66" shape="474.84,37647.35 470.72,37644.05 465.97,37638.23 461.43,37632.07 457.97,37627.76"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="15.43" width="25.74" shape="471.86,37613.87 474.58,37616.58 477.48,37619.23 480.59,37621.56 483.95,37623.28"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="45.39" width="50.00" shape="13708.75,44122.75 13697.70,44124.38 13688.45,44129.26 13680.99,44137.40 13675.32,44148.78"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" allow="ship" speed="8.00" length="89.73" width="50.00" shape="13708.75,44122.75 13691.88,44119.78 13663.18,44113.01 13635.54,44105.62 13621.85,44100.82"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" allow="ship" speed="8.00" length="44.12" width="30.21" shape="13708.75,44122.75 13697.42,44115.20 13693.64,44107.65 13697.42,44100.10 13708.75,44092.54"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" allow="ship" speed="8.00" length="58.20" width="30.21" shape="13657.14,44065.90 13666.00,44071.55 13682.40,44080.54 13699.08,44088.88 13708.75,44092.54"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" allow="ship" speed="8.00" length="85.26" width="50.00" shape="13657.14,44065.90 13662.73,44080.14 13669.36,44106.62 13674.42,44133.46 13675.32,44148.78"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" allow="ship" speed="8.00" length="72.49" width="50.00" shape="13657.14,44065.90 13661.41,44087.86 13656.95,44101.00 13643.77,44105.32 13621.85,44100.82"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" allow="ship" speed="8.00" length="33.41" width="50.00" shape="13628.57,44131.63 13630.53,44123.10 13630.06,44115.12 13627.17,44107.69 13621.85,44100.82"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" allow="ship" speed="8.00" length="89.56" width="30.21" shape="13628.57,44131.63 13640.74,44123.06 13666.12,44109.89 13692.77,44097.83 13708.75,44092.54"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" allow="ship" speed="8.00" length="72.72" width="50.00" shape="13628.57,44131.63 13646.69,44118.39 13660.52,44116.83 13670.06,44126.97 13675.32,44148.78"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="5.14" length="9.26" width="6.34" shape="29002.57,42670.36 29003.32,42667.60 29004.57,42666.35 29006.32,42666.60 29008.58,42668.35"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="26.29" width="50.00" shape="26366.49,53012.51 26361.54,53007.81 26356.05,53004.40 26350.02,53002.29 26343.47,53001.46"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="91.88" width="6.34" shape="26366.49,53012.51 26368.38,52998.95 26374.17,52970.08 26380.80,52939.95 26385.22,52922.62"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="8.00" length="72.18" width="50.00" shape="26366.49,53012.51 26364.06,52990.37 26369.57,52977.70 26383.01,52974.51 26404.38,52980.78"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="60.41" width="50.00" shape="26391.05,52924.75 26388.08,52938.75 26389.31,52952.76 26394.74,52966.77 26404.38,52980.78"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="90.38" width="50.00" shape="26391.05,52924.75 26382.75,52940.27 26367.21,52966.27 26351.70,52990.68 26343.47,53001.46"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="5.10" length="9.07" width="6.34" shape="26391.05,52924.75 26388.80,52926.40 26387.07,52926.60 26385.88,52925.34 26385.22,52922.62"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" allow="ship" speed="8.00" length="53.90" width="6.34" shape="26344.75,52952.75 26358.44,52950.57 26369.75,52944.83 26378.67,52935.51 26385.22,52922.62"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" allow="ship" speed="8.00" length="66.17" width="50.00" shape="26344.75,52952.75 26356.40,52956.22 26375.41,52964.50 26394.00,52973.90 26404.38,52980.78"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" allow="ship" speed="8.00" length="71.17" width="50.00" shape="26344.75,52952.75 26362.70,52965.41 26368.47,52977.75 26362.06,52989.77 26343.47,53001.46"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="14.16" width="30.21" shape="14867.96,44130.43 14865.38,44127.74 14862.79,44125.27 14859.93,44123.46 14856.53,44122.75"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="35.79" width="24.31" shape="14856.53,44092.54 14861.29,44093.84 14867.64,44097.72 14875.60,44104.19 14885.15,44113.25"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="62.05" width="50.00" shape="10812.00,53445.23 10810.77,53456.24 10807.92,53475.96 10804.87,53495.66 10803.06,53506.62"/>
    </edge>
    <edge id=":n25_1" function="internal">
        <lane id=":n25_1_0" index="0" allow="ship" speed="8.00" length="93.87" width="19.34" shape="10812.00,53445.23 10799.63,53451.36 10771.74,53462.81 10742.21,53474.20 10724.94,53480.15"/>
    </edge>
    <edge id=":n25_2" function="internal">
        <lane id=":n25_2_0" index="0" allow="ship" speed="8.00" length="72.43" width="50.00" shape="10812.00,53445.23 10799.28,53463.61 10786.77,53469.59 10774.48,53463.17 10762.41,53444.36"/>
    </edge>
    <edge id=":n25_3" function="internal">
        <lane id=":n25_3_0" index="0" allow="ship" speed="8.00" length="46.08" width="50.00" shape="10720.85,53461.54 10738.98,53456.98 10751.95,53452.59 10759.76,53448.39 10762.41,53444.36"/>
    </edge>
    <edge id=":n25_4" function="internal">
        <lane id=":n25_4_0" index="0" allow="ship" speed="8.00" length="94.85" width="50.00" shape="10720.85,53461.54 10737.59,53466.53 10765.83,53480.08 10792.14,53495.62 10803.06,53506.62"/>
    </edge>
    <edge id=":n25_5" function="internal">
        <lane id=":n25_5_0" index="0" allow="ship" speed="8.00" length="27.82" width="19.34" shape="10720.85,53461.54 10728.85,53464.66 10732.19,53468.80 10730.89,53473.96 10724.94,53480.15"/>
    </edge>
    <edge id=":n25_6" function="internal">
        <lane id=":n25_6_0" index="0" allow="ship" speed="8.00" length="43.35" width="19.34" shape="10754.80,53497.38 10754.53,53487.02 10749.46,53480.70 10739.60,53478.41 10724.94,53480.15"/>
    </edge>
    <edge id=":n25_7" function="internal">
        <lane id=":n25_7_0" index="0" allow="ship" speed="8.00" length="53.57" width="50.00" shape="10754.80,53497.38 10756.33,53487.72 10758.89,53470.90 10761.30,53454.06 10762.41,53444.36"/>
    </edge>
    <edge id=":n25_8" function="internal">
        <lane id=":n25_8_0" index="0" allow="ship" speed="8.00" length="71.76" width="50.00" shape="10754.80,53497.38 10770.33,53481.59 10783.55,53477.87 10794.46,53486.21 10803.06,53506.62"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="ship" speed="8.00" length="33.69" width="24.31" shape="15095.21,44375.59 15092.16,44369.78 15088.67,44360.12 15085.18,44350.46 15082.15,44344.62"/>
    </edge>
    <edge id=":n26_1" function="internal">
        <lane id=":n26_1_0" index="0" allow="ship" speed="8.00" length="81.66" width="12.03" shape="15095.21,44375.59 15099.64,44364.43 15112.27,44341.76 15126.55,44318.37 15135.90,44305.03"/>
    </edge>
    <edge id=":n26_2" function="internal">
        <lane id=":n26_2_0" index="0" allow="ship" speed="8.00" length="72.47" width="50.00" shape="15095.21,44375.59 15091.10,44353.61 15095.65,44340.51 15108.86,44336.28 15130.73,44340.94"/>
    </edge>
    <edge id=":n26_3" function="internal">
        <lane id=":n26_3_0" index="0" allow="ship" speed="8.00" length="32.80" width="50.00" shape="15144.41,44313.54 15135.88,44322.92 15130.76,44330.61 15129.05,44336.62 15130.73,44340.94"/>
    </edge>
    <edge id=":n26_4" function="internal">
        <lane id=":n26_4_0" index="0" allow="ship" speed="8.00" length="69.92" width="24.31" shape="15144.41,44313.54 15132.45,44321.46 15112.04,44332.55 15092.26,44341.91 15082.15,44344.62"/>
    </edge>
    <edge id=":n26_5" function="internal">
        <lane id=":n26_5_0" index="0" allow="ship" speed="7.08" length="17.57" width="12.03" shape="15144.41,44313.54 15139.09,44314.60 15135.90,44313.54 15134.84,44310.35 15135.90,44305.03"/>
    </edge>
    <edge id=":n26_6" function="internal">
        <lane id=":n26_6_0" index="0" allow="ship" speed="8.00" length="44.95" width="12.03" shape="15099.33,44327.44 15104.27,44328.69 15112.01,44325.38 15122.56,44317.49 15135.90,44305.03"/>
    </edge>
    <edge id=":n26_7" function="internal">
        <lane id=":n26_7_0" index="0" allow="ship" speed="8.00" length="34.25" width="50.00" shape="15099.33,44327.44 15105.24,44330.54 15115.05,44334.17 15124.85,44337.82 15130.73,44340.94"/>
    </edge>
    <edge id=":n26_8" function="internal">
        <lane id=":n26_8_0" index="0" allow="ship" speed="8.00" length="35.48" width="24.31" shape="15099.33,44327.44 15101.48,44338.18 15099.33,44344.62 15092.89,44346.77 15082.15,44344.62"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" allow="ship" speed="7.08" length="17.57" width="12.03" shape="15337.54,44103.40 15342.85,44102.33 15346.04,44103.40 15347.11,44106.59 15346.04,44111.90"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" allow="ship" speed="8.00" length="72.98" width="50.00" shape="27592.07,57295.26 27576.66,57311.69 27563.31,57315.80 27552.02,57307.58 27542.78,57287.05"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" allow="ship" speed="8.00" length="28.23" width="19.34" shape="5280.77,56339.78 5272.23,56341.49 5267.10,56339.78 5265.39,56334.65 5267.10,56326.11"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="77.80" width="50.00" shape="7426.61,19712.22 7419.88,19700.45 7406.64,19678.82 7393.08,19657.40 7385.41,19646.26"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="107.78" width="50.00" shape="7426.61,19712.22 7430.02,19693.64 7441.36,19660.52 7454.81,19628.20 7464.56,19612.03"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7426.61,19712.22 7431.20,19690.15 7440.46,19679.69 7454.39,19680.81 7472.99,19693.53"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="44.09" width="50.00" shape="7486.92,19656.75 7477.07,19663.54 7471.47,19671.93 7470.11,19681.93 7472.99,19693.53"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="102.47" width="50.00" shape="7486.92,19656.75 7468.46,19657.53 7435.19,19654.99 7402.41,19650.70 7385.41,19646.26"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7486.92,19656.75 7464.56,19653.96 7453.38,19645.57 7453.38,19631.60 7464.56,19612.03"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="46.92" width="50.00" shape="7420.77,19610.90 7429.26,19616.73 7439.39,19618.86 7451.15,19617.29 7464.56,19612.03"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="97.77" width="50.00" shape="7420.77,19610.90 7430.15,19624.65 7447.50,19651.80 7464.54,19679.16 7472.99,19693.53"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="7420.77,19610.90 7425.19,19633.00 7420.77,19646.26 7407.51,19650.67 7385.41,19646.26"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" allow="ship" speed="8.00" length="48.06" width="50.00" shape="9599.43,56865.08 9588.58,56853.04 9578.63,56844.45 9569.60,56839.29 9561.48,56837.57"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" allow="ship" speed="8.00" length="106.07" width="50.00" shape="9599.43,56865.08 9597.42,56846.63 9598.99,56812.26 9602.82,56778.03 9607.60,56759.99"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" allow="ship" speed="8.00" length="72.68" width="50.00" shape="9599.43,56865.08 9597.30,56842.75 9603.02,56830.07 9616.60,56827.04 9638.03,56833.66"/>
    </edge>
    <edge id=":n30_3" function="internal">
        <lane id=":n30_3_0" index="0" allow="ship" speed="8.00" length="43.64" width="50.00" shape="9640.37,56794.45 9633.30,56804.18 9630.55,56813.96 9632.13,56823.78 9638.03,56833.66"/>
    </edge>
    <edge id=":n30_4" function="internal">
        <lane id=":n30_4_0" index="0" allow="ship" speed="8.00" length="90.06" width="50.00" shape="9640.37,56794.45 9626.27,56803.89 9600.75,56818.41 9575.32,56831.73 9561.48,56837.57"/>
    </edge>
    <edge id=":n30_5" function="internal">
        <lane id=":n30_5_0" index="0" allow="ship" speed="8.00" length="69.45" width="50.00" shape="9640.37,56794.45 9619.26,56798.13 9606.75,56793.61 9602.87,56780.89 9607.60,56759.99"/>
    </edge>
    <edge id=":n30_6" function="internal">
        <lane id=":n30_6_0" index="0" allow="ship" speed="8.00" length="53.87" width="50.00" shape="9561.48,56787.57 9570.28,56783.74 9585.06,56775.07 9599.57,56765.75 9607.60,56759.99"/>
    </edge>
    <edge id=":n30_7" function="internal">
        <lane id=":n30_7_0" index="0" allow="ship" speed="8.00" length="89.55" width="50.00" shape="9561.48,56787.57 9575.11,56793.80 9599.84,56808.04 9624.52,56823.56 9638.03,56833.66"/>
    </edge>
    <edge id=":n30_8" function="internal">
        <lane id=":n30_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="9561.48,56787.57 9580.23,56800.07 9586.48,56812.57 9580.23,56825.07 9561.48,56837.57"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="8150.33,56837.57 8131.58,56825.07 8125.33,56812.57 8131.58,56800.07 8150.33,56787.57"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="17514.72,65902.13 17521.12,65923.73 17517.92,65937.33 17505.12,65942.93 17482.72,65940.53"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="21334.28,16275.66 21353.02,16288.15 21359.27,16300.65 21353.02,16313.15 21334.28,16325.65"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="37.07" width="50.00" shape="16768.25,17784.31 16764.10,17775.40 16758.10,17769.04 16750.26,17765.22 16740.57,17763.95"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="89.30" width="50.00" shape="16768.25,17784.31 16769.37,17768.13 16774.67,17739.81 16781.42,17712.01 16786.92,17697.34"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="72.69" width="50.00" shape="16768.25,17784.31 16774.59,17762.79 16784.62,17753.15 16798.35,17755.39 16815.78,17769.52"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="39.29" width="50.00" shape="16821.26,17732.54 16816.09,17739.80 16813.45,17748.39 16813.35,17758.29 16815.78,17769.52"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="86.76" width="50.00" shape="16821.26,17732.54 16807.74,17739.49 16782.03,17750.06 16755.76,17759.72 16740.57,17763.95"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="71.81" width="50.00" shape="16821.26,17732.54 16799.48,17736.62 16786.49,17732.11 16782.31,17719.02 16786.92,17697.34"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="49.37" width="50.00" shape="16740.57,17713.95 16749.42,17711.84 16764.28,17706.95 16778.87,17701.41 16786.92,17697.34"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="94.00" width="50.00" shape="16740.57,17713.95 16755.46,17721.51 16780.35,17738.76 16804.15,17757.49 16815.78,17769.52"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="16740.57,17713.95 16759.32,17726.45 16765.57,17738.95 16759.32,17751.45 16740.57,17763.95"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="3.76" width="50.00" shape="21077.95,27585.60 21080.77,27588.09"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="21.04" width="6.99" shape="21077.95,27585.60 21091.03,27569.13"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="72.97" width="50.00" shape="21077.95,27585.60 21073.86,27563.46 21078.47,27550.27 21091.78,27546.05 21113.80,27550.80"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="11.60" width="50.00" shape="21105.08,27543.15 21107.57,27545.19 21109.57,27546.83 21111.51,27548.54 21113.80,27550.80"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="29.54" width="6.99" shape="21105.08,27543.15 21091.03,27569.13"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="74.62" width="50.00" shape="21105.08,27543.15 21115.86,27563.50 21115.40,27577.77 21103.70,27585.97 21080.77,27588.09"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="22.95" width="50.00" shape="21094.35,27562.98 21113.80,27550.80"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="128.58" width="50.00" shape="21094.35,27562.98 21052.66,27542.61 21036.49,27540.00 21045.87,27555.16 21080.77,27588.09"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="5.40" length="10.20" width="6.99" shape="21094.35,27562.98 21095.82,27565.77 21095.76,27567.72 21094.16,27568.84 21091.03,27569.13"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="53.56" width="50.00" shape="13957.60,35677.39 13951.65,35685.17 13941.90,35699.19 13932.63,35713.47 13928.11,35722.01"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="119.41" width="50.00" shape="13957.60,35677.39 13929.89,35701.05 13903.64,35712.80 13880.65,35708.31 13862.71,35683.28"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="28.68" width="20.44" shape="13957.60,35677.39 13948.91,35679.07 13943.71,35677.31 13942.01,35672.09 13943.80,35663.42"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="43.84" width="20.44" shape="13909.09,35664.60 13914.84,35673.41 13922.54,35676.15 13932.19,35672.82 13943.80,35663.42"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="60.55" width="50.00" shape="13909.09,35664.60 13912.99,35674.83 13919.67,35693.20 13925.81,35711.62 13928.11,35722.01"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="13909.09,35664.60 13904.50,35686.66 13895.25,35697.13 13881.32,35696.00 13862.71,35683.28"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="33.41" width="50.00" shape="13879.09,35712.20 13877.21,35706.27 13871.97,35697.64 13866.20,35689.07 13862.71,35683.28"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="81.12" width="20.44" shape="13879.09,35712.20 13889.11,35703.01 13910.48,35687.29 13932.33,35671.84 13943.80,35663.42"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="13879.09,35712.20 13895.02,35696.27 13908.50,35692.60 13919.53,35701.17 13928.11,35722.01"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="71.44" width="50.00" shape="38349.30,21310.22 38367.65,21322.45 38373.77,21334.68 38367.65,21346.91 38349.30,21359.14"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="54.08" width="50.00" shape="27587.24,28821.15 27579.49,28814.91 27565.50,28804.63 27551.25,28795.00 27542.67,28790.74"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="112.01" width="50.00" shape="27587.24,28821.15 27583.98,28801.98 27583.41,28765.46 27585.22,28728.96 27589.09,28709.84"/>
    </edge>
    <edge id=":n9_2" function="internal">
        <lane id=":n9_2_0" index="0" allow="ship" speed="8.00" length="72.97" width="50.00" shape="27587.24,28821.15 27582.82,28799.07 27587.24,28785.82 27600.49,28781.40 27622.57,28785.81"/>
    </edge>
    <edge id=":n9_3" function="internal">
        <lane id=":n9_3_0" index="0" allow="ship" speed="8.00" length="46.88" width="50.00" shape="27622.79,28744.57 27615.12,28755.04 27612.52,28765.40 27615.01,28775.66 27622.57,28785.81"/>
    </edge>
    <edge id=":n9_4" function="internal">
        <lane id=":n9_4_0" index="0" allow="ship" speed="8.00" length="92.60" width="50.00" shape="27622.79,28744.57 27608.37,28754.48 27582.31,28770.06 27556.46,28784.43 27542.67,28790.74"/>
    </edge>
    <edge id=":n9_5" function="internal">
        <lane id=":n9_5_0" index="0" allow="ship" speed="8.00" length="70.67" width="50.00" shape="27622.79,28744.57 27601.34,28748.53 27588.57,28744.06 27584.49,28731.17 27589.09,28709.84"/>
    </edge>
    <edge id=":n9_6" function="internal">
        <lane id=":n9_6_0" index="0" allow="ship" speed="8.00" length="55.81" width="50.00" shape="27542.91,28740.97 27551.73,28736.59 27566.53,28726.71 27581.06,28716.17 27589.09,28709.84"/>
    </edge>
    <edge id=":n9_7" function="internal">
        <lane id=":n9_7_0" index="0" allow="ship" speed="8.00" length="91.54" width="50.00" shape="27542.91,28740.97 27556.60,28747.09 27582.28,28761.03 27608.18,28776.15 27622.57,28785.81"/>
    </edge>
    <edge id=":n9_8" function="internal">
        <lane id=":n9_8_0" index="0" allow="ship" speed="8.00" length="72.68" width="50.00" shape="27542.91,28740.97 27561.51,28753.50 27567.67,28765.98 27561.39,28778.39 27542.67,28790.74"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" spreadType="center" shape="11241.63,17738.95 11266.63,14382.93 19635.07,-12.60">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="19952.77" width="50.00" shape="11242.03,17684.42 11266.63,14382.93 19635.07,-12.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="657.9"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" spreadType="center" shape="7413.57,19674.42 2858.91,15119.75">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="6401.44" width="50.00" shape="7385.41,19646.26 2858.91,15119.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="842.3"/>
    </edge>
    <edge id="-e10" from="n11" to="n9" priority="1" spreadType="center" shape="28029.03,29262.97 27548.96,28782.87">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="624.81" width="50.00" shape="28029.03,29262.97 27587.24,28821.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="695.3"/>
    </edge>
    <edge id="-e11" from="n7" to="n10" priority="1" spreadType="center" shape="13896.27,35710.38 15102.08,34519.03 15341.79,34519.03 15828.45,34991.23">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="2541.64" width="20.44" shape="13943.80,35663.42 15102.08,34519.03 15341.79,34519.03 15825.27,34988.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="-e12" from="n12" to="n10" priority="1" spreadType="center" shape="16044.61,35257.11 15803.54,35016.14">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="336.84" width="50.00" shape="16044.61,35257.11 15806.38,35018.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="-e13" from="n13" to="n12" priority="1" spreadType="center" shape="16540.40,35241.89 16060.94,35241.89">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="414.63" width="7.43" shape="16540.40,35241.89 16125.77,35241.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="-e14" from="n14" to="n7" priority="1" spreadType="center" shape="13639.27,36911.28 13879.09,35712.20">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="1193.28" width="50.00" shape="13645.06,36882.31 13879.09,35712.20"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1775.3"/>
    </edge>
    <edge id="-e15" from="n15" to="n14" priority="1" spreadType="center" shape="10290.09,39055.95 11506.34,37875.05 13653.63,36893.34">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="3976.54" width="50.00" shape="10290.09,39055.95 11506.34,37875.05 13581.10,36926.50"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1389.4"/>
    </edge>
    <edge id="-e16" from="n16" to="n14" priority="1" spreadType="center" shape="13638.92,37158.49 13638.78,36916.18">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="128.75" width="50.00" shape="13638.90,37124.98 13638.83,36996.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="-e17" from="n17" to="n16" priority="1" spreadType="center" shape="14611.99,37657.95 13652.60,37178.26">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="1041.27" width="50.00" shape="14611.47,37657.69 13680.12,37192.02"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="-e18" from="n19" to="n18" priority="1" spreadType="center" shape="240.12,37405.44 0.00,37405.44">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="231.56" width="19.66" shape="231.56,37405.44 0.00,37405.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e19" from="n20" to="n19" priority="1" spreadType="center" shape="472.68,37642.48 232.76,37402.57">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="310.35" width="19.66" shape="457.97,37627.76 238.52,37408.32"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e2" from="n5" to="n4" priority="1" spreadType="center" shape="16762.41,17721.27 18218.38,16300.65 21334.68,16275.65">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="5115.95" width="50.00" shape="16786.92,17697.34 18218.38,16300.65 21334.28,16275.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="510.9"/>
    </edge>
    <edge id="-e20" from="n15" to="n20" priority="1" spreadType="center" shape="10307.77,39086.49 4314.88,39073.62 474.91,37647.38">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="10035.74" width="25.74" shape="10254.24,39086.38 4314.88,39073.62 474.84,37647.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="103.0"/>
    </edge>
    <edge id="-e21" from="n21" to="n15" priority="1" spreadType="center" shape="13646.10,44125.33 10307.77,40751.63 10282.77,39073.62">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="6359.96" width="50.00" shape="13621.85,44100.82 10307.77,40751.63 10283.21,39103.56"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1100.6"/>
    </edge>
    <edge id="-e22" from="n23" to="n22" priority="1" spreadType="center" shape="26365.72,52976.04 27327.56,50340.25 27327.56,49381.39 27087.85,47703.38 28046.71,46744.52 29005.57,45066.51 29005.57,44587.08 28765.86,44347.36 29005.57,44107.65 29245.29,43388.50 29002.57,42670.36">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="11365.07" width="6.34" shape="26385.22,52922.62 27327.56,50340.25 27327.56,49381.39 27087.85,47703.38 28046.71,46744.52 29005.57,45066.51 29005.57,44587.08 28765.86,44347.36 29005.57,44107.65 29245.29,43388.50 29002.57,42670.36"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="-e23" from="n24" to="n21" priority="1" spreadType="center" shape="14862.55,44122.75 13663.78,44122.75">
        <lane id="-e23_0" index="0" allow="ship" speed="8.00" length="1147.78" width="30.21" shape="14856.53,44122.75 13708.75,44122.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="-e24" from="n25" to="n21" priority="1" spreadType="center" shape="10762.20,53456.55 10787.20,52018.26 13640.29,44099.10">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="9809.18" width="50.00" shape="10762.41,53444.36 10787.20,52018.26 13628.57,44131.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1452.4"/>
    </edge>
    <edge id="-e25" from="n26" to="n24" priority="1" spreadType="center" shape="15093.79,44356.26 14853.76,44116.24">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="302.91" width="24.31" shape="15082.15,44344.62 14867.96,44130.43"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="97.2"/>
    </edge>
    <edge id="-e26" from="n26" to="n27" priority="1" spreadType="center" shape="15097.82,44343.11 15337.61,44103.32">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="285.15" width="12.03" shape="15135.90,44305.03 15337.54,44103.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="-e27" from="n23" to="n26" priority="1" spreadType="center" shape="26368.70,53002.12 25409.84,52977.12 22772.97,50819.68 22053.82,50579.97 16540.37,45785.66 15084.40,44365.04">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="14424.49" width="50.00" shape="26343.47,53001.46 25409.84,52977.12 22772.97,50819.68 22053.82,50579.97 16540.37,45785.66 15095.21,44375.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="401.2"/>
    </edge>
    <edge id="-e28" from="n28" to="n23" priority="1" spreadType="center" shape="27542.62,57287.89 27807.00,55853.71 27807.00,54655.13 26349.72,52993.39">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="4840.84" width="50.00" shape="27542.78,57287.05 27807.00,55853.71 27807.00,54655.13 26366.49,53012.51"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="613.3"/>
    </edge>
    <edge id="-e29" from="n29" to="n25" priority="1" spreadType="center" shape="5266.90,56326.30 5753.17,55853.71 5753.17,55134.56 6472.32,54415.41 10785.10,53447.11">
        <lane id="-e29_0" index="0" allow="ship" speed="8.00" length="6768.28" width="19.34" shape="5267.10,56326.11 5753.17,55853.71 5753.17,55134.56 6472.32,54415.41 10720.85,53461.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="-e3" from="n3" to="n1" priority="1" spreadType="center" shape="7419.87,19634.37 11255.45,17716.58">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="4203.73" width="50.00" shape="7464.56,19612.03 11224.49,17732.06"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="4.50"/>
        <param key="water_width_m" value="4423.6"/>
    </edge>
    <edge id="-e30" from="n30" to="n25" priority="1" spreadType="center" shape="9570.94,56794.89 10307.77,56093.42 10762.60,53452.08">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="3600.97" width="50.00" shape="9607.60,56759.99 10307.77,56093.42 10754.80,53497.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1334.0"/>
    </edge>
    <edge id="-e31" from="n30" to="n31" priority="1" spreadType="center" shape="9588.62,56837.57 8149.89,56837.57">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="1411.15" width="50.00" shape="9561.48,56837.57 8150.33,56837.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e32" from="n32" to="n30" priority="1" spreadType="center" shape="17483.23,65940.96 16060.94,64723.18 9569.27,56828.40">
        <lane id="-e32_0" index="0" allow="ship" speed="8.00" length="12045.27" width="50.00" shape="17482.72,65940.53 16060.94,64723.18 9599.43,56865.08"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_horclr_m" value="210.30"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="water_width_m" value="645.1"/>
    </edge>
    <edge id="-e4" from="n5" to="n1" priority="1" spreadType="center" shape="16780.20,17763.95 11266.63,17763.95">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="5420.34" width="50.00" shape="16740.57,17763.95 11320.23,17763.95"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="-e5" from="n6" to="n5" priority="1" spreadType="center" shape="21078.69,27586.26 19416.95,26128.99 16756.23,17746.44">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="10967.94" width="50.00" shape="21080.77,27588.09 19416.95,26128.99 16768.25,17784.31"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="-e6" from="n7" to="n3" priority="1" spreadType="center" shape="13880.32,35726.98 7407.99,19666.01">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="17219.13" width="50.00" shape="13862.71,35683.28 7426.61,19712.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2697.9"/>
    </edge>
    <edge id="-e7" from="n9" to="n8" priority="1" spreadType="center" shape="27549.60,28748.18 28765.86,27567.28 31402.73,26848.13 34758.74,24211.26 35477.89,23012.69 36676.47,21814.11 38114.76,21334.68 38354.48,21309.68">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="13486.11" width="50.00" shape="27589.09,28709.84 28765.86,27567.28 31402.73,26848.13 34758.74,24211.26 35477.89,23012.69 36676.47,21814.11 38114.76,21334.68 38349.30,21310.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="-e8" from="n10" to="n6" priority="1" spreadType="center" shape="15818.64,35000.81 13424.07,32361.59 15341.79,27087.85 16780.08,26128.99 17978.66,25889.27 21096.62,27564.20">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="15658.47" width="6.99" shape="15815.63,34997.50 13424.07,32361.59 15341.79,27087.85 16780.08,26128.99 17978.66,25889.27 21094.35,27562.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="-e9" from="n9" to="n6" priority="1" spreadType="center" shape="27567.28,28790.86 22293.54,28765.86 21077.28,27584.96">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="6943.49" width="50.00" shape="27542.67,28790.74 22293.54,28765.86 21077.95,27585.60"/>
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
    <edge id="e0" from="n0" to="n1" priority="1" spreadType="center" shape="19678.26,12.60 11266.63,14382.93 11291.63,17738.95">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="19953.14" width="50.00" shape="19678.26,12.60 11266.63,14382.93 11291.22,17684.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="657.9"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" spreadType="center" shape="2894.26,15084.40 7448.93,19639.06">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="6401.44" width="50.00" shape="2894.26,15084.40 7420.77,19610.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="842.3"/>
    </edge>
    <edge id="e10" from="n9" to="n11" priority="1" spreadType="center" shape="27584.29,28747.54 28064.39,29227.61">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="624.81" width="50.00" shape="27622.57,28785.81 28064.39,29227.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="695.3"/>
    </edge>
    <edge id="e11" from="n10" to="n7" priority="1" spreadType="center" shape="15814.00,35005.69 15341.79,34519.03 15102.08,34519.03 13910.72,35724.83">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="2541.46" width="20.44" shape="15810.70,35002.29 15341.79,34519.03 15102.08,34519.03 13957.60,35677.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="e12" from="n10" to="n12" priority="1" spreadType="center" shape="15838.90,34980.78 16079.87,35221.85">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="336.83" width="50.00" shape="15841.74,34983.62 16079.87,35221.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="e13" from="n12" to="n13" priority="1" spreadType="center" shape="16060.94,35234.46 16540.40,35234.46">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="414.63" width="7.43" shape="16125.77,35234.46 16540.40,35234.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="e14" from="n7" to="n14" priority="1" spreadType="center" shape="13928.11,35722.01 13688.30,36921.09">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="1193.28" width="50.00" shape="13928.11,35722.01 13694.09,36892.12"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1775.3"/>
    </edge>
    <edge id="e15" from="n14" to="n15" priority="1" spreadType="center" shape="13673.94,36939.03 11506.34,37875.05 10325.44,39091.30">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="3976.76" width="50.00" shape="13600.25,36970.85 11506.34,37875.05 10324.93,39091.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1389.4"/>
    </edge>
    <edge id="e16" from="n14" to="n16" priority="1" spreadType="center" shape="13688.78,36916.18 13688.65,37158.49">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="128.69" width="50.00" shape="13688.74,36996.26 13688.67,37124.95"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="e17" from="n16" to="n17" priority="1" spreadType="center" shape="13674.96,37133.54 14634.34,37613.24">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="1041.27" width="50.00" shape="13702.49,37147.30 14633.82,37612.98"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="e18" from="n18" to="n19" priority="1" spreadType="center" shape="-0.00,37385.78 240.12,37385.79">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="231.56" width="19.66" shape="-0.00,37385.78 231.56,37385.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e19" from="n19" to="n20" priority="1" spreadType="center" shape="246.67,37388.66 486.58,37628.58">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="310.35" width="19.66" shape="252.42,37394.41 471.86,37613.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e2" from="n4" to="n5" priority="1" spreadType="center" shape="21334.68,16325.65 18218.38,16300.65 16797.76,17756.62">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="5116.56" width="50.00" shape="21334.28,16325.65 18218.38,16300.65 16821.26,17732.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="510.9"/>
    </edge>
    <edge id="e20" from="n20" to="n15" priority="1" spreadType="center" shape="483.95,37623.28 4314.88,39073.62 10307.77,39060.75">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="10035.71" width="25.74" shape="483.95,37623.28 4314.88,39073.62 10254.30,39060.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="103.0"/>
    </edge>
    <edge id="e21" from="n15" to="n21" priority="1" spreadType="center" shape="10332.77,39073.62 10307.77,40751.63 13681.46,44089.97">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="6359.49" width="50.00" shape="10332.31,39104.30 10307.77,40751.63 13657.14,44065.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1100.6"/>
    </edge>
    <edge id="e22" from="n22" to="n23" priority="1" spreadType="center" shape="29008.58,42668.35 29245.29,43388.50 29005.57,44107.65 28765.86,44347.36 29005.57,44587.08 29005.57,45066.51 28046.71,46744.52 27087.85,47703.38 27327.56,49381.39 27327.56,50340.25 26371.68,52978.20">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="11365.08" width="6.34" shape="29008.58,42668.35 29245.29,43388.50 29005.57,44107.65 28765.86,44347.36 29005.57,44587.08 29005.57,45066.51 28046.71,46744.52 27087.85,47703.38 27327.56,49381.39 27327.56,50340.25 26391.05,52924.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="e23" from="n21" to="n24" priority="1" spreadType="center" shape="13663.78,44092.54 14862.55,44092.54">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="1147.78" width="30.21" shape="13708.75,44092.54 14856.53,44092.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="e24" from="n21" to="n25" priority="1" spreadType="center" shape="13687.28,44116.19 10787.20,52018.26 10812.20,53456.55">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="9809.90" width="50.00" shape="13675.32,44148.78 10787.20,52018.26 10812.00,53445.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1452.4"/>
    </edge>
    <edge id="e25" from="n24" to="n26" priority="1" spreadType="center" shape="14870.95,44099.05 15110.97,44339.08">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="302.91" width="24.31" shape="14885.15,44113.25 15099.33,44327.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="97.2"/>
    </edge>
    <edge id="e26" from="n27" to="n26" priority="1" spreadType="center" shape="15346.12,44111.83 15106.33,44351.62">
        <lane id="e26_0" index="0" allow="ship" speed="8.00" length="285.15" width="12.03" shape="15346.04,44111.90 15144.41,44313.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="e27" from="n26" to="n23" priority="1" spreadType="center" shape="15119.75,44329.69 16540.37,45785.66 22053.82,50579.97 22772.97,50819.68 25409.84,52977.12 26368.70,52952.12">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="14425.17" width="50.00" shape="15130.73,44340.94 16540.37,45785.66 22053.82,50579.97 22772.97,50819.68 25409.84,52977.12 26344.75,52952.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="401.2"/>
    </edge>
    <edge id="e28" from="n23" to="n28" priority="1" spreadType="center" shape="26387.68,52960.85 27807.00,54655.13 27807.00,55853.71 27591.94,57296.11">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="4840.28" width="50.00" shape="26404.38,52980.78 27807.00,54655.13 27807.00,55853.71 27592.07,57295.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="613.3"/>
    </edge>
    <edge id="e29" from="n25" to="n29" priority="1" spreadType="center" shape="10789.29,53465.99 6472.32,54415.41 5753.17,55134.56 5753.17,55853.71 5280.58,56339.98">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="6768.23" width="19.34" shape="10724.94,53480.15 6472.32,54415.41 5753.17,55134.56 5753.17,55853.71 5280.77,56339.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="e3" from="n1" to="n3" priority="1" spreadType="center" shape="11277.81,17761.31 7442.23,19679.09">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="4203.73" width="50.00" shape="11246.85,17776.79 7486.92,19656.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="4.50"/>
        <param key="water_width_m" value="4423.6"/>
    </edge>
    <edge id="e30" from="n25" to="n30" priority="1" spreadType="center" shape="10811.79,53461.02 10307.77,56093.42 9606.30,56830.25">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="3601.71" width="50.00" shape="10803.06,53506.62 10307.77,56093.42 9640.37,56794.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1334.0"/>
    </edge>
    <edge id="e31" from="n31" to="n30" priority="1" spreadType="center" shape="8149.89,56787.57 9588.62,56787.57">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="1411.15" width="50.00" shape="8150.33,56787.57 9561.48,56787.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e32" from="n30" to="n32" priority="1" spreadType="center" shape="9607.97,56796.74 16060.94,64723.18 17515.23,65902.55">
        <lane id="e32_0" index="0" allow="ship" speed="8.00" length="12045.15" width="50.00" shape="9638.03,56833.66 16060.94,64723.18 17514.72,65902.13"/>
        <param key="bridge" value="Eastern Channel"/>
        <param key="bridge_horclr_m" value="210.30"/>
        <param key="bridge_verclr_m" value="17.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="vw.vertical_clearance_m" value="17.60"/>
        <param key="water_width_m" value="645.1"/>
    </edge>
    <edge id="e4" from="n1" to="n5" priority="1" spreadType="center" shape="11266.63,17713.95 16780.20,17713.95">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="5420.34" width="50.00" shape="11320.23,17713.95 16740.57,17713.95"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="e5" from="n5" to="n6" priority="1" spreadType="center" shape="16803.93,17731.45 19416.95,26128.99 21111.23,27548.30">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="10957.00" width="50.00" shape="16815.78,17769.52 19416.95,26128.99 21105.08,27543.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="259.4"/>
    </edge>
    <edge id="e6" from="n3" to="n7" priority="1" spreadType="center" shape="7454.37,19647.32 13926.70,35708.30">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="17219.13" width="50.00" shape="7472.99,19693.53 13909.09,35664.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2697.9"/>
    </edge>
    <edge id="e7" from="n8" to="n9" priority="1" spreadType="center" shape="38354.48,21359.68 38114.76,21334.68 36676.47,21814.11 35477.89,23012.69 34758.74,24211.26 31402.73,26848.13 28765.86,27567.28 27584.96,28783.54">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="13486.84" width="50.00" shape="38349.30,21359.14 38114.76,21334.68 36676.47,21814.11 35477.89,23012.69 34758.74,24211.26 31402.73,26848.13 28765.86,27567.28 27622.79,28744.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="e8" from="n6" to="n10" priority="1" spreadType="center" shape="21093.31,27570.36 17978.66,25889.27 16780.08,26128.99 15341.79,27087.85 13424.07,32361.59 15823.81,34996.11">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="15658.23" width="6.99" shape="21091.03,27569.13 17978.66,25889.27 16780.08,26128.99 15341.79,27087.85 13424.07,32361.59 15820.65,34992.64"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="27.9"/>
    </edge>
    <edge id="e9" from="n6" to="n9" priority="1" spreadType="center" shape="21112.64,27549.60 22293.54,28765.86 27567.28,28740.86">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="6942.99" width="50.00" shape="21113.80,27550.80 22293.54,28765.86 27542.91,28740.97"/>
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
    <junction id="df_southeast_a" type="dead_end" x="10799.70" y="64700.20" incLanes="" intLanes="" shape="10817.38,64717.87 10782.02,64682.52"/>
    <junction id="df_southeast_b" type="dead_end" x="12199.70" y="63300.20" incLanes="df_southeast_0" intLanes="" shape="12182.02,63282.52 12217.38,63317.87"/>
    <junction id="n0" type="unregulated" x="19656.67" y="0.00" incLanes="-e0_0" intLanes=":n0_0_0" shape="19656.67,-0.00 19699.82,25.26 19613.44,-25.13">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="11266.63" y="17738.95" incLanes="-e4_0 e0_0 -e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="11320.23,17788.95 11320.23,17688.95 11317.24,17687.95 11316.49,17686.71 11316.23,17684.98 11217.03,17684.23 11216.74,17694.71 11216.01,17702.45 11214.87,17707.45 11213.31,17709.70 11258.03,17799.15 11273.66,17792.84 11288.14,17789.85 11303.11,17788.97">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="15821.22" y="34998.46" incLanes="-e12_0 -e11_0 e8_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_7_0 :n10_8_0" shape="15788.73,35036.67 15859.45,34965.98 15852.22,34965.25 15846.09,34973.44 15839.93,34981.67 15832.61,34981.03 15803.36,35009.41 15804.08,35016.81 15795.98,35023.10 15787.91,35029.36">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n11" type="unregulated" x="28046.71" y="29245.29" incLanes="e10_0" intLanes=":n11_0_0" shape="28046.71,29245.29 28011.35,29280.64 28082.07,29209.93">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n12" type="unregulated" x="16060.94" y="35238.18" incLanes="-e13_0 e12_0" intLanes=":n12_0_0 :n12_1_0" shape="16125.77,35245.61 16125.77,35230.75 16123.38,35229.08 16117.88,35224.10 16109.27,35215.79 16097.53,35204.16 16026.93,35274.79 16046.32,35277.68 16073.61,35266.82 16102.27,35252.65">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n13" type="unregulated" x="16540.37" y="35238.18" incLanes="e13_0" intLanes=":n13_0_0" shape="16540.37,35238.18 16540.37,35230.75 16540.37,35238.18">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n14" type="unregulated" x="13663.78" y="36916.18" incLanes="-e16_0 e14_0 -e15_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_8_0" shape="13613.83,36996.22 13713.74,36996.27 13713.81,36973.67 13714.34,36946.47 13715.78,36919.36 13718.60,36897.02 13620.55,36877.41 13617.17,36880.51 13607.82,36885.90 13592.49,36893.58 13571.19,36903.54 13610.15,36993.80 13612.91,36993.61 13613.60,36994.57">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="10307.77" y="39073.62" incLanes="-e21_0 e15_0 e20_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="10258.20,39103.19 10357.31,39104.68 10342.35,39109.77 10272.67,39038.01 10268.11,39042.64 10264.60,39045.72 10260.54,39047.45 10254.32,39048.00 10254.21,39099.25 10257.18,39100.24 10257.93,39101.47">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="13663.78" y="37155.90" incLanes="-e17_0 e16_0" intLanes=":n16_0_0 :n16_1_0" shape="13668.94,37214.38 13713.67,37124.94 13613.90,37125.00 13617.35,37153.79 13627.68,37178.28 13644.87,37198.48">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n17" type="unregulated" x="14622.64" y="37635.33" incLanes="e17_0" intLanes=":n17_0_0" shape="14622.65,37635.32 14645.00,37590.62 14622.64,37635.34">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n18" type="unregulated" x="0.00" y="37395.61" incLanes="-e18_0" intLanes=":n18_0_0" shape="-0.00,37395.61 0.00,37375.95 0.00,37415.27">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n19" type="unregulated" x="239.72" y="37395.61" incLanes="-e19_0 e18_0" intLanes=":n19_0_0 :n19_1_0" shape="231.56,37415.27 259.37,37387.46 252.65,37381.18 247.12,37377.72 240.76,37376.26 231.56,37375.96">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n2" type="unregulated" x="2876.59" y="15102.08" incLanes="-e1_0" intLanes=":n2_0_0" shape="2876.59,15102.08 2841.23,15137.43 2876.59,15102.08">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="479.43" y="37635.33" incLanes="-e20_0 e19_0" intLanes=":n20_0_0 :n20_1_0" shape="470.28,37659.39 488.51,37611.24 485.43,37610.30 483.21,37609.78 481.21,37608.91 478.81,37606.91 451.02,37634.71 456.63,37642.47 459.30,37649.16 462.64,37654.79">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n21" type="unregulated" x="13663.78" y="44107.65" incLanes="-e23_0 e21_0 -e24_0" intLanes=":n21_0_0 :n21_1_0 :n21_2_0 :n21_3_0 :n21_4_0 :n21_5_0 :n21_6_0 :n21_7_0 :n21_8_0" shape="13708.75,44137.86 13708.75,44077.44 13696.28,44075.10 13689.41,44068.77 13683.75,44059.49 13674.91,44048.32 13604.08,44118.40 13605.32,44120.55 13605.39,44121.74 13605.10,44123.01 13698.79,44157.40 13702.10,44148.85 13704.86,44142.74 13707.08,44139.08">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n22" type="unregulated" x="29005.57" y="42669.36" incLanes="-e22_0" intLanes=":n22_0_0" shape="29005.57,42669.36 29011.60,42667.38 28999.57,42671.39">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n23" type="unregulated" x="26368.70" y="52977.12" incLanes="-e28_0 e22_0 e27_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_8_0" shape="26347.32,53028.57 26423.54,52964.73 26410.28,52948.67 26400.95,52936.84 26395.53,52929.22 26394.03,52925.83 26382.24,52921.53 26379.22,52923.90 26372.07,52925.72 26360.80,52926.99 26345.42,52927.72 26342.81,53026.45 26345.30,53027.02 26346.37,53027.67">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="14862.36" y="44107.65" incLanes="-e25_0 e23_0" intLanes=":n24_0_0 :n24_1_0" shape="14859.36,44139.03 14893.74,44104.65 14881.21,44092.75 14870.83,44084.24 14862.61,44079.14 14856.53,44077.44 14856.53,44137.86 14858.12,44138.04 14858.68,44138.39">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n25" type="unregulated" x="10787.20" y="53456.55" incLanes="e24_0 -e29_0 -e30_0" intLanes=":n25_0_0 :n25_1_0 :n25_2_0 :n25_3_0 :n25_4_0 :n25_5_0 :n25_6_0 :n25_7_0 :n25_8_0" shape="10837.01,53445.66 10737.41,53443.92 10736.22,53445.93 10732.72,53447.97 10726.90,53450.02 10718.77,53452.09 10727.01,53489.59 10729.77,53489.93 10730.29,53491.00 10730.24,53492.67 10827.62,53511.33 10831.13,53494.22 10834.24,53478.66 10836.39,53463.02">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n26" type="unregulated" x="15102.08" y="44347.36" incLanes="-e27_0 e26_0 e25_0" intLanes=":n26_0_0 :n26_1_0 :n26_2_0 :n26_3_0 :n26_4_0 :n26_5_0 :n26_6_0 :n26_7_0 :n26_8_0" shape="15077.31,44393.06 15148.63,44323.48 15147.24,44320.63 15147.60,44319.21 15148.66,44317.79 15131.65,44300.78 15122.33,44309.74 15115.27,44315.74 15110.47,44318.78 15107.92,44318.84 15073.56,44353.21 15078.10,44363.44 15075.37,44373.20 15072.67,44382.93">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n27" type="unregulated" x="15341.79" y="44107.65" incLanes="-e26_0" intLanes=":n27_0_0" shape="15341.79,44107.65 15333.29,44099.14 15341.79,44107.65">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n28" type="unregulated" x="27567.28" y="57292.00" incLanes="e28_0" intLanes=":n28_0_0" shape="27567.28,57292.00 27518.11,57282.94 27616.73,57299.37">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n29" type="unregulated" x="5273.74" y="56333.14" incLanes="e29_0" intLanes=":n29_0_0" shape="5273.74,56333.14 5260.26,56319.27 5287.61,56346.62">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n3" type="unregulated" x="7431.18" y="19656.67" incLanes="-e6_0 e3_0 e1_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0" shape="7403.42,19721.56 7496.18,19684.18 7495.97,19681.21 7496.74,19680.05 7498.10,19679.11 7453.38,19589.67 7447.82,19592.20 7443.48,19593.64 7440.36,19593.98 7438.44,19593.22 7367.73,19663.93 7379.45,19677.13 7388.70,19690.68 7396.39,19705.26">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n30" type="unregulated" x="9588.62" y="56812.57" incLanes="-e32_0 e30_0 e31_0" intLanes=":n30_0_0 :n30_1_0 :n30_2_0 :n30_3_0 :n30_4_0 :n30_5_0 :n30_6_0 :n30_7_0 :n30_8_0" shape="9580.04,56880.86 9657.42,56817.88 9656.35,56815.19 9656.70,56813.88 9657.62,56812.59 9590.38,56741.87 9582.93,56750.28 9577.76,56756.82 9571.68,56761.06 9561.48,56762.57 9561.48,56862.57 9563.96,56863.71 9567.88,56867.14 9573.24,56872.86">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n31" type="unregulated" x="8150.33" y="56812.57" incLanes="-e31_0" intLanes=":n31_0_0" shape="8150.33,56812.57 8150.33,56862.57 8150.33,56812.57">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n32" type="unregulated" x="17499.23" y="65921.76" incLanes="e32_0" intLanes=":n32_0_0" shape="17499.23,65921.76 17466.71,65959.74 17530.72,65882.92">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n4" type="unregulated" x="21334.68" y="16300.65" incLanes="-e2_0" intLanes=":n4_0_0" shape="21334.68,16300.65 21334.28,16350.65 21334.28,16250.66">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="16780.08" y="17738.95" incLanes="-e5_0 e2_0 e4_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="16744.38,17791.74 16839.65,17762.09 16838.48,17757.78 16837.93,17754.40 16838.01,17751.96 16838.72,17750.44 16769.47,17679.45 16762.50,17685.41 16756.64,17688.18 16749.97,17688.96 16740.57,17688.95 16740.57,17788.95 16742.99,17789.64 16743.81,17790.51">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n6" type="unregulated" x="21094.96" y="27567.28" incLanes="-e9_0 e5_0 -e8_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="21060.00,27603.02 21131.73,27533.38 21127.67,27529.35 21124.73,27526.77 21121.66,27524.32 21117.22,27520.70 21089.37,27572.20 21090.53,27579.20 21075.98,27585.84 21060.78,27593.38">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="13903.50" y="35717.61" incLanes="e11_0 e6_0 -e14_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="13964.78,35684.66 13936.62,35656.15 13934.11,35657.33 13933.11,35656.70 13932.28,35655.25 13839.53,35692.63 13843.82,35697.58 13849.30,35699.76 13853.64,35702.03 13854.57,35707.30 13952.62,35726.91 13954.17,35713.41 13954.52,35703.57 13956.97,35694.83">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="38354.48" y="21334.68" incLanes="-e7_0" intLanes=":n8_0_0" shape="38354.49,21334.54 38349.30,21384.27 38349.30,21285.08 38354.49,21334.81">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="27567.28" y="28765.86" incLanes="-e10_0 e7_0 e9_0" intLanes=":n9_0_0 :n9_1_0 :n9_2_0 :n9_3_0 :n9_4_0 :n9_5_0 :n9_6_0 :n9_7_0 :n9_8_0" shape="27569.56,28838.83 27640.25,28768.14 27638.84,28765.34 27639.18,28763.93 27640.21,28762.52 27571.67,28691.90 27564.17,28701.15 27559.33,28708.79 27553.51,28714.01 27543.03,28715.97 27542.55,28815.74 27552.50,28817.62 27558.01,28822.60 27562.54,28829.93">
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
    <connection from="-e11" to="e12" fromLane="0" toLane="0" via=":n10_3_0" dir="s" state="M"/>
    <connection from="-e11" to="-e8" fromLane="0" toLane="0" via=":n10_4_0" dir="r" state="M"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" via=":n10_5_0" dir="t" state="M"/>
    <connection from="-e12" to="e11" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="-e12" to="-e8" fromLane="0" toLane="0" via=":n10_1_0" dir="s" state="M"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" via=":n10_2_0" dir="t" state="M"/>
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
    <connection from="-e8" to="e9" fromLane="0" toLane="0" via=":n6_6_0" dir="s" state="M"/>
    <connection from="-e8" to="-e5" fromLane="0" toLane="0" via=":n6_7_0" dir="r" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n6_8_0" dir="t" state="M"/>
    <connection from="-e9" to="-e5" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="-e9" to="e8" fromLane="0" toLane="0" via=":n6_1_0" dir="R" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" via=":n6_2_0" dir="t" state="M"/>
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
    <connection from="e15" to="e21" fromLane="0" toLane="0" via=":n15_3_0" dir="s" state="M"/>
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
    <connection from="e31" to="-e30" fromLane="0" toLane="0" via=":n30_6_0" dir="s" state="M"/>
    <connection from="e31" to="e32" fromLane="0" toLane="0" via=":n30_7_0" dir="l" state="M"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" via=":n30_8_0" dir="t" state="M"/>
    <connection from="e32" to="-e32" fromLane="0" toLane="0" via=":n32_0_0" dir="t" state="M"/>
    <connection from="e4" to="-e2" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="M"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" via=":n5_7_0" dir="l" state="M"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" via=":n5_8_0" dir="t" state="M"/>
    <connection from="e5" to="e9" fromLane="0" toLane="0" via=":n6_3_0" dir="s" state="M"/>
    <connection from="e5" to="e8" fromLane="0" toLane="0" via=":n6_4_0" dir="l" state="M"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" via=":n6_5_0" dir="t" state="M"/>
    <connection from="e6" to="-e11" fromLane="0" toLane="0" via=":n7_3_0" dir="r" state="M"/>
    <connection from="e6" to="e14" fromLane="0" toLane="0" via=":n7_4_0" dir="s" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n7_5_0" dir="t" state="M"/>
    <connection from="e7" to="e10" fromLane="0" toLane="0" via=":n9_3_0" dir="r" state="M"/>
    <connection from="e7" to="-e9" fromLane="0" toLane="0" via=":n9_4_0" dir="l" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n9_5_0" dir="t" state="M"/>
    <connection from="e8" to="e12" fromLane="0" toLane="0" via=":n10_6_0" dir="s" state="M"/>
    <connection from="e8" to="e11" fromLane="0" toLane="0" via=":n10_7_0" dir="l" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" via=":n10_8_0" dir="t" state="M"/>
    <connection from="e9" to="-e7" fromLane="0" toLane="0" via=":n9_6_0" dir="s" state="M"/>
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
    <connection from=":n10_0" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_1" to="-e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_2" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_3" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_4" to="-e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_5" to="e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_6" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_7" to="e11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_8" to="-e8" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n15_3" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n30_6" to="-e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_7" to="e32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_8" to="-e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n31_0" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n32_0" to="-e32" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n6_0" to="-e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="e8" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n6_2" to="e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_3" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_4" to="e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_5" to="-e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_6" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_7" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_8" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n9_6" to="-e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_7" to="e10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_8" to="-e9" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
