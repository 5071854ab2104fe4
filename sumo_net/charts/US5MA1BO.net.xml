<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 15:09:30 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="US5MA1BO.nod.xml"/>
        <edge-files value="US5MA1BO.edg.xml"/>
    </input>

    <output>
        <output-file value="US5MA1BO.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <junctions>
        <junctions.corner-detail value="3"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="3" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-386946.44,-4567468.61" convBoundary="0.00,0.00,6171.47,8169.52" origBoundary="-70.349438,41.250729,-70.275784,41.324314" projParameter="+proj=utm +zone=19 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="64.27" width="29.34" shape="-10.37,20.74 -14.26,1.30 -10.37,-10.37 1.30,-14.26 20.74,-10.37"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="323.67" width="29.34" shape="220.07,448.55 203.59,399.26 167.38,295.42 130.56,191.86 112.27,143.39"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="293.91" width="50.00" shape="220.07,448.55 449.19,264.47"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="220.07,448.55 237.06,419.33 255.20,408.83 274.49,417.04 294.93,443.97"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="171.45" width="50.00" shape="428.58,336.59 294.93,443.97"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="370.66" width="29.34" shape="428.58,336.59 377.63,306.32 269.95,240.80 162.51,174.87 112.27,143.39"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="428.58,336.59 406.69,310.83 402.83,290.23 416.99,274.77 449.19,264.47"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="341.60" width="50.00" shape="143.39,112.27 191.98,137.35 295.81,189.18 399.88,240.61 449.19,264.47"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="364.70" width="50.00" shape="143.39,112.27 168.51,164.89 220.37,277.57 271.62,390.53 294.93,443.97"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="64.27" width="29.34" shape="143.39,112.27 147.27,131.72 143.39,143.39 131.72,147.28 112.27,143.39"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="273.22" width="50.00" shape="5195.11,3858.23 4929.73,3793.24"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="742.52" width="50.00" shape="5195.11,3858.23 5147.43,3750.95 5043.00,3519.50 4938.05,3288.32 4888.80,3181.83"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" allow="ship" speed="8.00" length="108.90" width="49.71" shape="5195.11,3858.23 5209.42,3827.82 5226.48,3815.85 5246.29,3822.31 5268.86,3847.22"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" allow="ship" speed="8.00" length="789.35" width="49.71" shape="4941.83,3128.80 4994.32,3241.85 5106.39,3487.48 5217.95,3733.38 5268.86,3847.22"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" allow="ship" speed="8.00" length="664.55" width="50.00" shape="4941.83,3128.80 4929.73,3793.24"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4941.83,3128.80 4948.46,3161.95 4941.83,3181.83 4921.95,3188.46 4888.80,3181.83"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" allow="ship" speed="8.00" length="567.68" width="50.00" shape="4869.04,3749.17 4888.80,3181.83"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" allow="ship" speed="8.00" length="411.66" width="49.71" shape="4869.04,3749.17 5268.86,3847.22"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4869.04,3749.17 4900.74,3737.43 4921.42,3740.86 4931.09,3759.46 4929.73,3793.24"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="65.85" width="30.06" shape="45.19,2507.73 28.28,2496.46 22.64,2485.19 28.28,2473.91 45.19,2462.64"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="60.38" width="50.00" shape="1937.35,4082.69 1927.20,4079.22 1909.49,4071.35 1892.00,4062.85 1882.57,4057.52"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="8.06" width="50.00" shape="1932.32,4001.39 1937.35,4007.69"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="113.69" width="50.00" shape="2687.69,6817.77 2678.86,6801.05 2659.19,6768.87 2638.85,6736.96 2628.03,6721.07"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="168.86" width="50.00" shape="2687.69,6817.77 2697.56,6791.94 2719.51,6739.69 2742.01,6687.61 2753.54,6662.32"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2687.69,6817.77 2706.44,6789.65 2725.19,6780.27 2743.94,6789.65 2762.69,6817.77"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="122.77" width="50.00" shape="2814.23,6706.39 2804.93,6724.80 2787.35,6761.72 2770.33,6798.83 2762.69,6817.77"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" allow="ship" speed="8.00" length="186.77" width="50.00" shape="2814.23,6706.39 2628.03,6721.07"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2814.23,6706.39 2782.53,6718.13 2761.85,6714.70 2752.19,6696.10 2753.54,6662.32"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" allow="ship" speed="8.00" length="86.26" width="50.00" shape="2681.07,6668.03 2700.44,6682.52 2718.98,6686.40 2736.68,6679.66 2753.54,6662.32"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" allow="ship" speed="8.00" length="170.59" width="50.00" shape="2681.07,6668.03 2695.31,6692.22 2723.20,6742.35 2750.43,6792.76 2762.69,6817.77"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2681.07,6668.03 2687.69,6701.18 2681.07,6721.07 2661.18,6727.69 2628.03,6721.07"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="122.14" width="26.75" shape="5609.93,6521.47 5590.24,6517.45 5549.98,6512.03 5509.46,6507.29 5488.94,6505.25"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="134.88" width="49.71" shape="5609.93,6521.47 5527.90,6414.41"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="65.15" width="29.74" shape="5609.93,6521.47 5605.99,6501.76 5609.93,6489.93 5621.76,6485.99 5641.47,6489.93"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="140.19" width="29.74" shape="5602.47,6355.33 5608.07,6377.97 5620.65,6423.18 5633.89,6468.11 5641.47,6489.93"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" allow="ship" speed="8.00" length="188.05" width="26.75" shape="5602.47,6355.33 5488.94,6505.25"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" allow="ship" speed="8.00" length="138.93" width="49.71" shape="5602.47,6355.33 5605.98,6398.06 5594.72,6422.15 5568.70,6427.60 5527.90,6414.41"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" allow="ship" speed="8.00" length="72.56" width="49.71" shape="5488.94,6465.12 5505.99,6461.95 5518.16,6452.44 5525.47,6436.60 5527.90,6414.41"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" allow="ship" speed="8.00" length="154.54" width="29.74" shape="5488.94,6465.12 5641.47,6489.93"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" allow="ship" speed="8.00" length="58.60" width="26.75" shape="5488.94,6465.12 5503.99,6475.15 5509.00,6485.19 5503.99,6495.22 5488.94,6505.25"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="448.71" width="25.89" shape="2294.23,6387.27 1845.66,6398.51"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="606.22" width="50.00" shape="2294.23,6387.27 2251.69,6301.13 2161.51,6114.72 2071.95,5928.02 2031.23,5841.07"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2294.23,6387.27 2287.60,6354.12 2294.23,6334.23 2314.12,6327.60 2347.27,6334.23"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="552.86" width="50.00" shape="2106.11,5836.75 2143.41,5916.09 2225.47,6086.04 2308.13,6255.71 2347.27,6334.23"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="619.19" width="25.89" shape="2106.11,5836.75 1845.66,6398.51"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2106.11,5836.75 2089.01,5865.91 2070.83,5876.35 2051.57,5868.07 2031.23,5841.07"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="571.63" width="50.00" shape="1817.86,6371.39 2031.23,5841.07"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="530.71" width="50.00" shape="1817.86,6371.39 2347.27,6334.23"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="56.72" width="25.89" shape="1817.86,6371.39 1834.98,6367.74 1845.32,6371.05 1848.88,6381.30 1845.66,6398.51"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="56.72" width="25.89" shape="139.62,8178.18 122.66,8182.51 112.20,8179.62 108.23,8169.52 110.75,8152.20"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="97.61" width="50.00" shape="2758.25,6840.49 2734.98,6855.08 2712.08,6855.78 2694.63,6843.33 2687.69,6818.49"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="33.42" width="26.75" shape="2762.69,6818.49 2729.88,6812.12"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="65.15" width="29.74" shape="5660.96,6509.41 5664.90,6529.13 5660.96,6540.96 5649.13,6544.90 5629.41,6540.96"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="609.78" width="50.00" shape="3229.49,1343.23 2624.35,1268.20"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="760.26" width="50.00" shape="3229.49,1343.23 3127.13,1280.44 2904.58,1146.06 2681.69,1012.15 2578.36,950.81"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="3229.49,1343.23 3227.03,1309.52 3236.07,1290.61 3256.63,1286.50 3288.69,1297.19"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="ship" speed="8.00" length="806.77" width="50.00" shape="2598.96,878.69 2708.33,944.11 2944.48,1086.98 3180.30,1230.33 3288.69,1297.19"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" allow="ship" speed="8.00" length="390.33" width="50.00" shape="2598.96,878.69 2624.35,1268.20"/>
    </edge>
    <edge id=":n2_5" function="internal">
        <lane id=":n2_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2598.96,878.69 2620.85,904.45 2624.72,925.05 2610.55,940.50 2578.36,950.81"/>
    </edge>
    <edge id=":n2_6" function="internal">
        <lane id=":n2_6_0" index="0" allow="ship" speed="8.00" length="249.09" width="50.00" shape="2594.56,1199.37 2578.36,950.81"/>
    </edge>
    <edge id=":n2_7" function="internal">
        <lane id=":n2_7_0" index="0" allow="ship" speed="8.00" length="700.99" width="50.00" shape="2594.56,1199.37 3288.69,1297.19"/>
    </edge>
    <edge id=":n2_8" function="internal">
        <lane id=":n2_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2594.56,1199.37 2627.82,1205.41 2643.87,1218.89 2642.71,1239.82 2624.35,1268.20"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="304.21" width="50.00" shape="567.11,2158.65 526.80,2186.39 442.37,2245.80 358.26,2305.59 318.90,2334.50"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="311.66" width="50.00" shape="567.11,2158.65 524.18,2184.48 433.95,2239.65 343.92,2295.11 301.59,2321.82"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="295.47" width="50.00" shape="567.11,2158.65 315.30,2004.06"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="567.11,2158.65 533.85,2152.61 517.80,2139.13 518.95,2118.20 537.32,2089.82"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="172.67" width="50.00" shape="390.16,1999.48 537.32,2089.82"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="342.54" width="50.00" shape="390.16,1999.48 379.56,2053.36 355.73,2167.34 331.30,2281.14 318.90,2334.50"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="334.29" width="50.00" shape="390.16,1999.48 301.59,2321.82"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="390.16,1999.48 373.17,2028.70 355.02,2039.20 335.74,2030.99 315.30,2004.06"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="282.99" width="50.00" shape="240.38,2276.96 315.30,2004.06"/>
    </edge>
    <edge id=":n3_9" function="internal">
        <lane id=":n3_9_0" index="0" allow="ship" speed="8.00" length="350.99" width="50.00" shape="240.38,2276.96 287.62,2246.51 388.45,2182.81 489.48,2119.40 537.32,2089.82"/>
    </edge>
    <edge id=":n3_10" function="internal">
        <lane id=":n3_10_0" index="0" allow="ship" speed="8.00" length="97.35" width="50.00" shape="240.38,2276.96 318.90,2334.50"/>
    </edge>
    <edge id=":n3_11" function="internal">
        <lane id=":n3_11_0" index="0" allow="ship" speed="8.00" length="110.82" width="50.00" shape="240.38,2276.96 272.50,2265.22 293.41,2268.78 303.11,2287.65 301.59,2321.82"/>
    </edge>
    <edge id=":n3_12" function="internal">
        <lane id=":n3_12_0" index="0" allow="ship" speed="8.00" length="291.73" width="50.00" shape="258.40,2290.17 268.56,2244.45 288.06,2147.46 306.95,2050.30 315.30,2004.06"/>
    </edge>
    <edge id=":n3_13" function="internal">
        <lane id=":n3_13_0" index="0" allow="ship" speed="8.00" length="343.43" width="50.00" shape="258.40,2290.17 302.56,2257.43 397.23,2189.21 492.21,2121.39 537.32,2089.82"/>
    </edge>
    <edge id=":n3_14" function="internal">
        <lane id=":n3_14_0" index="0" allow="ship" speed="8.00" length="53.54" width="50.00" shape="258.40,2290.17 301.59,2321.82"/>
    </edge>
    <edge id=":n3_15" function="internal">
        <lane id=":n3_15_0" index="0" allow="ship" speed="8.00" length="109.54" width="50.00" shape="258.40,2290.17 290.15,2278.56 310.82,2282.09 320.40,2300.73 318.90,2334.50"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="78.71" width="35.93" shape="6146.32,345.94 6170.19,341.42 6184.43,346.32 6189.05,360.66 6184.05,384.43"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="316.03" width="50.00" shape="4210.84,2503.87 3987.37,2280.41"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="281.97" width="35.93" shape="4210.84,2503.87 4232.03,2222.70"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4210.84,2503.87 4204.21,2470.73 4210.84,2450.84 4230.73,2444.21 4263.87,2450.84"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="189.75" width="50.00" shape="4269.76,2261.18 4263.87,2450.84"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="283.04" width="50.00" shape="4269.76,2261.18 3987.37,2280.41"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="78.71" width="35.93" shape="4269.76,2261.18 4245.90,2265.71 4231.65,2260.80 4227.03,2246.47 4232.03,2222.70"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="191.68" width="35.93" shape="4040.41,2227.37 4232.03,2222.70"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="316.03" width="50.00" shape="4040.41,2227.37 4263.87,2450.84"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4040.41,2227.37 4047.04,2260.52 4040.41,2280.41 4020.52,2287.04 3987.37,2280.41"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="195.30" width="50.00" shape="3982.84,2275.87 3787.53,2275.87"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="347.87" width="50.00" shape="3982.84,2275.87 3945.75,2234.23 3867.38,2145.78 3789.10,2057.25 3752.27,2015.38"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="3982.84,2275.87 3976.21,2242.72 3982.84,2222.84 4002.72,2216.21 4035.87,2222.84"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="338.55" width="50.00" shape="3811.48,1969.34 3847.34,2010.11 3923.50,2096.24 3999.75,2182.29 4035.87,2222.84"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="307.47" width="50.00" shape="3811.48,1969.34 3787.53,2275.87"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="3811.48,1969.34 3813.94,2003.05 3804.90,2021.96 3784.34,2026.07 3752.27,2015.38"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="208.22" width="50.00" shape="3734.50,2222.84 3752.27,2015.38"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="301.37" width="50.00" shape="3734.50,2222.84 4035.87,2222.84"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="3734.50,2222.84 3767.65,2216.21 3787.53,2222.84 3794.16,2242.72 3787.53,2275.87"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="9.49" width="50.00" shape="1930.13,4088.60 1937.55,4082.69"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="106.26" width="50.00" shape="1930.13,4088.60 1935.12,4070.76 1946.91,4038.23 1959.75,4006.10 1967.89,3989.45"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="1930.13,4088.60 1947.23,4059.44 1965.41,4049.00 1984.66,4057.28 2005.00,4084.28"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="46.10" width="50.00" shape="2020.92,4042.48 2013.43,4051.59 2008.28,4061.60 2005.47,4072.49 2005.00,4084.28"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="92.64" width="50.00" shape="2020.92,4042.48 2007.11,4050.26 1979.78,4063.91 1952.19,4076.90 1937.55,4082.69"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="2020.92,4042.48 1987.78,4049.11 1967.89,4042.48 1961.26,4022.59 1967.89,3989.45"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="36.14" width="50.00" shape="1937.55,4007.69 1943.98,4006.55 1951.19,4003.13 1959.15,3997.43 1967.89,3989.45"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="102.71" width="50.00" shape="1937.55,4007.69 1951.49,4018.41 1974.17,4042.66 1995.41,4068.57 2005.00,4084.28"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="1937.55,4007.69 1965.67,4026.44 1975.05,4045.19 1965.67,4063.94 1937.55,4082.69"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="30.65" width="30.06" shape="98.49,2522.69 92.92,2520.35 85.19,2515.21 77.45,2510.07 71.89,2507.73"/>
    </edge>
    <edge id=":n8_1" function="internal">
        <lane id=":n8_1_0" index="0" allow="ship" speed="8.00" length="79.47" width="50.00" shape="98.49,2522.69 68.07,2449.26"/>
    </edge>
    <edge id=":n8_2" function="internal">
        <lane id=":n8_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="98.49,2522.69 70.36,2503.94 60.99,2485.19 70.36,2466.44 98.49,2447.69"/>
    </edge>
    <edge id=":n8_3" function="internal">
        <lane id=":n8_3_0" index="0" allow="ship" speed="8.00" length="49.57" width="30.06" shape="121.11,2502.30 114.05,2503.76 99.28,2505.56 83.12,2507.09 71.89,2507.73"/>
    </edge>
    <edge id=":n8_4" function="internal">
        <lane id=":n8_4_0" index="0" allow="ship" speed="8.00" length="59.11" width="50.00" shape="121.11,2502.30 98.49,2447.69"/>
    </edge>
    <edge id=":n8_5" function="internal">
        <lane id=":n8_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="121.11,2502.30 87.96,2508.93 68.07,2502.30 61.44,2482.41 68.07,2449.26"/>
    </edge>
    <edge id=":n8_6" function="internal">
        <lane id=":n8_6_0" index="0" allow="ship" speed="8.00" length="22.38" width="50.00" shape="71.89,2462.64 65.20,2461.80 62.34,2459.30 63.30,2455.12 68.07,2449.26"/>
    </edge>
    <edge id=":n8_7" function="internal">
        <lane id=":n8_7_0" index="0" allow="ship" speed="8.00" length="30.65" width="50.00" shape="71.89,2462.64 77.45,2460.30 85.19,2455.16 92.92,2450.02 98.49,2447.69"/>
    </edge>
    <edge id=":n8_8" function="internal">
        <lane id=":n8_8_0" index="0" allow="ship" speed="8.00" length="65.85" width="30.06" shape="71.89,2462.64 88.80,2473.91 94.43,2485.19 88.80,2496.46 71.89,2507.73"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="106.40" width="50.00" shape="202.39,2568.28 186.51,2559.75 154.83,2544.24 122.92,2529.34 106.32,2522.69"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="173.50" width="50.00" shape="202.39,2568.28 182.89,2395.88"/>
    </edge>
    <edge id=":n9_2" function="internal">
        <lane id=":n9_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="202.39,2568.28 193.78,2535.59 199.21,2515.34 218.66,2507.53 252.14,2512.15"/>
    </edge>
    <edge id=":n9_3" function="internal">
        <lane id=":n9_3_0" index="0" allow="ship" speed="8.00" length="81.61" width="50.00" shape="243.92,2439.47 233.71,2459.03 231.68,2477.66 237.82,2495.37 252.14,2512.15"/>
    </edge>
    <edge id=":n9_4" function="internal">
        <lane id=":n9_4_0" index="0" allow="ship" speed="8.00" length="160.80" width="50.00" shape="243.92,2439.47 106.32,2522.69"/>
    </edge>
    <edge id=":n9_5" function="internal">
        <lane id=":n9_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="243.92,2439.47 212.32,2451.46 191.61,2448.19 181.80,2429.67 182.89,2395.88"/>
    </edge>
    <edge id=":n9_6" function="internal">
        <lane id=":n9_6_0" index="0" allow="ship" speed="8.00" length="95.80" width="50.00" shape="106.32,2447.69 125.94,2444.45 145.25,2434.73 164.23,2418.55 182.89,2395.88"/>
    </edge>
    <edge id=":n9_7" function="internal">
        <lane id=":n9_7_0" index="0" allow="ship" speed="8.00" length="159.48" width="50.00" shape="106.32,2447.69 130.69,2457.29 179.70,2478.67 228.48,2500.68 252.14,2512.15"/>
    </edge>
    <edge id=":n9_8" function="internal">
        <lane id=":n9_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="106.32,2447.69 134.45,2466.44 143.82,2485.19 134.45,2503.94 106.32,2522.69"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" shape="240.00,250.37 0.00,10.37">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="173.44" width="29.34" shape="112.27,143.39 -10.37,20.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="20.00"/>
        <param key="water_width_m" value="117.3"/>
    </edge>
    <edge id="-e1" from="n2" to="n1" priority="1" shape="3041.75,1057.20 241.75,257.20">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="2235.80" width="50.00" shape="2578.36,950.81 428.58,336.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="-e10" from="n10" to="n5" priority="1" shape="5156.35,3414.02 4116.35,2374.02">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="958.78" width="50.00" shape="4888.80,3181.83 4210.84,2503.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2232.7"/>
    </edge>
    <edge id="-e11" from="n8" to="n11" priority="1" shape="85.19,2492.70 45.19,2492.70">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="26.70" width="30.06" shape="71.89,2507.73 45.19,2507.73"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="120.3"/>
    </edge>
    <edge id="-e12" from="n9" to="n8" priority="1" shape="165.19,2497.69 85.19,2497.69">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="7.84" width="50.00" shape="106.32,2522.69 98.49,2522.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="-e13" from="n12" to="n9" priority="1" shape="1916.89,4054.54 156.89,2494.54">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="2245.18" width="50.00" shape="1882.57,4057.52 202.39,2568.28"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="-e14" from="n13" to="n10" priority="1" shape="2715.07,6757.84 5155.07,3397.84">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="3600.25" width="50.00" shape="2753.54,6662.32 4869.04,3749.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="-e15" from="n14" to="n10" priority="1" shape="5596.40,6493.97 5576.22,6473.80 5572.09,6469.33 5568.16,6464.35 5564.64,6459.08 5561.55,6453.55 5558.89,6447.79 5556.70,6441.85 5554.98,6435.75 5553.74,6429.53 5553.00,6423.24 5552.76,6417.15 5552.76,6115.10 5551.69,6086.19 5548.48,6057.43 5152.89,3407.02">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="2580.76" width="49.71" shape="5527.90,6414.41 5527.90,6115.56 5526.88,6088.03 5523.83,6060.65 5195.11,3858.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="198.9"/>
    </edge>
    <edge id="-e16" from="n7" to="n12" priority="1" shape="1965.19,4057.69 1925.19,4057.69">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="1937.55,4082.69 1937.35,4082.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3831.3"/>
    </edge>
    <edge id="-e17" from="n15" to="n7" priority="1" shape="2072.71,6125.91 1952.71,4045.91">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="1755.39" width="50.00" shape="2031.23,5841.07 1930.13,4088.60"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="2199.9"/>
    </edge>
    <edge id="-e18" from="n16" to="n15" priority="1" shape="120.37,8160.86 475.03,7766.79 486.13,7754.95 2080.55,6120.67">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="2467.22" width="25.89" shape="110.75,8152.20 465.50,7758.03 476.77,7746.00 1817.86,6371.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="103.6"/>
    </edge>
    <edge id="-e19" from="n13" to="n15" priority="1" shape="2716.35,6774.02 2076.35,6134.02">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="472.06" width="50.00" shape="2628.03,6721.07 2294.23,6387.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="-e2" from="n3" to="n1" priority="1" shape="352.71,2205.95 232.71,245.95">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="1558.42" width="50.00" shape="315.30,2004.06 220.07,448.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="-e20" from="n17" to="n14" priority="1" shape="2720.46,6840.46 3083.39,6477.52 3106.75,6455.93 3131.82,6436.16 3158.37,6418.42 3186.24,6402.82 3215.24,6389.45 3245.20,6378.40 3275.93,6369.73 3307.25,6363.50 3338.96,6359.75 3370.74,6358.50 4622.07,6358.50 4653.79,6359.77 4685.44,6363.61 4716.68,6369.98 4747.17,6378.80 4756.59,6381.94 4781.86,6391.31 4806.56,6402.38 4830.46,6415.08 4853.37,6429.27 4868.78,6439.54 4885.51,6449.71 4902.91,6458.37 4920.98,6465.55 4939.58,6471.18 4958.59,6475.23 4977.88,6477.68 4997.44,6478.50 5605.19,6478.50">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="2959.06" width="26.75" shape="2729.88,6812.12 3074.12,6467.88 3098.05,6445.76 3123.96,6425.34 3151.38,6407.01 3180.16,6390.89 3210.11,6377.08 3241.06,6365.67 3272.81,6356.71 3305.16,6350.28 3337.91,6346.40 3370.48,6345.12 4622.34,6345.12 4654.87,6346.43 4687.59,6350.40 4719.88,6356.98 4751.15,6366.03 4761.03,6369.32 4786.93,6378.92 4812.44,6390.36 4837.13,6403.47 4860.61,6418.02 4875.96,6428.26 4891.98,6437.99 4908.37,6446.15 4925.39,6452.91 4942.92,6458.22 4960.83,6462.04 4979.00,6464.34 4997.72,6465.12 5488.94,6465.12"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="107.0"/>
    </edge>
    <edge id="-e21" from="n18" to="n14" priority="1" shape="5639.93,6530.44 5599.93,6490.44">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="27.56" width="29.74" shape="5629.41,6540.96 5609.93,6521.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="119.0"/>
    </edge>
    <edge id="-e22" from="n17" to="n13" priority="1" shape="2712.69,6845.19 2712.69,6765.19">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="0.71" width="50.00" shape="2687.69,6818.49 2687.69,6817.77"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="907.2"/>
    </edge>
    <edge id="-e3" from="n5" to="n4" priority="1" shape="4118.90,2358.77 6158.90,358.77">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="2680.80" width="35.93" shape="4232.03,2222.70 6146.32,345.94"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="143.7"/>
    </edge>
    <edge id="-e4" from="n3" to="n2" priority="1" shape="360.22,2193.71 3040.22,1033.71">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="2241.68" width="50.00" shape="537.32,2089.82 2594.56,1199.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="621.4"/>
    </edge>
    <edge id="-e5" from="n6" to="n2" priority="1" shape="3875.32,2132.86 3035.32,1052.86">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="851.52" width="50.00" shape="3752.27,2015.38 3229.49,1343.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2344.9"/>
    </edge>
    <edge id="-e6" from="n7" to="n6" priority="1" shape="1956.35,4036.35 3876.35,2116.35">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="2498.37" width="50.00" shape="1967.89,3989.45 3734.50,2222.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3770.8"/>
    </edge>
    <edge id="-e7" from="n5" to="n6" priority="1" shape="4116.35,2374.02 3876.35,2134.02">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="6.42" width="50.00" shape="3987.37,2280.41 3982.84,2275.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="4282.0"/>
    </edge>
    <edge id="-e8" from="n8" to="n3" priority="1" shape="76.35,2476.35 356.35,2196.35">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="243.68" width="50.00" shape="68.07,2449.26 240.38,2276.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="-e9" from="n9" to="n3" priority="1" shape="155.01,2477.92 355.01,2197.92">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="129.91" width="50.00" shape="182.89,2395.88 258.40,2290.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" shape="10.37,0.00 250.37,240.00">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="173.44" width="29.34" shape="20.74,-10.37 143.39,112.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="20.00"/>
        <param key="water_width_m" value="117.3"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="1" shape="248.62,233.17 3048.62,1033.17">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="2235.80" width="50.00" shape="449.19,264.47 2598.96,878.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="e10" from="n5" to="n10" priority="1" shape="4134.02,2356.35 5174.02,3396.35">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="958.78" width="50.00" shape="4263.87,2450.84 4941.83,3128.80"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2232.7"/>
    </edge>
    <edge id="e11" from="n11" to="n8" priority="1" shape="45.19,2477.67 85.19,2477.67">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="26.70" width="30.06" shape="45.19,2462.64 71.89,2462.64"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="120.3"/>
    </edge>
    <edge id="e12" from="n8" to="n9" priority="1" shape="85.19,2472.69 165.19,2472.69">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="7.84" width="50.00" shape="98.49,2447.69 106.32,2447.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="e13" from="n9" to="n12" priority="1" shape="173.48,2475.83 1933.48,4035.83">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="2245.18" width="50.00" shape="252.14,2512.15 1932.32,4001.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="e14" from="n10" to="n13" priority="1" shape="5175.30,3412.53 2735.30,6772.53">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="3600.25" width="50.00" shape="4929.73,3793.24 2814.23,6706.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="e15" from="n10" to="n14" priority="1" shape="5177.48,3403.35 5573.13,6054.22 5576.49,6084.35 5577.61,6114.64 5577.61,6416.66 5577.80,6421.28 5578.31,6425.64 5579.17,6429.94 5580.36,6434.16 5581.88,6438.27 5583.71,6442.26 5585.85,6446.08 5588.29,6449.73 5591.00,6453.17 5594.15,6456.57 5613.97,6476.40">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="2532.74" width="49.71" shape="5268.86,3847.22 5597.78,6051.00 5601.30,6082.51 5602.47,6114.18 5602.47,6355.33"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="198.9"/>
    </edge>
    <edge id="e16" from="n12" to="n7" priority="1" shape="1925.19,4032.69 1965.19,4032.69">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="1937.35,4007.69 1937.55,4007.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3831.3"/>
    </edge>
    <edge id="e17" from="n7" to="n15" priority="1" shape="1977.67,4044.47 2097.67,6124.47">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="1755.39" width="50.00" shape="2005.00,4084.28 2106.11,5836.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="2199.9"/>
    </edge>
    <edge id="e18" from="n15" to="n16" priority="1" shape="2089.82,6129.71 495.49,7763.90 484.57,7775.55 130.00,8169.52">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="2465.66" width="25.89" shape="1845.66,6398.51 504.84,7772.85 494.10,7784.30 139.62,8178.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="103.6"/>
    </edge>
    <edge id="e19" from="n15" to="n13" priority="1" shape="2094.02,6116.35 2734.02,6756.35">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="472.06" width="50.00" shape="2347.27,6334.23 2681.07,6668.03"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="e2" from="n1" to="n3" priority="1" shape="257.66,244.42 377.66,2204.42">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="1558.42" width="50.00" shape="294.93,443.97 390.16,1999.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="e20" from="n14" to="n17" priority="1" shape="5605.19,6491.87 4997.16,6491.87 4976.75,6491.02 4956.35,6488.43 4936.24,6484.15 4916.56,6478.19 4897.45,6470.60 4879.05,6461.43 4861.59,6450.83 4846.14,6440.53 4823.79,6426.68 4800.68,6414.40 4776.79,6403.69 4752.15,6394.56 4743.20,6391.57 4713.48,6382.98 4683.30,6376.82 4652.72,6373.12 4621.81,6371.87 3371.00,6371.87 3340.01,6373.09 3309.34,6376.72 3279.06,6382.75 3249.33,6391.13 3220.36,6401.82 3192.31,6414.75 3165.37,6429.84 3139.69,6446.99 3115.44,6466.11 3092.66,6487.16 2729.91,6849.91">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="2927.54" width="26.75" shape="5488.94,6505.25 4996.88,6505.25 4975.63,6504.36 4954.12,6501.63 4932.90,6497.11 4912.15,6490.83 4891.99,6482.82 4872.58,6473.15 4854.41,6462.11 4838.91,6451.78 4817.13,6438.28 4794.80,6426.43 4771.73,6416.08 4747.71,6407.17 4739.22,6404.35 4710.28,6395.98 4681.15,6390.04 4651.64,6386.46 4621.54,6385.25 3371.27,6385.25 3341.06,6386.44 3311.44,6389.94 3282.18,6395.76 3253.47,6403.86 3225.48,6414.18 3198.39,6426.67 3172.36,6441.25 3147.56,6457.82 3124.13,6476.29 3101.94,6496.81 2758.25,6840.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="107.0"/>
    </edge>
    <edge id="e21" from="n14" to="n18" priority="1" shape="5610.44,6479.93 5650.44,6519.93">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="27.56" width="29.74" shape="5641.47,6489.93 5660.96,6509.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="119.0"/>
    </edge>
    <edge id="e22" from="n13" to="n17" priority="1" shape="2737.69,6765.19 2737.69,6845.19">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="0.71" width="50.00" shape="2762.69,6817.77 2762.69,6818.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="907.2"/>
    </edge>
    <edge id="e3" from="n4" to="n5" priority="1" shape="6171.47,371.60 4131.47,2371.60">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="2680.80" width="35.93" shape="6184.05,384.43 4269.76,2261.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="143.7"/>
    </edge>
    <edge id="e4" from="n2" to="n3" priority="1" shape="3050.15,1056.66 370.15,2216.66">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="2241.68" width="50.00" shape="2624.35,1268.20 567.11,2158.65"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="621.4"/>
    </edge>
    <edge id="e5" from="n2" to="n6" priority="1" shape="3055.05,1037.51 3895.05,2117.51">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="851.52" width="50.00" shape="3288.69,1297.19 3811.48,1969.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2344.9"/>
    </edge>
    <edge id="e6" from="n6" to="n7" priority="1" shape="3894.02,2134.02 1974.02,4054.02">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="2498.37" width="50.00" shape="3787.53,2275.87 2020.92,4042.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3770.8"/>
    </edge>
    <edge id="e7" from="n6" to="n5" priority="1" shape="3894.02,2116.35 4134.02,2356.35">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="6.42" width="50.00" shape="4035.87,2222.84 4040.41,2227.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="4282.0"/>
    </edge>
    <edge id="e8" from="n3" to="n8" priority="1" shape="374.02,2214.02 94.02,2494.02">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="255.24" width="50.00" shape="301.59,2321.82 121.11,2502.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="e9" from="n3" to="n9" priority="1" shape="375.36,2212.45 175.36,2492.45">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="129.00" width="50.00" shape="318.90,2334.50 243.92,2439.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>

    <junction id="n0" type="unregulated" x="5.19" y="5.19" incLanes="-e0_0" intLanes=":n0_0_0" shape="10.37,-0.00 -20.75,31.12 -0.00,10.37" radius="29.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="245.19" y="245.19" incLanes="-e2_0 -e1_0 e0_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="195.11,450.08 319.88,442.44 421.72,360.62 456.06,240.43 401.17,218.38 302.52,175.22 205.07,130.03 153.76,101.89 101.89,153.76 123.70,204.01 154.56,299.19 182.39,395.74" radius="113.10">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="5165.19" y="3405.19" incLanes="-e15_0 e10_0 -e14_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_7_0 :n10_8_0" shape="5170.52,3861.90 5293.44,3843.55 5242.19,3721.16 5131.72,3474.69 5018.63,3229.55 4959.51,3111.12 4871.12,3199.51 4848.82,3734.48 4949.96,3807.93" radius="300.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n11" type="unregulated" x="45.19" y="2485.19" incLanes="-e11_0" intLanes=":n11_0_0" shape="45.19,2477.67 45.19,2522.76 45.19,2492.70" radius="13.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n12" type="unregulated" x="1925.19" y="4045.19" incLanes="-e16_0 e13_0" intLanes=":n12_0_0 :n12_1_0" shape="1948.90,4107.69 1948.90,3982.69 1865.98,4076.23 1883.32,4088.14 1905.08,4098.18 1928.03,4105.10" radius="13.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n13" type="unregulated" x="2725.19" y="6765.19" incLanes="-e22_0 e14_0 e19_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_8_0" shape="2662.69,6817.77 2787.69,6817.77 2792.93,6794.96 2805.56,6767.64 2820.95,6741.21 2834.46,6721.08 2733.31,6647.63 2725.05,6656.55 2716.89,6659.95 2708.30,6657.87 2698.74,6650.36 2610.36,6738.74 2625.99,6755.03 2643.15,6775.51 2657.00,6797.36" radius="26.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="5605.19" y="6485.19" incLanes="-e21_0 e15_0 -e20_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_8_0" shape="5599.41,6531.99 5651.99,6479.41 5640.68,6453.01 5633.03,6410.27 5628.69,6366.17 5627.32,6335.64 5504.12,6433.24 5504.00,6441.34 5501.42,6447.12 5496.41,6450.59 5488.94,6451.75 5488.94,6518.62 5514.26,6518.23 5546.92,6518.68 5578.21,6522.44" radius="18.90">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="2085.19" y="6125.19" incLanes="-e19_0 e17_0 -e18_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="2276.56,6404.94 2364.94,6316.56 2321.14,6237.41 2241.92,6078.66 2165.73,5918.55 2131.07,5835.31 2006.27,5842.51 1808.60,6362.35 1854.93,6407.55" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="125.19" y="8165.19" incLanes="e18_0" intLanes=":n16_0_0" shape="120.37,8160.86 149.24,8186.84 130.00,8169.52" radius="25.90">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n17" type="unregulated" x="2725.19" y="6845.19" incLanes="e20_0 e22_0" intLanes=":n17_0_0 :n17_1_0" shape="2767.71,6849.95 2720.42,6802.66 2787.69,6818.49 2662.69,6818.49" radius="26.70">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n18" type="unregulated" x="5645.19" y="6525.19" incLanes="e21_0" intLanes=":n18_0_0" shape="5639.93,6530.44 5671.47,6498.90 5650.44,6519.93" radius="18.90">
        <param key="kind" value="terminal:ACHARE"/>
    </junction>
    <junction id="n2" type="unregulated" x="3045.19" y="1045.19" incLanes="-e5_0 e1_0 -e4_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0 :n2_4_0 :n2_5_0 :n2_6_0 :n2_7_0 :n2_8_0" shape="3209.76,1358.58 3308.43,1281.84 3195.55,1207.73 2960.39,1063.42 2723.59,921.52 2605.83,854.65 2571.49,974.84 2584.63,1176.43 2634.28,1291.14" radius="300.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n3" type="unregulated" x="365.19" y="2205.19" incLanes="e4_0 e2_0 -e8_0 -e9_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0 :n3_9_0 :n3_10_0 :n3_11_0 :n3_12_0 :n3_13_0 :n3_14_0 :n3_15_0" shape="577.04,2181.59 527.39,2066.88 415.12,1997.95 290.35,2005.59 219.98,2262.01 339.07,2349.28 379.15,2315.90 454.90,2261.53 532.22,2209.12" radius="114.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="6165.19" y="365.19" incLanes="-e3_0" intLanes=":n4_0_0" shape="6171.47,371.60 6133.74,333.12 6158.90,358.77" radius="35.90">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="4125.19" y="2365.19" incLanes="-e10_0 e3_0 e7_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="4193.16,2521.55 4281.55,2433.16 4282.34,2274.01 4219.45,2209.87 4058.08,2209.70 3969.70,2298.08" radius="113.10">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n6" type="unregulated" x="3885.19" y="2125.19" incLanes="-e7_0 e5_0 -e6_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="3965.16,2293.55 4053.55,2205.16 4013.51,2161.23 3941.51,2080.34 3869.94,1999.07 3831.21,1953.99 3732.54,2030.73 3716.82,2205.16 3805.21,2293.55" radius="113.10">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="1965.19" y="4045.19" incLanes="-e17_0 e6_0 e16_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="1905.17,4090.04 2029.96,4082.84 2030.21,4076.44 2031.74,4070.53 2034.53,4065.10 2038.60,4060.16 1950.21,3971.77 1944.61,3976.55 1938.70,3979.96 1932.50,3982.00 1926.00,3982.69 1926.00,4107.69" radius="13.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="85.19" y="2485.19" incLanes="-e12_0 e8_0 e11_0" intLanes=":n8_0_0 :n8_1_0 :n8_2_0 :n8_3_0 :n8_4_0 :n8_5_0 :n8_6_0 :n8_7_0 :n8_8_0" shape="98.49,2547.69 98.49,2422.69 138.78,2519.98 50.40,2431.59 71.89,2447.61 71.89,2522.76 81.17,2526.66 89.20,2543.79" radius="13.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n9" type="unregulated" x="165.19" y="2485.19" incLanes="-e13_0 e9_0 e12_0" intLanes=":n9_0_0 :n9_1_0 :n9_2_0 :n9_3_0 :n9_4_0 :n9_5_0 :n9_6_0 :n9_7_0 :n9_8_0" shape="185.81,2586.99 268.73,2493.44 260.95,2484.34 257.62,2474.73 258.72,2464.62 264.26,2454.01 162.55,2381.35 147.96,2399.43 133.73,2412.35 119.85,2420.10 106.32,2422.69 106.32,2547.69 126.66,2551.49 148.43,2561.12 169.01,2573.85" radius="26.70">
        <param key="kind" value="junction"/>
    </junction>

    <connection from="-e0" to="e0" fromLane="0" toLane="0" via=":n0_0_0" dir="t" state="M"/>
    <connection from="-e1" to="e2" fromLane="0" toLane="0" via=":n1_3_0" dir="r" state="M"/>
    <connection from="-e1" to="-e0" fromLane="0" toLane="0" via=":n1_4_0" dir="s" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" via=":n1_5_0" dir="t" state="M"/>
    <connection from="-e10" to="-e7" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="-e10" to="-e3" fromLane="0" toLane="0" via=":n5_1_0" dir="l" state="M"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" via=":n5_2_0" dir="t" state="M"/>
    <connection from="-e11" to="e11" fromLane="0" toLane="0" via=":n11_0_0" dir="t" state="M"/>
    <connection from="-e12" to="-e11" fromLane="0" toLane="0" via=":n8_0_0" dir="s" state="M"/>
    <connection from="-e12" to="-e8" fromLane="0" toLane="0" via=":n8_1_0" dir="l" state="M"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" via=":n8_2_0" dir="t" state="M"/>
    <connection from="-e13" to="-e12" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="-e13" to="-e9" fromLane="0" toLane="0" via=":n9_1_0" dir="l" state="M"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" via=":n9_2_0" dir="t" state="M"/>
    <connection from="-e14" to="-e10" fromLane="0" toLane="0" via=":n10_6_0" dir="r" state="M"/>
    <connection from="-e14" to="e15" fromLane="0" toLane="0" via=":n10_7_0" dir="l" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" via=":n10_8_0" dir="t" state="M"/>
    <connection from="-e15" to="e14" fromLane="0" toLane="0" via=":n10_0_0" dir="r" state="M"/>
    <connection from="-e15" to="-e10" fromLane="0" toLane="0" via=":n10_1_0" dir="s" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" via=":n10_2_0" dir="t" state="M"/>
    <connection from="-e16" to="-e13" fromLane="0" toLane="0" via=":n12_0_0" dir="s" state="M"/>
    <connection from="-e17" to="-e16" fromLane="0" toLane="0" via=":n7_0_0" dir="r" state="M"/>
    <connection from="-e17" to="-e6" fromLane="0" toLane="0" via=":n7_1_0" dir="l" state="M"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" via=":n7_2_0" dir="t" state="M"/>
    <connection from="-e18" to="-e17" fromLane="0" toLane="0" via=":n15_6_0" dir="r" state="M"/>
    <connection from="-e18" to="e19" fromLane="0" toLane="0" via=":n15_7_0" dir="l" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" via=":n15_8_0" dir="t" state="M"/>
    <connection from="-e19" to="e18" fromLane="0" toLane="0" via=":n15_0_0" dir="r" state="M"/>
    <connection from="-e19" to="-e17" fromLane="0" toLane="0" via=":n15_1_0" dir="s" state="M"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" via=":n15_2_0" dir="t" state="M"/>
    <connection from="-e2" to="-e0" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="-e2" to="e1" fromLane="0" toLane="0" via=":n1_1_0" dir="l" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" via=":n1_2_0" dir="t" state="M"/>
    <connection from="-e20" to="-e15" fromLane="0" toLane="0" via=":n14_6_0" dir="r" state="M"/>
    <connection from="-e20" to="e21" fromLane="0" toLane="0" via=":n14_7_0" dir="l" state="M"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" via=":n14_8_0" dir="t" state="M"/>
    <connection from="-e21" to="e20" fromLane="0" toLane="0" via=":n14_0_0" dir="r" state="M"/>
    <connection from="-e21" to="-e15" fromLane="0" toLane="0" via=":n14_1_0" dir="s" state="M"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" via=":n14_2_0" dir="t" state="M"/>
    <connection from="-e22" to="-e19" fromLane="0" toLane="0" via=":n13_0_0" dir="r" state="M"/>
    <connection from="-e22" to="-e14" fromLane="0" toLane="0" via=":n13_1_0" dir="s" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" via=":n13_2_0" dir="t" state="M"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" via=":n4_0_0" dir="t" state="M"/>
    <connection from="-e4" to="-e1" fromLane="0" toLane="0" via=":n2_6_0" dir="r" state="M"/>
    <connection from="-e4" to="e5" fromLane="0" toLane="0" via=":n2_7_0" dir="l" state="M"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" via=":n2_8_0" dir="t" state="M"/>
    <connection from="-e5" to="e4" fromLane="0" toLane="0" via=":n2_0_0" dir="r" state="M"/>
    <connection from="-e5" to="-e1" fromLane="0" toLane="0" via=":n2_1_0" dir="s" state="M"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" via=":n2_2_0" dir="t" state="M"/>
    <connection from="-e6" to="-e5" fromLane="0" toLane="0" via=":n6_6_0" dir="r" state="M"/>
    <connection from="-e6" to="e7" fromLane="0" toLane="0" via=":n6_7_0" dir="l" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" via=":n6_8_0" dir="t" state="M"/>
    <connection from="-e7" to="e6" fromLane="0" toLane="0" via=":n6_0_0" dir="r" state="M"/>
    <connection from="-e7" to="-e5" fromLane="0" toLane="0" via=":n6_1_0" dir="s" state="M"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" via=":n6_2_0" dir="t" state="M"/>
    <connection from="-e8" to="-e2" fromLane="0" toLane="0" via=":n3_8_0" dir="r" state="M"/>
    <connection from="-e8" to="-e4" fromLane="0" toLane="0" via=":n3_9_0" dir="s" state="M"/>
    <connection from="-e8" to="e9" fromLane="0" toLane="0" via=":n3_10_0" dir="l" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n3_11_0" dir="t" state="M"/>
    <connection from="-e9" to="-e2" fromLane="0" toLane="0" via=":n3_12_0" dir="R" state="M"/>
    <connection from="-e9" to="-e4" fromLane="0" toLane="0" via=":n3_13_0" dir="s" state="M"/>
    <connection from="-e9" to="e8" fromLane="0" toLane="0" via=":n3_14_0" dir="r" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" via=":n3_15_0" dir="t" state="M"/>
    <connection from="e0" to="e1" fromLane="0" toLane="0" via=":n1_6_0" dir="s" state="M"/>
    <connection from="e0" to="e2" fromLane="0" toLane="0" via=":n1_7_0" dir="L" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" via=":n1_8_0" dir="t" state="M"/>
    <connection from="e1" to="e5" fromLane="0" toLane="0" via=":n2_3_0" dir="s" state="M"/>
    <connection from="e1" to="e4" fromLane="0" toLane="0" via=":n2_4_0" dir="l" state="M"/>
    <connection from="e1" to="-e1" fromLane="0" toLane="0" via=":n2_5_0" dir="t" state="M"/>
    <connection from="e10" to="e15" fromLane="0" toLane="0" via=":n10_3_0" dir="s" state="M"/>
    <connection from="e10" to="e14" fromLane="0" toLane="0" via=":n10_4_0" dir="l" state="M"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" via=":n10_5_0" dir="t" state="M"/>
    <connection from="e11" to="-e8" fromLane="0" toLane="0" via=":n8_6_0" dir="r" state="M"/>
    <connection from="e11" to="e12" fromLane="0" toLane="0" via=":n8_7_0" dir="s" state="M"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" via=":n8_8_0" dir="t" state="M"/>
    <connection from="e12" to="-e9" fromLane="0" toLane="0" via=":n9_6_0" dir="r" state="M"/>
    <connection from="e12" to="e13" fromLane="0" toLane="0" via=":n9_7_0" dir="s" state="M"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" via=":n9_8_0" dir="t" state="M"/>
    <connection from="e13" to="e16" fromLane="0" toLane="0" via=":n12_1_0" dir="s" state="M"/>
    <connection from="e14" to="e22" fromLane="0" toLane="0" via=":n13_3_0" dir="s" state="M"/>
    <connection from="e14" to="-e19" fromLane="0" toLane="0" via=":n13_4_0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" via=":n13_5_0" dir="t" state="M"/>
    <connection from="e15" to="e21" fromLane="0" toLane="0" via=":n14_3_0" dir="s" state="M"/>
    <connection from="e15" to="e20" fromLane="0" toLane="0" via=":n14_4_0" dir="l" state="M"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" via=":n14_5_0" dir="t" state="M"/>
    <connection from="e16" to="-e6" fromLane="0" toLane="0" via=":n7_6_0" dir="r" state="M"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":n7_7_0" dir="l" state="M"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" via=":n7_8_0" dir="t" state="M"/>
    <connection from="e17" to="e19" fromLane="0" toLane="0" via=":n15_3_0" dir="s" state="M"/>
    <connection from="e17" to="e18" fromLane="0" toLane="0" via=":n15_4_0" dir="l" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n15_5_0" dir="t" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" via=":n16_0_0" dir="t" state="M"/>
    <connection from="e19" to="-e14" fromLane="0" toLane="0" via=":n13_6_0" dir="r" state="M"/>
    <connection from="e19" to="e22" fromLane="0" toLane="0" via=":n13_7_0" dir="l" state="M"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" via=":n13_8_0" dir="t" state="M"/>
    <connection from="e2" to="-e4" fromLane="0" toLane="0" via=":n3_4_0" dir="r" state="M"/>
    <connection from="e2" to="e9" fromLane="0" toLane="0" via=":n3_5_0" dir="s" state="M"/>
    <connection from="e2" to="e8" fromLane="0" toLane="0" via=":n3_6_0" dir="l" state="M"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" via=":n3_7_0" dir="t" state="M"/>
    <connection from="e20" to="-e22" fromLane="0" toLane="0" via=":n17_0_0" dir="l" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" via=":n18_0_0" dir="t" state="M"/>
    <connection from="e22" to="-e20" fromLane="0" toLane="0" via=":n17_1_0" dir="r" state="M"/>
    <connection from="e3" to="e10" fromLane="0" toLane="0" via=":n5_3_0" dir="r" state="M"/>
    <connection from="e3" to="-e7" fromLane="0" toLane="0" via=":n5_4_0" dir="l" state="M"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" via=":n5_5_0" dir="t" state="M"/>
    <connection from="e4" to="e9" fromLane="0" toLane="0" via=":n3_0_0" dir="R" state="M"/>
    <connection from="e4" to="e8" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="M"/>
    <connection from="e4" to="-e2" fromLane="0" toLane="0" via=":n3_2_0" dir="l" state="M"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" via=":n3_3_0" dir="t" state="M"/>
    <connection from="e5" to="e7" fromLane="0" toLane="0" via=":n6_3_0" dir="s" state="M"/>
    <connection from="e5" to="e6" fromLane="0" toLane="0" via=":n6_4_0" dir="l" state="M"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" via=":n6_5_0" dir="t" state="M"/>
    <connection from="e6" to="e17" fromLane="0" toLane="0" via=":n7_3_0" dir="r" state="M"/>
    <connection from="e6" to="-e16" fromLane="0" toLane="0" via=":n7_4_0" dir="l" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n7_5_0" dir="t" state="M"/>
    <connection from="e7" to="-e3" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="M"/>
    <connection from="e7" to="e10" fromLane="0" toLane="0" via=":n5_7_0" dir="s" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n5_8_0" dir="t" state="M"/>
    <connection from="e8" to="-e11" fromLane="0" toLane="0" via=":n8_3_0" dir="l" state="M"/>
    <connection from="e8" to="e12" fromLane="0" toLane="0" via=":n8_4_0" dir="r" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" via=":n8_5_0" dir="t" state="M"/>
    <connection from="e9" to="e13" fromLane="0" toLane="0" via=":n9_3_0" dir="r" state="M"/>
    <connection from="e9" to="-e12" fromLane="0" toLane="0" via=":n9_4_0" dir="l" state="M"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" via=":n9_5_0" dir="t" state="M"/>

    <connection from=":n0_0" to="e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_0" to="-e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2" to="e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_3" to="e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4" to="-e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_5" to="e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_7" to="e2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n1_8" to="-e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_0" to="e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_1" to="-e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_2" to="e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_3" to="e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_4" to="e14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_5" to="-e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_6" to="-e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_7" to="e15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n10_8" to="e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_0" to="e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_0" to="-e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_1" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="-e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_1" to="-e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_2" to="e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_3" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_4" to="-e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_5" to="-e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_6" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_7" to="e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_8" to="-e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_0" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_1" to="-e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_2" to="e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_3" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_4" to="e20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_5" to="-e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_6" to="-e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_7" to="e21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_8" to="e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_0" to="e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_1" to="-e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_2" to="e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_3" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_4" to="e18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_5" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_6" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_7" to="e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_8" to="e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_0" to="-e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_0" to="-e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n17_1" to="-e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n18_0" to="-e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_0" to="e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1" to="-e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2" to="e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_3" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4" to="e4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_5" to="-e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_6" to="-e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_7" to="e5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_8" to="e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0" to="e9" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n3_1" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2" to="-e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3" to="-e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_4" to="-e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_6" to="e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_7" to="-e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_8" to="-e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_9" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_10" to="e9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_11" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_12" to="-e2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n3_13" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_14" to="e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_15" to="e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0" to="e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_0" to="-e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1" to="-e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_2" to="e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_3" to="e10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4" to="-e7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_5" to="-e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_6" to="-e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_7" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_8" to="-e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_0" to="e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_1" to="-e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_2" to="e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_3" to="e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_4" to="e6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_5" to="-e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_6" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_7" to="e7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_8" to="e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_0" to="-e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_1" to="-e6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_2" to="e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_3" to="e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_4" to="-e16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_5" to="-e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_6" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_7" to="e17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_8" to="-e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_1" to="-e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n8_2" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_3" to="-e11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n8_4" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n8_5" to="-e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_6" to="-e8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n8_7" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_8" to="-e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_0" to="-e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_1" to="-e9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_2" to="e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_3" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n9_4" to="-e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n9_5" to="-e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_6" to="-e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n9_7" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_8" to="-e12" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
