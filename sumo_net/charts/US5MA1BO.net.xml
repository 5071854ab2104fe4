<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 11:51:43 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="-386951.63,-4567473.79" convBoundary="0.00,0.00,6160.00,8160.00" origBoundary="-70.349381,41.250774,-70.275858,41.324274" projParameter="+proj=utm +zone=19 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="42.85" width="29.34" shape="-10.37,10.37 -12.97,-2.59 -10.37,-10.37 -2.59,-12.97 10.37,-10.37"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="101.10" width="29.34" shape="219.61,316.07 216.43,299.08 209.46,266.30 201.89,233.79 196.89,217.62"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="127.08" width="50.00" shape="219.61,316.07 318.68,236.48"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="219.61,316.07 230.94,296.59 243.04,289.59 255.89,295.06 269.52,313.01"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="57.21" width="50.00" shape="304.94,284.55 288.54,282.28 277.17,286.27 270.83,296.51 269.52,313.01"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="127.13" width="29.34" shape="304.94,284.55 286.53,274.01 250.44,251.90 214.59,229.38 196.89,217.62"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="304.94,284.55 290.35,267.38 287.77,253.65 297.21,243.35 318.68,236.48"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="108.57" width="50.00" shape="217.62,196.89 234.22,204.37 267.67,217.49 301.35,230.21 318.68,236.48"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="127.25" width="50.00" shape="217.62,196.89 227.18,215.82 244.78,254.41 261.78,293.26 269.52,313.01"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="42.81" width="29.34" shape="217.62,196.89 220.21,209.84 217.62,217.62 209.84,220.21 196.89,217.62"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="79.77" width="50.00" shape="5155.02,3527.23 5148.23,3502.53 5138.00,3492.30 5124.32,3496.55 5107.19,3515.26"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="149.75" width="50.00" shape="5155.02,3527.23 5148.04,3503.37 5133.19,3455.42 5117.83,3407.73 5109.30,3384.66"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" allow="ship" speed="8.00" length="69.24" width="49.71" shape="5155.02,3527.23 5164.30,3507.98 5175.22,3500.47 5187.78,3504.70 5201.98,3520.67"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" allow="ship" speed="8.00" length="180.73" width="49.71" shape="5144.66,3349.30 5155.01,3376.88 5174.38,3434.46 5193.23,3492.30 5201.98,3520.67"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" allow="ship" speed="8.00" length="170.14" width="50.00" shape="5144.66,3349.30 5107.19,3515.26"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="5144.66,3349.30 5149.08,3371.40 5144.66,3384.66 5131.40,3389.08 5109.30,3384.66"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" allow="ship" speed="8.00" length="109.81" width="50.00" shape="5066.74,3485.88 5109.30,3384.66"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" allow="ship" speed="8.00" length="139.64" width="49.71" shape="5066.74,3485.88 5201.98,3520.67"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="5066.74,3485.88 5087.87,3478.06 5101.65,3480.34 5108.10,3492.75 5107.19,3515.26"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="44.01" width="30.06" shape="38.24,2495.07 26.90,2487.59 23.10,2480.07 26.83,2472.52 38.09,2464.93"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="37.65" width="50.00" shape="1923.42,4064.76 1916.81,4064.01 1909.17,4060.88 1900.50,4055.39 1890.80,4047.53"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="5.39" width="50.00" shape="1923.97,4010.11 1925.16,4015.37"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="51.09" width="50.00" shape="2695.11,6768.41 2689.79,6761.34 2677.90,6750.38 2665.36,6739.70 2658.09,6733.44"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="84.62" width="50.00" shape="2695.11,6768.41 2701.14,6755.35 2714.69,6731.20 2728.81,6707.22 2736.53,6694.69"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="72.70" width="50.00" shape="2695.11,6768.41 2707.56,6749.75 2720.00,6743.52 2732.45,6749.75 2744.89,6768.42"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="54.84" width="50.00" shape="2776.99,6724.07 2770.74,6732.01 2759.86,6745.89 2749.52,6759.95 2744.89,6768.42"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" allow="ship" speed="8.00" length="120.01" width="50.00" shape="2776.99,6724.07 2757.09,6729.46 2717.94,6733.81 2678.58,6735.64 2658.09,6733.44"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2776.99,6724.07 2755.85,6731.90 2742.07,6729.61 2735.63,6717.21 2736.53,6694.69"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" allow="ship" speed="8.00" length="51.28" width="50.00" shape="2693.44,6698.09 2704.96,6706.70 2715.98,6709.01 2726.50,6705.00 2736.53,6694.69"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" allow="ship" speed="8.00" length="87.19" width="50.00" shape="2693.44,6698.09 2704.14,6711.33 2721.54,6734.54 2737.75,6757.11 2744.89,6768.42"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2693.44,6698.09 2697.86,6720.19 2693.44,6733.44 2680.19,6737.86 2658.09,6733.44"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="64.22" width="26.75" shape="5597.93,6498.82 5587.17,6496.30 5566.59,6494.17 5545.75,6492.68 5534.18,6492.08"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="68.14" width="49.71" shape="5597.93,6498.82 5590.86,6489.09 5578.66,6470.74 5566.78,6452.17 5560.70,6441.79"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="43.15" width="29.74" shape="5597.93,6498.82 5595.42,6485.74 5598.10,6477.93 5605.95,6475.38 5618.99,6478.10"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="55.49" width="29.74" shape="5574.13,6445.50 5582.61,6450.86 5596.99,6461.15 5611.16,6471.76 5618.99,6478.10"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" allow="ship" speed="8.00" length="61.36" width="26.75" shape="5574.13,6445.50 5534.18,6492.08"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" allow="ship" speed="8.00" length="20.35" width="49.71" shape="5574.13,6445.50 5569.38,6449.61 5565.56,6450.36 5562.66,6447.75 5560.70,6441.79"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" allow="ship" speed="8.00" length="46.04" width="49.71" shape="5534.68,6467.91 5549.77,6466.01 5559.14,6461.03 5562.78,6452.95 5560.70,6441.79"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" allow="ship" speed="8.00" length="84.97" width="29.74" shape="5534.68,6467.91 5551.35,6469.17 5579.49,6472.25 5606.31,6475.71 5618.99,6478.10"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" allow="ship" speed="8.00" length="35.31" width="26.75" shape="5534.68,6467.91 5543.62,6474.14 5546.51,6480.24 5543.37,6486.23 5534.18,6492.08"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="37.69" width="25.89" shape="2083.70,6159.04 2077.13,6155.04 2069.52,6155.14 2060.87,6159.35 2051.17,6167.65"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="47.41" width="50.00" shape="2083.70,6159.04 2077.77,6152.38 2068.15,6140.79 2059.14,6128.92 2055.04,6121.44"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="2083.70,6159.04 2079.28,6136.95 2083.70,6123.70 2096.95,6119.28 2119.04,6123.70"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="15.70" width="50.00" shape="2104.96,6118.56 2106.78,6120.97 2110.78,6121.68 2115.39,6122.11 2119.04,6123.70"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="72.82" width="25.89" shape="2104.96,6118.56 2097.46,6125.74 2080.43,6141.08 2062.22,6157.44 2051.17,6167.65"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2104.96,6118.56 2093.56,6138.00 2081.44,6144.96 2068.60,6139.44 2055.04,6121.44"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="36.20" width="50.00" shape="2033.18,6149.89 2042.86,6139.49 2049.73,6131.28 2053.79,6125.27 2055.04,6121.44"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="90.32" width="50.00" shape="2033.18,6149.89 2048.55,6142.46 2076.71,6132.68 2104.56,6124.96 2119.04,6123.70"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="36.92" width="25.89" shape="2033.18,6149.89 2044.34,6147.58 2051.05,6149.77 2053.33,6156.46 2051.17,6167.65"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="37.77" width="25.89" shape="130.03,8168.19 118.73,8171.07 111.77,8169.15 109.12,8162.42 110.81,8150.89"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="103.35" width="50.00" shape="2798.02,6778.14 2695.11,6768.61"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="52.82" width="26.75" shape="2744.89,6768.62 2747.08,6779.16 2754.03,6781.51 2765.74,6775.67 2782.21,6761.65"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="42.09" width="29.74" shape="5650.27,6509.89 5652.82,6522.63 5650.27,6530.27 5642.63,6532.82 5629.89,6530.27"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="132.26" width="50.00" shape="3046.50,1089.08 2917.93,1120.08"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="164.87" width="50.00" shape="3046.50,1089.08 3022.19,1077.52 2971.32,1055.84 2920.13,1034.63 2894.83,1024.52"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="3046.50,1089.08 3044.86,1066.61 3050.89,1054.00 3064.59,1051.26 3085.97,1058.38"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="ship" speed="8.00" length="195.44" width="50.00" shape="2908.57,976.45 2937.88,989.28 2997.92,1016.45 3057.63,1044.11 3085.97,1058.38"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" allow="ship" speed="8.00" length="143.93" width="50.00" shape="2908.57,976.45 2917.93,1120.08"/>
    </edge>
    <edge id=":n2_5" function="internal">
        <lane id=":n2_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2908.57,976.45 2923.16,993.62 2925.74,1007.35 2916.29,1017.65 2894.83,1024.52"/>
    </edge>
    <edge id=":n2_6" function="internal">
        <lane id=":n2_6_0" index="0" allow="ship" speed="8.00" length="88.20" width="50.00" shape="2898.07,1074.19 2923.31,1060.08 2931.18,1047.09 2921.69,1035.24 2894.83,1024.52"/>
    </edge>
    <edge id=":n2_7" function="internal">
        <lane id=":n2_7_0" index="0" allow="ship" speed="8.00" length="188.57" width="50.00" shape="2898.07,1074.19 3085.97,1058.38"/>
    </edge>
    <edge id=":n2_8" function="internal">
        <lane id=":n2_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="2898.07,1074.19 2920.24,1078.22 2930.94,1087.20 2930.17,1101.16 2917.93,1120.08"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="78.19" width="50.00" shape="439.01,2193.04 426.67,2198.97 403.77,2210.39 381.19,2222.19 369.79,2229.30"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="79.40" width="50.00" shape="439.01,2193.04 426.42,2198.80 402.92,2209.81 379.62,2221.10 367.62,2227.73"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="127.39" width="50.00" shape="439.01,2193.04 330.45,2126.39"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="439.01,2193.04 416.84,2189.02 406.14,2180.03 406.91,2166.08 419.15,2147.16"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="57.49" width="50.00" shape="380.35,2123.34 383.68,2139.66 391.26,2149.08 403.08,2151.57 419.15,2147.16"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="106.54" width="50.00" shape="380.35,2123.34 379.24,2141.43 376.28,2176.66 372.71,2211.73 369.79,2229.30"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="105.23" width="50.00" shape="380.35,2123.34 378.91,2143.07 375.05,2178.01 370.65,2211.71 367.62,2227.73"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="380.35,2123.34 369.02,2142.82 356.93,2149.82 344.07,2144.34 330.45,2126.39"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="72.58" width="50.00" shape="326.47,2198.18 329.68,2190.73 331.41,2176.29 331.67,2154.84 330.45,2126.39"/>
    </edge>
    <edge id=":n3_9" function="internal">
        <lane id=":n3_9_0" index="0" allow="ship" speed="8.00" length="105.82" width="50.00" shape="326.47,2198.18 341.80,2189.00 372.41,2172.09 403.23,2155.47 419.15,2147.16"/>
    </edge>
    <edge id=":n3_10" function="internal">
        <lane id=":n3_10_0" index="0" allow="ship" speed="8.00" length="53.34" width="50.00" shape="326.47,2198.18 369.79,2229.30"/>
    </edge>
    <edge id=":n3_11" function="internal">
        <lane id=":n3_11_0" index="0" allow="ship" speed="8.00" length="73.99" width="50.00" shape="326.47,2198.18 347.84,2190.14 361.82,2192.38 368.41,2204.91 367.62,2227.73"/>
    </edge>
    <edge id=":n3_12" function="internal">
        <lane id=":n3_12_0" index="0" allow="ship" speed="8.00" length="73.83" width="50.00" shape="329.19,2200.13 330.65,2187.60 331.02,2163.61 330.79,2139.45 330.45,2126.39"/>
    </edge>
    <edge id=":n3_13" function="internal">
        <lane id=":n3_13_0" index="0" allow="ship" speed="8.00" length="104.44" width="50.00" shape="329.19,2200.13 343.82,2190.42 373.54,2172.86 403.57,2155.70 419.15,2147.16"/>
    </edge>
    <edge id=":n3_14" function="internal">
        <lane id=":n3_14_0" index="0" allow="ship" speed="8.00" length="47.32" width="50.00" shape="329.19,2200.13 367.62,2227.73"/>
    </edge>
    <edge id=":n3_15" function="internal">
        <lane id=":n3_15_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="329.19,2200.13 350.27,2192.20 364.07,2194.41 370.58,2206.78 369.79,2229.30"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="52.47" width="35.93" shape="6147.42,347.17 6163.33,344.15 6172.83,347.42 6175.91,356.98 6172.58,372.83"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="79.88" width="50.00" shape="4130.91,2406.26 4074.43,2349.78"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="99.02" width="35.93" shape="4130.91,2406.26 4130.04,2389.59 4134.09,2357.92 4140.37,2326.13 4146.24,2309.12"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="4130.91,2406.26 4126.49,2384.17 4130.91,2370.91 4144.17,2366.49 4166.26,2370.91"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="41.48" width="50.00" shape="4171.39,2334.78 4163.26,2344.69 4159.69,2354.02 4160.69,2362.76 4166.26,2370.91"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="98.76" width="50.00" shape="4171.39,2334.78 4154.33,2340.52 4122.59,2346.67 4091.01,2350.63 4074.43,2349.78"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="52.47" width="35.93" shape="4171.39,2334.78 4155.48,2337.79 4145.99,2334.52 4142.90,2324.97 4146.24,2309.12"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="41.64" width="35.93" shape="4109.78,2314.44 4117.82,2319.87 4126.58,2320.79 4136.05,2317.21 4146.24,2309.12"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="79.87" width="50.00" shape="4109.78,2314.44 4166.26,2370.91"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="4109.78,2314.44 4114.20,2336.53 4109.78,2349.78 4096.52,2354.20 4074.43,2349.78"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="3900.54,2175.82 3890.29,2168.13 3880.04,2165.57 3869.79,2168.13 3859.53,2175.82"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="105.04" width="50.00" shape="3900.54,2175.82 3888.57,2162.62 3865.45,2136.74 3842.42,2110.78 3830.71,2097.35"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="72.86" width="50.00" shape="3900.54,2175.82 3896.13,2153.77 3900.54,2140.54 3913.76,2136.13 3935.81,2140.54"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="98.83" width="50.00" shape="3870.18,2066.65 3881.23,2079.37 3902.82,2103.75 3924.50,2128.06 3935.81,2140.54"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="110.27" width="50.00" shape="3870.18,2066.65 3871.61,2085.67 3869.18,2121.41 3864.59,2157.06 3859.53,2175.82"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="3870.18,2066.65 3871.82,2089.13 3865.79,2101.73 3852.09,2104.47 3830.71,2097.35"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="48.37" width="50.00" shape="3824.18,2140.47 3833.04,2129.32 3837.08,2118.42 3836.31,2107.76 3830.71,2097.35"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="112.31" width="50.00" shape="3824.18,2140.47 3843.39,2136.94 3879.99,2135.79 3916.60,2136.99 3935.81,2140.54"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="3824.18,2140.47 3846.28,2136.05 3859.53,2140.47 3863.95,2153.72 3859.53,2175.82"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="34.89" width="50.00" shape="1938.03,4093.13 1936.49,4080.37 1933.58,4071.38 1929.29,4066.18 1923.62,4064.74"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="92.54" width="50.00" shape="1938.03,4093.13 1940.86,4075.94 1947.88,4046.50 1955.72,4018.00 1961.00,4003.64"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="1938.03,4093.13 1949.42,4073.69 1961.54,4066.73 1974.38,4072.25 1987.94,4090.25"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="53.01" width="50.00" shape="1996.36,4039.00 1991.80,4046.23 1988.88,4057.19 1987.59,4071.86 1987.94,4090.25"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="77.24" width="50.00" shape="1996.36,4039.00 1984.20,4044.46 1960.53,4053.06 1936.59,4061.07 1923.62,4064.74"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="1996.36,4039.00 1974.26,4043.42 1961.00,4039.00 1956.58,4025.74 1961.00,4003.64"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="38.70" width="50.00" shape="1925.36,4015.38 1935.96,4015.25 1945.43,4013.24 1953.78,4009.38 1961.00,4003.64"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="98.17" width="50.00" shape="1925.36,4015.38 1938.44,4026.07 1959.46,4049.70 1979.07,4074.89 1987.94,4090.25"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="72.13" width="50.00" shape="1925.36,4015.38 1943.44,4028.38 1949.17,4040.93 1942.57,4053.06 1923.62,4064.74"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="46.00" width="30.06" shape="83.35,2504.96 74.93,2503.42 60.90,2499.99 46.86,2496.57 38.44,2495.06"/>
    </edge>
    <edge id=":n8_1" function="internal">
        <lane id=":n8_1_0" index="0" allow="ship" speed="8.00" length="62.17" width="50.00" shape="83.35,2504.96 66.28,2501.21 55.58,2491.27 53.24,2477.79 61.24,2463.47"/>
    </edge>
    <edge id=":n8_2" function="internal">
        <lane id=":n8_2_0" index="0" allow="ship" speed="8.00" length="72.89" width="50.00" shape="83.35,2504.96 64.80,2492.24 58.72,2479.68 65.12,2467.28 84.00,2455.05"/>
    </edge>
    <edge id=":n8_3" function="internal">
        <lane id=":n8_3_0" index="0" allow="ship" speed="8.00" length="58.35" width="30.06" shape="96.53,2498.76 86.66,2499.66 68.03,2498.20 49.13,2496.09 38.44,2495.06"/>
    </edge>
    <edge id=":n8_4" function="internal">
        <lane id=":n8_4_0" index="0" allow="ship" speed="8.00" length="45.46" width="50.00" shape="96.53,2498.76 84.00,2455.05"/>
    </edge>
    <edge id=":n8_5" function="internal">
        <lane id=":n8_5_0" index="0" allow="ship" speed="8.00" length="72.88" width="50.00" shape="96.53,2498.76 74.48,2503.17 61.24,2498.76 56.83,2485.52 61.24,2463.47"/>
    </edge>
    <edge id=":n8_6" function="internal">
        <lane id=":n8_6_0" index="0" allow="ship" speed="8.00" length="23.13" width="50.00" shape="38.29,2464.93 47.62,2465.01 54.55,2464.79 59.09,2464.28 61.24,2463.47"/>
    </edge>
    <edge id=":n8_7" function="internal">
        <lane id=":n8_7_0" index="0" allow="ship" speed="8.00" length="46.78" width="50.00" shape="38.29,2464.93 46.84,2463.43 61.14,2460.01 75.45,2456.58 84.00,2455.05"/>
    </edge>
    <edge id=":n8_8" function="internal">
        <lane id=":n8_8_0" index="0" allow="ship" speed="8.00" length="44.00" width="30.06" shape="38.29,2464.93 49.63,2472.41 53.43,2479.92 49.70,2487.47 38.44,2495.06"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="55.47" width="50.00" shape="179.75,2530.91 171.29,2525.35 155.94,2516.36 140.36,2507.99 131.19,2504.33"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="106.26" width="50.00" shape="179.75,2530.91 174.38,2513.04 169.42,2478.94 166.68,2444.58 167.95,2425.95"/>
    </edge>
    <edge id=":n9_2" function="internal">
        <lane id=":n9_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="179.75,2530.91 174.01,2509.12 177.63,2495.62 190.59,2490.42 212.92,2493.50"/>
    </edge>
    <edge id=":n9_3" function="internal">
        <lane id=":n9_3_0" index="0" allow="ship" speed="8.00" length="43.30" width="50.00" shape="208.55,2454.94 203.13,2465.32 202.06,2475.20 205.32,2484.59 212.92,2493.50"/>
    </edge>
    <edge id=":n9_4" function="internal">
        <lane id=":n9_4_0" index="0" allow="ship" speed="8.00" length="92.00" width="50.00" shape="208.55,2454.94 195.19,2465.64 170.28,2482.27 145.17,2497.58 131.19,2504.33"/>
    </edge>
    <edge id=":n9_5" function="internal">
        <lane id=":n9_5_0" index="0" allow="ship" speed="8.00" length="72.86" width="50.00" shape="208.55,2454.94 187.53,2462.92 173.76,2460.75 167.23,2448.43 167.95,2425.95"/>
    </edge>
    <edge id=":n9_6" function="internal">
        <lane id=":n9_6_0" index="0" allow="ship" speed="8.00" length="49.22" width="50.00" shape="130.57,2455.66 138.91,2453.88 147.93,2448.34 157.61,2439.03 167.95,2425.95"/>
    </edge>
    <edge id=":n9_7" function="internal">
        <lane id=":n9_7_0" index="0" allow="ship" speed="8.00" length="90.69" width="50.00" shape="130.57,2455.66 145.02,2461.13 172.21,2473.36 199.17,2486.20 212.92,2493.50"/>
    </edge>
    <edge id=":n9_8" function="internal">
        <lane id=":n9_8_0" index="0" allow="ship" speed="8.00" length="71.09" width="50.00" shape="130.57,2455.66 148.98,2467.59 155.22,2479.68 149.29,2491.93 131.19,2504.33"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" spreadType="center" shape="230.08,250.81 -10.37,10.37">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="293.10" width="29.34" shape="196.89,217.62 -10.37,10.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="20.00"/>
        <param key="water_width_m" value="117.3"/>
    </edge>
    <edge id="-e1" from="n2" to="n1" priority="1" spreadType="center" shape="3033.34,1064.10 233.13,264.04">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="2693.53" width="50.00" shape="2894.83,1024.52 304.94,284.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="-e10" from="n10" to="n5" priority="1" spreadType="center" shape="5142.32,3417.68 4102.02,2377.37">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="1383.66" width="50.00" shape="5109.30,3384.66 4130.91,2406.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2232.7"/>
    </edge>
    <edge id="-e11" from="n8" to="n11" priority="1" spreadType="center" shape="85.29,2494.07 40.00,2495.03">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="0.20" width="30.06" shape="38.44,2495.06 38.24,2495.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="120.3"/>
    </edge>
    <edge id="-e12" from="n9" to="n8" priority="1" spreadType="center" shape="167.46,2503.86 80.00,2505.00">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="47.85" width="50.00" shape="131.19,2504.33 83.35,2504.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="-e13" from="n12" to="n9" priority="1" spreadType="center" shape="1903.42,4058.71 143.22,2498.53">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="2286.44" width="50.00" shape="1890.80,4047.53 179.75,2530.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="-e14" from="n13" to="n10" priority="1" spreadType="center" shape="2699.68,6745.43 5139.77,3385.31">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="3965.64" width="50.00" shape="2736.53,6694.69 5066.74,3485.88"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="-e15" from="n14" to="n10" priority="1" spreadType="center" shape="5582.42,6497.58 5560.00,6440.00 5560.00,6080.00 5135.42,3403.67">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="2946.61" width="49.71" shape="5560.70,6441.79 5560.00,6440.00 5560.00,6080.00 5155.02,3527.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="198.9"/>
    </edge>
    <edge id="-e16" from="n7" to="n12" priority="1" spreadType="center" shape="1973.25,4061.20 1920.00,4065.00">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="1923.62,4064.74 1923.42,4064.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3831.3"/>
    </edge>
    <edge id="-e17" from="n15" to="n7" priority="1" spreadType="center" shape="2055.04,6121.44 1935.03,4041.14">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="2031.68" width="50.00" shape="2055.04,6121.44 1938.03,4093.13"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="2199.9"/>
    </edge>
    <edge id="-e18" from="n16" to="n15" priority="1" spreadType="center" shape="110.38,8151.34 480.00,7760.00 2070.73,6110.96">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="2774.82" width="25.89" shape="110.81,8150.89 480.00,7760.00 2033.18,6149.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="103.6"/>
    </edge>
    <edge id="-e19" from="n13" to="n15" priority="1" spreadType="center" shape="2702.32,6777.68 2061.84,6137.18">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="812.32" width="50.00" shape="2658.09,6733.44 2083.70,6159.04"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="-e2" from="n3" to="n1" priority="1" spreadType="center" shape="335.07,2201.85 215.05,241.53">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="1813.71" width="50.00" shape="330.45,2126.39 219.61,316.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="-e20" from="n17" to="n14" priority="1" spreadType="center" shape="2710.54,6830.54 3200.00,6360.00 4680.00,6360.00 4800.00,6400.00 4920.00,6480.00 5600.00,6466.63">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="2945.05" width="26.75" shape="2782.21,6761.65 3200.00,6360.00 4680.00,6360.00 4800.00,6400.00 4920.00,6480.00 5534.68,6467.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="107.0"/>
    </edge>
    <edge id="-e21" from="n18" to="n14" priority="1" spreadType="center" shape="5632.50,6532.84 5589.49,6490.51">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="44.84" width="29.74" shape="5629.89,6530.27 5597.93,6498.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="119.0"/>
    </edge>
    <edge id="-e22" from="n17" to="n13" priority="1" spreadType="center" shape="2696.14,6847.46 2695.00,6760.00">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="2695.11,6768.61 2695.11,6768.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="907.2"/>
    </edge>
    <edge id="-e3" from="n5" to="n4" priority="1" spreadType="center" shape="4107.34,2347.25 6147.42,347.17">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="2802.50" width="35.93" shape="4146.24,2309.12 6147.42,347.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="143.7"/>
    </edge>
    <edge id="-e4" from="n3" to="n2" priority="1" spreadType="center" shape="349.87,2177.14 3030.07,1017.06">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="2701.16" width="50.00" shape="419.15,2147.16 2898.07,1074.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="621.4"/>
    </edge>
    <edge id="-e5" from="n6" to="n2" priority="1" spreadType="center" shape="3860.55,2135.71 3020.27,1055.35">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="1277.34" width="50.00" shape="3830.71,2097.35 3046.50,1089.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2344.9"/>
    </edge>
    <edge id="-e6" from="n7" to="n6" priority="1" spreadType="center" shape="1942.16,4022.49 3862.32,2102.32">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="2634.93" width="50.00" shape="1961.00,4003.64 3824.18,2140.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3770.8"/>
    </edge>
    <edge id="-e7" from="n5" to="n6" priority="1" spreadType="center" shape="4102.32,2377.68 3861.07,2136.33">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="245.96" width="50.00" shape="4074.43,2349.78 3900.54,2175.82"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="4282.0"/>
    </edge>
    <edge id="-e8" from="n8" to="n3" priority="1" spreadType="center" shape="61.24,2463.47 342.32,2182.32">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="375.13" width="50.00" shape="61.24,2463.47 326.47,2198.18"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="-e9" from="n9" to="n3" priority="1" spreadType="center" shape="138.66,2466.98 339.66,2185.47">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="277.47" width="50.00" shape="167.95,2425.95 329.19,2200.13"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" spreadType="center" shape="10.37,-10.37 250.81,230.08">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="293.10" width="29.34" shape="10.37,-10.37 217.62,196.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="20.00"/>
        <param key="water_width_m" value="117.3"/>
    </edge>
    <edge id="e1" from="n1" to="n2" priority="1" spreadType="center" shape="246.87,215.96 3047.07,1016.02">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="2693.53" width="50.00" shape="318.68,236.48 2908.57,976.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="e10" from="n5" to="n10" priority="1" spreadType="center" shape="4137.37,2342.02 5177.68,3382.32">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="1383.66" width="50.00" shape="4166.26,2370.91 5144.66,3349.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2232.7"/>
    </edge>
    <edge id="e11" from="n11" to="n8" priority="1" spreadType="center" shape="40.00,2464.97 85.29,2465.93">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="0.20" width="30.06" shape="38.09,2464.93 38.29,2464.93"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="120.3"/>
    </edge>
    <edge id="e12" from="n8" to="n9" priority="1" spreadType="center" shape="80.00,2455.00 167.46,2456.14">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="46.57" width="50.00" shape="84.00,2455.05 130.57,2455.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="e13" from="n9" to="n12" priority="1" spreadType="center" shape="176.38,2461.12 1936.58,4021.29">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="2286.44" width="50.00" shape="212.92,2493.50 1923.97,4010.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>
    <edge id="e14" from="n10" to="n13" priority="1" spreadType="center" shape="5180.23,3414.69 2740.14,6774.81">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="3965.64" width="50.00" shape="5107.19,3515.26 2776.99,6724.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="e15" from="n10" to="n14" priority="1" spreadType="center" shape="5184.58,3396.33 5560.00,6080.00 5560.00,6440.00 5617.58,6462.42">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="2959.41" width="49.71" shape="5201.98,3520.67 5560.00,6080.00 5560.00,6440.00 5574.13,6445.50"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="198.9"/>
    </edge>
    <edge id="e16" from="n12" to="n7" priority="1" spreadType="center" shape="1920.00,4015.00 1973.25,4018.80">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="1925.16,4015.37 1925.36,4015.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3831.3"/>
    </edge>
    <edge id="e17" from="n7" to="n15" priority="1" spreadType="center" shape="1984.94,4038.26 2104.96,6118.56">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="2031.68" width="50.00" shape="1987.94,4090.25 2104.96,6118.56"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="2199.9"/>
    </edge>
    <edge id="e18" from="n15" to="n16" priority="1" spreadType="center" shape="2089.27,6129.04 480.00,7760.00 129.62,8168.66">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="2774.68" width="25.89" shape="2051.17,6167.65 480.00,7760.00 130.03,8168.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="103.6"/>
    </edge>
    <edge id="e19" from="n15" to="n13" priority="1" spreadType="center" shape="2097.18,6101.84 2737.68,6742.32">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="812.32" width="50.00" shape="2119.04,6123.70 2693.44,6698.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="1033.4"/>
    </edge>
    <edge id="e2" from="n1" to="n3" priority="1" spreadType="center" shape="264.95,238.47 384.97,2198.79">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="1813.71" width="50.00" shape="269.52,313.01 380.35,2123.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="589.8"/>
    </edge>
    <edge id="e20" from="n14" to="n17" priority="1" spreadType="center" shape="5600.00,6493.38 4920.00,6480.00 4800.00,6400.00 4680.00,6360.00 3200.00,6360.00 2729.46,6849.46">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="2945.04" width="26.75" shape="5534.18,6492.08 4920.00,6480.00 4800.00,6400.00 4680.00,6360.00 3200.00,6360.00 2798.02,6778.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="107.0"/>
    </edge>
    <edge id="e21" from="n14" to="n18" priority="1" spreadType="center" shape="5610.51,6469.49 5652.84,6512.50">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="44.60" width="29.74" shape="5618.99,6478.10 5650.27,6509.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="119.0"/>
    </edge>
    <edge id="e22" from="n13" to="n17" priority="1" spreadType="center" shape="2745.00,6760.00 2743.86,6847.46">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="2744.89,6768.42 2744.89,6768.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="907.2"/>
    </edge>
    <edge id="e3" from="n4" to="n5" priority="1" spreadType="center" shape="6172.58,372.83 4132.50,2372.91">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="2802.50" width="35.93" shape="6172.58,372.83 4171.39,2334.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="143.7"/>
    </edge>
    <edge id="e4" from="n2" to="n3" priority="1" spreadType="center" shape="3049.93,1062.94 369.73,2223.03">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="2701.16" width="50.00" shape="2917.93,1120.08 439.01,2193.04"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="621.4"/>
    </edge>
    <edge id="e5" from="n2" to="n6" priority="1" spreadType="center" shape="3059.73,1024.65 3900.01,2105.01">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="1277.34" width="50.00" shape="3085.97,1058.38 3870.18,2066.65"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="2344.9"/>
    </edge>
    <edge id="e6" from="n6" to="n7" priority="1" spreadType="center" shape="3897.68,2137.68 1977.51,4057.84">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="2634.93" width="50.00" shape="3859.53,2175.82 1996.36,4039.00"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.00"/>
        <param key="water_width_m" value="3770.8"/>
    </edge>
    <edge id="e7" from="n6" to="n5" priority="1" spreadType="center" shape="3896.33,2101.07 4137.68,2342.32">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="245.98" width="50.00" shape="3935.81,2140.54 4109.78,2314.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="4282.0"/>
    </edge>
    <edge id="e8" from="n3" to="n8" priority="1" spreadType="center" shape="377.68,2217.68 96.53,2498.76">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="383.33" width="50.00" shape="367.62,2227.73 96.53,2498.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="200.2"/>
    </edge>
    <edge id="e9" from="n3" to="n9" priority="1" spreadType="center" shape="380.34,2214.53 179.24,2495.97">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="277.34" width="50.00" shape="369.79,2229.30 208.55,2454.94"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.00"/>
        <param key="water_width_m" value="360.2"/>
    </edge>

    <junction id="n0" type="unregulated" x="0.00" y="0.00" incLanes="-e0_0" intLanes=":n0_0_0" shape="-0.00,0.00 20.75,-20.75 -20.75,20.75">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="240.00" y="240.00" incLanes="-e2_0 -e1_0 e0_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="194.66,317.60 294.47,311.49 295.25,308.77 296.40,308.36 298.07,308.59 325.54,212.44 302.65,207.98 274.38,203.53 247.31,197.06 227.99,186.51 186.52,227.99 195.03,245.94 196.64,270.07 195.23,295.56">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="5160.00" y="3400.00" incLanes="-e15_0 e10_0 -e14_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_7_0 :n10_8_0" shape="5130.40,3530.67 5226.59,3517.23 5217.58,3480.27 5199.80,3421.77 5179.35,3364.60 5162.34,3331.63 5091.63,3402.34 5089.87,3407.70 5081.76,3420.97 5067.31,3442.13 5046.51,3471.19 5127.42,3529.95 5129.34,3528.51 5129.98,3529.14">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n11" type="unregulated" x="40.00" y="2480.00" incLanes="-e11_0" intLanes=":n11_0_0" shape="40.00,2480.00 40.64,2449.95 40.64,2510.05">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n12" type="unregulated" x="1920.00" y="4040.00" incLanes="-e16_0 e13_0" intLanes=":n12_0_0 :n12_1_0" shape="1933.39,4089.11 1940.55,3991.40 1874.22,4066.24 1888.53,4077.07 1903.16,4084.49 1918.11,4088.51">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n13" type="unregulated" x="2720.00" y="6760.00" incLanes="-e22_0 e14_0 e19_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_8_0" shape="2670.32,6784.98 2769.66,6786.28 2772.04,6771.16 2778.05,6760.73 2786.76,6751.21 2797.21,6738.76 2716.30,6680.00 2713.83,6681.72 2712.51,6681.45 2711.12,6680.41 2640.41,6751.12 2651.78,6759.97 2661.25,6765.57 2667.77,6772.41">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="5600.00" y="6480.00" incLanes="-e21_0 e15_0 -e20_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_8_0" shape="5587.33,6509.25 5629.59,6467.67 5615.20,6456.28 5600.65,6446.72 5589.38,6435.81 5584.86,6420.38 5564.37,6468.37 5573.33,6469.12 5579.73,6463.39 5583.57,6451.18 5584.86,6432.49 5537.50,6450.72 5537.59,6453.54 5536.61,6454.26 5534.95,6454.53 5533.90,6505.45 5550.29,6503.79 5563.31,6500.96 5574.98,6501.33">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="2080.00" y="6120.00" incLanes="-e19_0 e17_0 -e18_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="2066.02,6176.72 2136.72,6106.02 2129.92,6117.12 2030.08,6122.88 2029.94,6128.10 2028.87,6132.82 2026.88,6137.06 2023.96,6140.80 2060.39,6176.74 2063.20,6175.31 2064.61,6175.66">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="120.00" y="8160.00" incLanes="e18_0" intLanes=":n16_0_0" shape="120.00,8160.00 101.18,8142.23 139.65,8176.85">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n17" type="unregulated" x="2720.00" y="6840.00" incLanes="e20_0 e22_0" intLanes=":n17_0_0 :n17_1_0" shape="2807.28,6787.81 2772.95,6751.99 2770.12,6750.76 2669.89,6752.03">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n18" type="unregulated" x="5640.00" y="6520.00" incLanes="e21_0" intLanes=":n18_0_0" shape="5640.32,6519.67 5619.46,6540.87 5660.87,6499.46 5639.67,6520.32">
        <param key="kind" value="terminal:ACHARE"/>
    </junction>
    <junction id="n2" type="unregulated" x="3040.00" y="1040.00" incLanes="-e5_0 e1_0 -e4_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0 :n2_4_0 :n2_5_0 :n2_6_0 :n2_7_0 :n2_8_0" shape="3026.77,1104.43 3105.70,1043.04 3072.88,1021.52 3013.83,992.90 2953.15,966.69 2915.43,952.41 2887.96,1048.56 2889.93,1049.78 2889.50,1050.48 2888.14,1051.25 2927.86,1143.02">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n3" type="unregulated" x="360.00" y="2200.00" incLanes="e4_0 e2_0 -e8_0 -e9_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0 :n3_9_0 :n3_10_0 :n3_11_0 :n3_12_0 :n3_13_0 :n3_14_0 :n3_15_0" shape="448.94,2215.98 409.22,2124.21 406.41,2124.41 405.64,2123.46 405.30,2121.81 305.50,2127.92 306.73,2151.13 307.21,2168.12 306.93,2178.87 305.89,2183.40 390.10,2243.88 402.20,2232.34 416.37,2226.03 432.11,2221.67">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="6160.00" y="360.00" incLanes="-e3_0" intLanes=":n4_0_0" shape="6160.00,360.00 6134.85,334.34 6160.00,360.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="4120.00" y="2360.00" incLanes="-e10_0 e3_0 e7_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="4113.23,2423.94 4183.94,2353.23 4182.53,2350.41 4182.89,2349.01 4183.97,2347.60 4133.66,2296.29 4132.01,2297.56 4130.43,2298.06 4128.91,2297.80 4127.46,2296.76 4056.75,2367.45">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n6" type="unregulated" x="3880.00" y="2120.00" incLanes="-e7_0 e5_0 -e6_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="3882.87,2193.50 3953.49,2122.85 3938.25,2106.99 3920.82,2087.85 3903.83,2068.33 3889.91,2051.31 3810.98,2112.70 3811.09,2116.80 3809.38,2119.56 3806.50,2122.79 3877.21,2193.50 3880.04,2192.08 3881.45,2192.44">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="1960.00" y="4040.00" incLanes="-e17_0 e6_0 e16_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="1913.07,4094.57 2012.90,4088.81 2012.33,4075.81 2012.34,4066.12 2012.90,4059.74 2014.03,4056.67 1943.33,3985.97 1911.80,3989.35 1911.80,4090.65">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="80.00" y="2480.00" incLanes="-e12_0 e8_0 e11_0" intLanes=":n8_0_0 :n8_1_0 :n8_2_0 :n8_3_0 :n8_4_0 :n8_5_0 :n8_6_0 :n8_7_0 :n8_8_0" shape="83.02,2529.96 84.33,2430.05 114.21,2516.43 43.56,2445.80 35.44,2449.84 36.67,2510.13">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n9" type="unregulated" x="160.00" y="2480.00" incLanes="-e13_0 e9_0 e12_0" intLanes=":n9_0_0 :n9_1_0 :n9_2_0 :n9_3_0 :n9_4_0 :n9_5_0 :n9_6_0 :n9_7_0 :n9_8_0" shape="163.17,2549.62 229.50,2474.79 228.00,2472.26 228.15,2470.90 228.90,2469.47 147.60,2411.43 141.36,2419.86 136.38,2425.87 132.68,2429.47 130.24,2430.65 131.52,2529.33 142.41,2530.65 149.12,2534.71 154.93,2541.16">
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
    <connection from="-e16" to="-e13" fromLane="0" toLane="0" via=":n12_0_0" dir="l" state="M"/>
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
    <connection from="-e21" to="e20" fromLane="0" toLane="0" via=":n14_0_0" dir="R" state="M"/>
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
    <connection from="e6" to="-e16" fromLane="0" toLane="0" via=":n7_4_0" dir="s" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n7_5_0" dir="t" state="M"/>
    <connection from="e7" to="-e3" fromLane="0" toLane="0" via=":n5_6_0" dir="r" state="M"/>
    <connection from="e7" to="e10" fromLane="0" toLane="0" via=":n5_7_0" dir="s" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n5_8_0" dir="t" state="M"/>
    <connection from="e8" to="-e11" fromLane="0" toLane="0" via=":n8_3_0" dir="s" state="M"/>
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
    <connection from=":n12_0" to="-e13" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":n14_0" to="e20" fromLane="0" toLane="0" dir="R" state="M"/>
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
    <connection from=":n7_4" to="-e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_5" to="-e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_6" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_7" to="e17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_8" to="-e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_1" to="-e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n8_2" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_3" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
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
