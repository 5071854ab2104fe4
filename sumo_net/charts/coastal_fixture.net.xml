<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 11:52:01 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="coastal_fixture.nod.xml"/>
        <edge-files value="coastal_fixture.edg.xml"/>
    </input>

    <output>
        <output-file value="coastal_fixture.net.xml"/>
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

    <location netOffset="-500102.86,-5706176.52" convBoundary="0.00,0.00,19817.98,11177.62" origBoundary="3.001484,51.506572,3.287315,51.607073" projParameter="+proj=utm +zone=31 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="69.63" width="48.36" shape="12868.77,34.55 12856.08,35.40 12845.20,43.85 12836.13,59.88 12828.87,83.51"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" allow="ship" speed="8.00" length="118.81" width="48.36" shape="12868.77,34.55 12848.86,34.88 12809.45,36.70 12770.04,38.92 12750.13,40.43"/>
    </edge>
    <edge id=":n0_2" function="internal">
        <lane id=":n0_2_0" index="0" allow="ship" speed="8.00" length="70.63" width="48.36" shape="12868.77,34.55 12853.60,18.90 12850.25,5.81 12858.71,-4.73 12878.99,-12.72"/>
    </edge>
    <edge id=":n0_3" function="internal">
        <lane id=":n0_3_0" index="0" allow="ship" speed="8.00" length="139.14" width="48.36" shape="12740.00,-6.86 12763.09,-8.36 12809.50,-10.58 12855.90,-12.40 12878.99,-12.72"/>
    </edge>
    <edge id=":n0_4" function="internal">
        <lane id=":n0_4_0" index="0" allow="ship" speed="8.00" length="126.74" width="48.36" shape="12740.00,-6.86 12828.87,83.51"/>
    </edge>
    <edge id=":n0_5" function="internal">
        <lane id=":n0_5_0" index="0" allow="ship" speed="8.00" length="70.63" width="48.36" shape="12740.00,-6.86 12760.26,1.17 12768.71,11.72 12765.33,24.81 12750.13,40.43"/>
    </edge>
    <edge id=":n0_6" function="internal">
        <lane id=":n0_6_0" index="0" allow="ship" speed="8.00" length="59.13" width="48.36" shape="12781.76,72.59 12783.34,55.22 12778.60,44.06 12767.53,39.14 12750.13,40.43"/>
    </edge>
    <edge id=":n0_7" function="internal">
        <lane id=":n0_7_0" index="0" allow="ship" speed="8.00" length="129.35" width="48.36" shape="12781.76,72.59 12878.99,-12.72"/>
    </edge>
    <edge id=":n0_8" function="internal">
        <lane id=":n0_8_0" index="0" allow="ship" speed="8.00" length="70.63" width="48.36" shape="12781.76,72.59 12797.63,57.65 12810.77,54.49 12821.19,63.11 12828.87,83.51"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="106.92" width="50.00" shape="4158.03,1894.25 4158.03,1787.33"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="116.46" width="48.36" shape="4158.03,1894.25 4169.93,1878.98 4196.76,1852.22 4225.22,1826.44 4242.01,1814.14"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4158.03,1894.25 4170.53,1875.50 4183.03,1869.25 4195.53,1875.50 4208.03,1894.25"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="59.15" width="50.00" shape="4252.14,1861.43 4232.85,1867.02 4219.06,1874.36 4210.79,1883.43 4208.03,1894.25"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="120.56" width="50.00" shape="4252.14,1861.43 4233.77,1851.89 4201.83,1828.41 4171.52,1802.92 4158.03,1787.33"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="70.62" width="48.36" shape="4252.14,1861.43 4231.88,1853.40 4223.43,1842.85 4226.81,1829.76 4242.01,1814.14"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="52.17" width="48.36" shape="4208.03,1787.33 4210.16,1801.79 4216.53,1811.08 4227.15,1815.19 4242.01,1814.14"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="106.92" width="50.00" shape="4208.03,1787.33 4208.03,1894.25"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4208.03,1787.33 4195.53,1806.08 4183.03,1812.33 4170.53,1806.08 4158.03,1787.33"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="65.44" width="44.81" shape="19802.14,4990.08 19821.94,4986.12 19833.82,4990.08 19837.78,5001.97 19833.82,5021.77"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="50.48" width="50.00" shape="18764.37,6245.84 18715.29,6234.00"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" allow="ship" speed="8.00" length="247.69" width="50.00" shape="18764.37,6245.84 18789.16,5999.39"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18764.37,6245.84 18776.87,6227.09 18789.37,6220.84 18801.87,6227.09 18814.37,6245.84"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" allow="ship" speed="8.00" length="211.38" width="50.00" shape="18824.52,6034.75 18821.44,6068.52 18818.12,6139.74 18815.45,6211.24 18814.37,6245.84"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" allow="ship" speed="8.00" length="227.24" width="50.00" shape="18824.52,6034.75 18806.28,6066.74 18769.43,6134.03 18732.82,6201.49 18715.29,6234.00"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18824.52,6034.75 18802.42,6039.16 18789.16,6034.75 18784.74,6021.49 18789.16,5999.39"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" allow="ship" speed="8.00" length="242.66" width="50.00" shape="18670.79,6211.21 18689.75,6176.73 18729.50,6104.96 18769.50,6033.35 18789.16,5999.39"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" allow="ship" speed="8.00" length="147.69" width="50.00" shape="18670.79,6211.21 18814.37,6245.84"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18670.79,6211.21 18690.46,6200.22 18704.44,6200.35 18712.71,6211.62 18715.29,6234.00"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="50.61" width="50.00" shape="11658.13,5945.23 11608.24,5953.77"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="274.61" width="50.00" shape="11658.13,5945.23 11641.54,5904.08 11606.52,5817.85 11571.17,5731.82 11553.61,5691.30"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11658.13,5945.23 11663.19,5923.27 11672.68,5913.01 11686.58,5914.44 11704.90,5927.56"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" allow="ship" speed="8.00" length="294.83" width="50.00" shape="11588.96,5656.49 11608.33,5699.66 11647.61,5791.58 11686.54,5883.72 11704.90,5927.56"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" allow="ship" speed="8.00" length="297.90" width="50.00" shape="11588.96,5656.49 11608.24,5953.77"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" allow="ship" speed="8.00" length="72.46" width="50.00" shape="11588.96,5656.49 11593.18,5678.45 11588.69,5691.57 11575.50,5695.85 11553.61,5691.30"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" allow="ship" speed="8.00" length="261.40" width="50.00" shape="11558.26,5952.65 11553.61,5691.30"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" allow="ship" speed="8.00" length="148.78" width="50.00" shape="11558.26,5952.65 11704.90,5927.56"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11558.26,5952.65 11571.17,5934.19 11583.80,5928.22 11596.16,5934.74 11608.24,5953.77"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="108.02" width="50.00" shape="11575.61,8802.51 11467.59,8802.51"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="113.52" width="50.00" shape="11575.61,8802.51 11559.51,8791.16 11532.76,8765.51 11507.71,8738.20 11496.72,8721.85"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11575.61,8802.51 11556.86,8790.01 11550.61,8777.51 11556.86,8765.01 11575.61,8752.51"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="47.38" width="50.00" shape="11546.70,8722.96 11548.27,8735.89 11553.60,8745.13 11562.72,8750.67 11575.61,8752.51"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" allow="ship" speed="8.00" length="112.86" width="50.00" shape="11546.70,8722.96 11535.51,8739.14 11510.41,8766.07 11483.67,8791.33 11467.59,8802.51"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11546.70,8722.96 11533.79,8741.43 11521.16,8747.40 11508.80,8740.87 11496.72,8721.85"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" allow="ship" speed="8.00" length="47.98" width="50.00" shape="11467.59,8752.51 11480.08,8750.60 11489.10,8744.85 11494.64,8735.26 11496.72,8721.85"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" allow="ship" speed="8.00" length="108.02" width="50.00" shape="11467.59,8752.51 11575.61,8752.51"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="11467.59,8752.51 11486.34,8765.01 11492.59,8777.51 11486.34,8790.01 11467.59,8802.51"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="113.97" width="50.00" shape="12792.46,8803.08 12678.49,8802.51"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="124.78" width="50.00" shape="12792.46,8803.08 12776.67,8790.44 12747.43,8762.10 12718.71,8732.21 12704.46,8714.94"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12792.46,8803.08 12773.90,8790.30 12767.83,8777.71 12774.27,8765.30 12793.20,8753.08"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="72.73" width="50.00" shape="12751.24,8697.27 12761.72,8721.57 12772.21,8738.97 12782.71,8749.48 12793.20,8753.08"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" allow="ship" speed="8.00" length="127.93" width="50.00" shape="12751.24,8697.27 12678.49,8802.51"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12751.24,8697.27 12746.17,8719.23 12736.68,8729.49 12722.78,8728.06 12704.46,8714.94"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" allow="ship" speed="8.00" length="57.99" width="50.00" shape="12678.49,8752.52 12695.18,8750.17 12705.07,8743.12 12708.16,8731.38 12704.46,8714.94"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" allow="ship" speed="8.00" length="114.72" width="50.00" shape="12678.49,8752.52 12793.20,8753.08"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="12678.49,8752.52 12697.24,8765.02 12703.49,8777.51 12697.24,8790.01 12678.49,8802.51"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="55.81" width="50.00" shape="17366.52,8891.09 17357.46,8886.60 17341.01,8879.71 17324.36,8873.38 17314.71,8870.57"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="96.91" width="50.00" shape="17366.52,8891.09 17359.96,8875.25 17352.43,8844.95 17346.92,8814.16 17346.41,8796.90"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="69.86" width="50.00" shape="17366.52,8891.09 17360.76,8870.32 17364.04,8857.36 17376.38,8852.21 17397.78,8854.87"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="39.07" width="50.00" shape="17390.91,8819.70 17387.44,8829.51 17387.43,8838.64 17390.87,8847.10 17397.78,8854.87"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="91.97" width="50.00" shape="17390.91,8819.70 17378.40,8830.83 17354.08,8847.99 17329.13,8863.73 17314.71,8870.57"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17390.91,8819.70 17371.24,8830.69 17357.26,8830.55 17348.99,8819.29 17346.41,8796.90"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="41.08" width="50.00" shape="17315.45,8820.58 17324.40,8819.21 17332.54,8814.80 17339.87,8807.37 17346.41,8796.90"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="89.24" width="50.00" shape="17315.45,8820.58 17329.89,8825.51 17357.07,8836.53 17384.02,8848.15 17397.78,8854.87"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17315.45,8820.58 17334.02,8833.36 17340.08,8845.95 17333.64,8858.36 17314.71,8870.57"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="50.41" width="50.00" shape="18839.63,10341.96 18789.63,10348.40"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="305.97" width="50.00" shape="18839.63,10341.96 18815.41,10299.12 18763.69,10209.12 18711.67,10119.32 18686.56,10077.05"/>
    </edge>
    <edge id=":n16_2" function="internal">
        <lane id=":n16_2_0" index="0" allow="ship" speed="8.00" length="322.31" width="50.00" shape="18839.63,10341.96 18827.08,10291.74 18801.30,10185.40 18775.86,10078.99 18764.37,10028.57"/>
    </edge>
    <edge id=":n16_3" function="internal">
        <lane id=":n16_3_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18839.63,10341.96 18844.27,10319.91 18853.55,10309.47 18867.48,10310.63 18886.05,10323.40"/>
    </edge>
    <edge id=":n16_4" function="internal">
        <lane id=":n16_4_0" index="0" allow="ship" speed="8.00" length="303.42" width="50.00" shape="18814.37,10028.57 18825.30,10076.09 18849.51,10176.12 18874.06,10276.07 18886.05,10323.40"/>
    </edge>
    <edge id=":n16_5" function="internal">
        <lane id=":n16_5_0" index="0" allow="ship" speed="8.00" length="320.79" width="50.00" shape="18814.37,10028.57 18810.59,10079.95 18802.23,10188.50 18793.75,10297.04 18789.63,10348.40"/>
    </edge>
    <edge id=":n16_6" function="internal">
        <lane id=":n16_6_0" index="0" allow="ship" speed="8.00" length="136.69" width="50.00" shape="18814.37,10028.57 18686.56,10077.05"/>
    </edge>
    <edge id=":n16_7" function="internal">
        <lane id=":n16_7_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18814.37,10028.57 18801.87,10047.32 18789.37,10053.57 18776.87,10047.32 18764.37,10028.57"/>
    </edge>
    <edge id=":n16_8" function="internal">
        <lane id=":n16_8_0" index="0" allow="ship" speed="8.00" length="78.66" width="50.00" shape="18718.28,10047.02 18738.44,10062.28 18752.85,10064.29 18761.49,10053.06 18764.37,10028.57"/>
    </edge>
    <edge id=":n16_9" function="internal">
        <lane id=":n16_9_0" index="0" allow="ship" speed="8.00" length="323.31" width="50.00" shape="18718.28,10047.02 18745.76,10091.01 18802.83,10184.76 18859.56,10278.74 18886.05,10323.40"/>
    </edge>
    <edge id=":n16_10" function="internal">
        <lane id=":n16_10_0" index="0" allow="ship" speed="8.00" length="309.71" width="50.00" shape="18718.28,10047.02 18789.63,10348.40"/>
    </edge>
    <edge id=":n16_11" function="internal">
        <lane id=":n16_11_0" index="0" allow="ship" speed="8.00" length="63.79" width="50.00" shape="18718.28,10047.02 18721.61,10066.42 18717.43,10077.90 18705.75,10081.44 18686.56,10077.05"/>
    </edge>
    <edge id=":n16_12" function="internal">
        <lane id=":n16_12_0" index="0" allow="ship" speed="8.00" length="270.49" width="50.00" shape="18740.03,10342.20 18686.56,10077.05"/>
    </edge>
    <edge id=":n16_13" function="internal">
        <lane id=":n16_13_0" index="0" allow="ship" speed="8.00" length="314.57" width="50.00" shape="18740.03,10342.20 18744.09,10291.81 18752.43,10185.40 18760.65,10078.99 18764.37,10028.57"/>
    </edge>
    <edge id=":n16_14" function="internal">
        <lane id=":n16_14_0" index="0" allow="ship" speed="8.00" length="147.22" width="50.00" shape="18740.03,10342.20 18886.05,10323.40"/>
    </edge>
    <edge id=":n16_15" function="internal">
        <lane id=":n16_15_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="18740.03,10342.20 18754.76,10325.15 18767.93,10320.50 18779.55,10328.25 18789.63,10348.40"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="103.99" width="50.00" shape="4208.17,8476.44 4195.60,8443.45 4183.03,8432.45 4170.47,8443.45 4157.90,8476.43"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="198.29" width="50.00" shape="4208.17,8476.44 4199.78,8445.13 4182.68,8380.55 4165.85,8315.95 4158.29,8284.53"/>
    </edge>
    <edge id=":n17_2" function="internal">
        <lane id=":n17_2_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="4208.17,8476.44 4215.04,8454.98 4225.34,8445.54 4239.07,8448.12 4256.23,8462.71"/>
    </edge>
    <edge id=":n17_3" function="internal">
        <lane id=":n17_3_0" index="0" allow="ship" speed="8.00" length="183.71" width="50.00" shape="4207.80,8285.50 4215.21,8314.62 4231.53,8374.18 4248.09,8433.70 4256.23,8462.71"/>
    </edge>
    <edge id=":n17_4" function="internal">
        <lane id=":n17_4_0" index="0" allow="ship" speed="8.00" length="197.35" width="50.00" shape="4207.80,8285.50 4200.24,8316.77 4183.40,8381.04 4166.29,8445.28 4157.90,8476.43"/>
    </edge>
    <edge id=":n17_5" function="internal">
        <lane id=":n17_5_0" index="0" allow="ship" speed="8.00" length="72.32" width="50.00" shape="4207.80,8285.50 4195.06,8303.83 4182.56,8309.77 4170.30,8303.34 4158.29,8284.53"/>
    </edge>
    <edge id=":n17_6" function="internal">
        <lane id=":n17_6_0" index="0" allow="ship" speed="8.00" length="184.65" width="50.00" shape="4109.84,8462.70 4117.98,8433.54 4134.54,8373.69 4150.87,8313.80 4158.29,8284.53"/>
    </edge>
    <edge id=":n17_7" function="internal">
        <lane id=":n17_7_0" index="0" allow="ship" speed="8.00" length="146.38" width="50.00" shape="4109.84,8462.70 4256.23,8462.71"/>
    </edge>
    <edge id=":n17_8" function="internal">
        <lane id=":n17_8_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="4109.84,8462.70 4127.01,8448.11 4140.74,8445.54 4151.03,8454.98 4157.90,8476.43"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="95.18" width="50.00" shape="4116.11,8802.49 4099.86,8803.51 4068.61,8805.85 4037.41,8808.45 4021.25,8810.21"/>
    </edge>
    <edge id=":n18_1" function="internal">
        <lane id=":n18_1_0" index="0" allow="ship" speed="8.00" length="124.47" width="50.00" shape="4116.11,8802.49 4041.17,8703.11"/>
    </edge>
    <edge id=":n18_2" function="internal">
        <lane id=":n18_2_0" index="0" allow="ship" speed="8.00" length="72.94" width="50.00" shape="4116.11,8802.49 4097.38,8789.99 4091.14,8777.50 4097.39,8765.02 4116.13,8752.54"/>
    </edge>
    <edge id=":n18_3" function="internal">
        <lane id=":n18_3_0" index="0" allow="ship" speed="8.00" length="55.09" width="50.00" shape="4089.20,8716.83 4087.05,8732.45 4090.83,8743.60 4100.52,8750.30 4116.13,8752.54"/>
    </edge>
    <edge id=":n18_4" function="internal">
        <lane id=":n18_4_0" index="0" allow="ship" speed="8.00" length="115.66" width="50.00" shape="4089.20,8716.83 4078.28,8734.82 4056.25,8766.19 4033.71,8796.22 4021.25,8810.21"/>
    </edge>
    <edge id=":n18_5" function="internal">
        <lane id=":n18_5_0" index="0" allow="ship" speed="8.00" length="72.94" width="50.00" shape="4089.20,8716.83 4072.05,8731.41 4058.33,8733.98 4048.03,8724.55 4041.17,8703.11"/>
    </edge>
    <edge id=":n18_6" function="internal">
        <lane id=":n18_6_0" index="0" allow="ship" speed="8.00" length="69.84" width="50.00" shape="4008.18,8762.62 4016.79,8756.96 4025.16,8745.15 4033.29,8727.20 4041.17,8703.11"/>
    </edge>
    <edge id=":n18_7" function="internal">
        <lane id=":n18_7_0" index="0" allow="ship" speed="8.00" length="108.43" width="50.00" shape="4008.18,8762.62 4026.36,8760.45 4062.07,8757.05 4097.82,8753.91 4116.13,8752.54"/>
    </edge>
    <edge id=":n18_8" function="internal">
        <lane id=":n18_8_0" index="0" allow="ship" speed="8.00" length="72.08" width="50.00" shape="4008.18,8762.62 4029.29,8769.62 4038.51,8779.88 4035.83,8793.41 4021.25,8810.21"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="111.89" width="50.00" shape="4361.87,8802.51 4249.97,8802.44"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="120.98" width="50.00" shape="4361.87,8802.51 4346.11,8790.33 4317.78,8762.90 4290.25,8733.86 4276.89,8716.88"/>
    </edge>
    <edge id=":n19_2" function="internal">
        <lane id=":n19_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4361.87,8802.51 4343.12,8790.01 4336.87,8777.51 4343.12,8765.01 4361.87,8752.51"/>
    </edge>
    <edge id=":n19_3" function="internal">
        <lane id=":n19_3_0" index="0" allow="ship" speed="8.00" length="65.38" width="50.00" shape="4324.91,8703.15 4332.51,8724.75 4341.20,8740.17 4350.99,8749.43 4361.87,8752.51"/>
    </edge>
    <edge id=":n19_4" function="internal">
        <lane id=":n19_4_0" index="0" allow="ship" speed="8.00" length="124.39" width="50.00" shape="4324.91,8703.15 4249.97,8802.44"/>
    </edge>
    <edge id=":n19_5" function="internal">
        <lane id=":n19_5_0" index="0" allow="ship" speed="8.00" length="72.94" width="50.00" shape="4324.91,8703.15 4318.05,8724.59 4307.76,8734.03 4294.04,8731.45 4276.89,8716.88"/>
    </edge>
    <edge id=":n19_6" function="internal">
        <lane id=":n19_6_0" index="0" allow="ship" speed="8.00" length="55.11" width="50.00" shape="4249.96,8752.59 4265.57,8750.36 4275.26,8743.67 4279.03,8732.51 4276.89,8716.88"/>
    </edge>
    <edge id=":n19_7" function="internal">
        <lane id=":n19_7_0" index="0" allow="ship" speed="8.00" length="111.91" width="50.00" shape="4249.96,8752.59 4361.87,8752.51"/>
    </edge>
    <edge id=":n19_8" function="internal">
        <lane id=":n19_8_0" index="0" allow="ship" speed="8.00" length="72.80" width="50.00" shape="4249.96,8752.59 4268.65,8765.05 4274.89,8777.50 4268.66,8789.97 4249.97,8802.44"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="78.92" width="48.36" shape="11523.65,5660.87 11511.26,5645.00 11503.81,5627.57 11501.32,5608.59 11503.79,5588.06"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="29.25" width="50.00" shape="11550.90,5598.97 11549.92,5606.78 11550.78,5613.88 11553.48,5620.29 11558.00,5625.99"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="47.14" width="50.00" shape="1394.34,9792.43 1383.45,9784.78 1372.86,9782.13 1362.58,9784.47 1352.60,9791.79"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="110.75" width="50.00" shape="1394.34,9792.43 1390.96,9773.53 1390.40,9737.39 1392.32,9701.27 1396.38,9682.46"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" allow="ship" speed="8.00" length="66.06" width="50.00" shape="1394.34,9792.43 1391.25,9772.27 1395.79,9760.47 1407.95,9757.02 1427.74,9761.92"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" allow="ship" speed="8.00" length="52.50" width="50.00" shape="1424.61,9714.90 1417.46,9726.19 1415.60,9737.79 1419.03,9749.70 1427.74,9761.92"/>
    </edge>
    <edge id=":n20_4" function="internal">
        <lane id=":n20_4_0" index="0" allow="ship" speed="8.00" length="105.34" width="50.00" shape="1424.61,9714.90 1352.60,9791.79"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" allow="ship" speed="8.00" length="62.81" width="50.00" shape="1424.61,9714.90 1405.38,9717.38 1394.27,9712.80 1391.27,9701.16 1396.38,9682.46"/>
    </edge>
    <edge id=":n20_6" function="internal">
        <lane id=":n20_6_0" index="0" allow="ship" speed="8.00" length="108.33" width="50.00" shape="1317.25,9756.44 1396.38,9682.46"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" allow="ship" speed="8.00" length="111.35" width="50.00" shape="1317.25,9756.44 1336.32,9753.72 1372.60,9754.36 1408.82,9757.41 1427.74,9761.92"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="1317.25,9756.44 1339.34,9752.02 1352.60,9756.44 1357.02,9769.70 1352.60,9791.79"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="17.68,11126.72 -4.42,11131.14 -17.68,11126.72 -22.10,11113.46 -17.68,11091.37"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="8.00" length="57.23" width="50.00" shape="12877.56,10831.75 12873.02,10813.38 12866.36,10800.07 12857.58,10791.81 12846.67,10788.59"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" allow="ship" speed="8.00" length="119.82" width="50.00" shape="12877.56,10831.75 12887.64,10813.79 12911.90,10782.84 12938.10,10753.52 12953.99,10740.44"/>
    </edge>
    <edge id=":n22_2" function="internal">
        <lane id=":n22_2_0" index="0" allow="ship" speed="8.00" length="73.00" width="50.00" shape="12877.56,10831.75 12886.81,10811.20 12898.11,10802.99 12911.47,10807.10 12926.87,10823.53"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" allow="ship" speed="8.00" length="51.16" width="50.00" shape="12954.58,10790.43 12940.42,10792.65 12931.08,10798.90 12926.56,10809.20 12926.87,10823.53"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" allow="ship" speed="8.00" length="107.92" width="50.00" shape="12954.58,10790.43 12846.67,10788.59"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="12954.58,10790.43 12935.69,10778.16 12929.29,10765.73 12935.39,10753.16 12953.99,10740.44"/>
    </edge>
    <edge id=":n22_6" function="internal">
        <lane id=":n22_6_0" index="0" allow="ship" speed="8.00" length="104.46" width="50.00" shape="12849.55,10738.87 12953.99,10740.44"/>
    </edge>
    <edge id=":n22_7" function="internal">
        <lane id=":n22_7_0" index="0" allow="ship" speed="8.00" length="115.09" width="50.00" shape="12849.55,10738.87 12864.55,10751.03 12890.44,10778.06 12915.22,10806.66 12926.87,10823.53"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" allow="ship" speed="8.00" length="72.73" width="50.00" shape="12849.55,10738.87 12867.47,10752.38 12872.97,10765.17 12866.04,10777.24 12846.67,10788.59"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="51.35" width="50.00" shape="18722.85,10735.01 18715.19,10729.66 18704.49,10725.90 18690.77,10723.73 18674.00,10723.15"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="89.96" width="50.00" shape="18722.85,10735.01 18717.64,10720.83 18710.36,10693.08 18704.08,10664.48 18701.85,10647.75"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18722.85,10735.01 18718.43,10712.91 18722.85,10699.65 18736.11,10695.24 18758.21,10699.66"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="47.50" width="50.00" shape="18751.42,10653.94 18750.22,10669.77 18750.95,10682.67 18753.61,10692.63 18758.21,10699.66"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="104.46" width="50.00" shape="18751.42,10653.94 18740.10,10668.45 18715.62,10691.80 18689.68,10713.52 18674.00,10723.15"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="8.00" length="72.95" width="50.00" shape="18751.42,10653.94 18736.70,10670.98 18723.54,10675.63 18711.92,10667.89 18701.85,10647.75"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" allow="ship" speed="8.00" length="42.30" width="50.00" shape="18673.42,10673.15 18684.68,10671.45 18693.17,10666.65 18698.90,10658.75 18701.85,10647.75"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" allow="ship" speed="8.00" length="88.99" width="50.00" shape="18673.42,10673.15 18689.74,10676.68 18717.52,10684.84 18744.45,10693.78 18758.21,10699.66"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="18673.42,10673.15 18692.31,10685.43 18698.71,10697.85 18692.61,10710.43 18674.00,10723.15"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="146.91" width="50.00" shape="19133.56,10942.20 19010.92,11023.07"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="48.98" width="50.00" shape="19046.26,10987.72 19087.15,10960.76"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="72.89" width="50.00" shape="12985.16,11173.52 12975.93,11194.03 12964.65,11202.23 12951.32,11198.13 12935.93,11181.72"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="64.17" width="48.36" shape="17886.10,1132.40 17880.13,1125.41 17868.57,1118.84 17851.41,1112.69 17828.66,1106.96"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="100.39" width="50.00" shape="17886.10,1132.40 17883.18,1115.62 17878.74,1082.81 17874.68,1049.91 17872.90,1032.90"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17886.10,1132.40 17889.97,1110.20 17898.89,1099.44 17912.85,1100.12 17931.85,1112.24"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="79.86" width="50.00" shape="17922.90,1032.90 17924.01,1046.76 17926.62,1072.73 17929.60,1098.61 17931.85,1112.24"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="120.64" width="48.36" shape="17922.90,1032.90 17909.40,1048.49 17879.04,1073.97 17847.05,1097.43 17828.66,1106.96"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="17922.90,1032.90 17910.40,1051.65 17897.90,1057.90 17885.40,1051.65 17872.90,1032.90"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="52.22" width="50.00" shape="17838.88,1059.69 17853.76,1060.77 17864.40,1056.67 17870.77,1047.38 17872.90,1032.90"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="106.93" width="50.00" shape="17838.88,1059.69 17856.80,1068.06 17887.88,1084.99 17917.71,1102.40 17931.85,1112.24"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="70.62" width="48.36" shape="17838.88,1059.69 17854.05,1075.34 17857.40,1088.43 17848.94,1098.97 17828.66,1106.96"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="4158.04,68.57 4170.54,49.83 4183.03,43.58 4195.53,49.83 4208.03,68.57"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="72.99" width="50.00" shape="17872.91,274.30 17885.41,255.56 17897.90,249.31 17910.39,255.56 17922.89,274.30"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="113.30" width="50.00" shape="19749.68,5105.79 19671.48,5187.78"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="121.84" width="50.00" shape="19749.68,5105.79 19629.17,5087.84"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="65.18" width="44.81" shape="19749.68,5105.79 19729.96,5109.75 19718.12,5105.81 19714.17,5093.98 19718.10,5074.25"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="55.63" width="44.81" shape="19674.92,5067.67 19683.33,5081.05 19693.33,5086.60 19704.92,5084.34 19718.10,5074.25"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="120.42" width="50.00" shape="19674.92,5067.67 19676.51,5089.26 19676.17,5129.15 19674.35,5168.32 19671.48,5187.78"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="19674.92,5067.67 19671.05,5089.87 19662.13,5100.63 19648.17,5099.95 19629.17,5087.84"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="67.93" width="50.00" shape="19636.13,5152.43 19641.29,5142.79 19641.85,5128.82 19637.81,5110.50 19629.17,5087.84"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="113.27" width="44.81" shape="19636.13,5152.43 19718.10,5074.25"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="73.01" width="50.00" shape="19636.13,5152.43 19658.22,5148.01 19671.48,5152.43 19675.90,5165.69 19671.48,5187.78"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="4158.03,5059.93 4156.22,5047.24 4150.78,5038.18 4141.72,5032.74 4129.03,5030.93"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="108.00" width="50.00" shape="4158.03,5059.93 4158.03,4951.93"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4158.03,5059.93 4170.53,5041.18 4183.03,5034.93 4195.53,5041.18 4208.03,5059.93"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="108.00" width="50.00" shape="4208.03,4951.93 4208.03,5059.93"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="112.41" width="50.00" shape="4208.03,4951.93 4196.94,4968.02 4171.87,4994.76 4145.13,5019.83 4129.03,5030.93"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4208.03,4951.93 4195.53,4970.68 4183.03,4976.93 4170.53,4970.68 4158.03,4951.93"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="46.77" width="50.00" shape="4129.03,4980.93 4141.72,4979.11 4150.78,4973.68 4156.22,4964.61 4158.03,4951.93"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="112.41" width="50.00" shape="4129.03,4980.93 4145.13,4992.02 4171.87,5017.09 4196.94,5043.83 4208.03,5059.93"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="4129.03,4980.93 4147.78,4993.43 4154.03,5005.93 4147.78,5018.43 4129.03,5030.93"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="73.02" width="50.00" shape="-0.00,5030.93 -18.75,5018.43 -25.00,5005.93 -18.75,4993.43 -0.00,4980.93"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="1.50" width="50.00" shape="4208.03,8224.97 4206.60,8224.51"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="1.48" width="50.00" shape="4159.45,8225.43 4158.03,8224.97"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" spreadType="center" shape="4177.90,1827.88 12818.33,-23.64">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="8690.90" width="48.36" shape="4242.01,1814.14 12740.00,-6.86"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e1" from="n2" to="n0" priority="1" spreadType="center" shape="11496.91,5617.74 12799.84,-5.46">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="5661.59" width="48.36" shape="11503.79,5588.06 12781.76,72.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e10" from="n11" to="n6" priority="1" spreadType="center" shape="18771.69,6016.86 19663.51,5125.05">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="1197.79" width="50.00" shape="18789.16,5999.39 19636.13,5152.43"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="-e11" from="n12" to="n2" priority="1" spreadType="center" shape="11571.38,5709.35 11498.96,5635.80">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="42.70" width="50.00" shape="11553.61,5691.30 11523.65,5660.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="317.3"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" spreadType="center" shape="11495.49,8777.16 11564.07,5691.11">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="2769.88" width="50.00" shape="11496.72,8721.85 11558.26,5952.65"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" spreadType="center" shape="12731.51,8786.53 11565.67,5700.50">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="2960.77" width="50.00" shape="12704.46,8714.94 11658.13,5945.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="-e14" from="n15" to="n11" priority="1" spreadType="center" shape="17326.96,8834.87 18767.11,6023.14">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="2905.13" width="50.00" shape="17346.41,8796.90 18670.79,6211.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="-e15" from="n16" to="n11" priority="1" spreadType="center" shape="18764.37,10149.15 18764.37,6034.54">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="3782.73" width="50.00" shape="18764.37,10028.57 18764.37,6245.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1798.2"/>
    </edge>
    <edge id="-e16" from="n17" to="n9" priority="1" spreadType="center" shape="4158.03,8297.49 4159.55,8220.36">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="59.10" width="50.00" shape="4158.29,8284.53 4159.45,8225.43"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2522.8"/>
    </edge>
    <edge id="-e17" from="n18" to="n17" priority="1" spreadType="center" shape="4021.53,8771.86 4159.00,8290.63">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="250.02" width="50.00" shape="4041.17,8703.11 4109.84,8462.70"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="-e18" from="n19" to="n17" priority="1" spreadType="center" shape="4296.52,8785.58 4159.00,8304.36">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="250.07" width="50.00" shape="4276.89,8716.88 4208.17,8476.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="-e19" from="n20" to="n18" priority="1" spreadType="center" shape="1353.81,9719.88 1645.78,9463.26 4039.02,8753.48">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="2796.14" width="50.00" shape="1396.38,9682.46 1645.78,9463.26 4008.18,8762.62"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="312.9"/>
    </edge>
    <edge id="-e2" from="n3" to="n0" priority="1" spreadType="center" shape="17892.90,1120.85 12818.29,23.63">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="5074.50" width="48.36" shape="17828.66,1106.96 12868.77,34.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e20" from="n19" to="n18" priority="1" spreadType="center" shape="4322.45,8802.41 4045.89,8802.51">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="133.87" width="50.00" shape="4249.97,8802.44 4116.11,8802.49"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="-e21" from="n13" to="n19" priority="1" spreadType="center" shape="11520.49,8802.51 4320.10,8802.51">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="7105.72" width="50.00" shape="11467.59,8802.51 4361.87,8802.51"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="-e22" from="n14" to="n13" priority="1" spreadType="center" shape="12755.33,8802.51 11520.49,8802.51">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="1102.88" width="50.00" shape="12678.49,8802.51 11575.61,8802.51"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1591.7"/>
    </edge>
    <edge id="-e23" from="n15" to="n14" priority="1" spreadType="center" shape="17349.07,8871.09 12754.45,8802.51">
        <lane id="-e23_0" index="0" allow="ship" speed="8.00" length="4522.75" width="50.00" shape="17314.71,8870.57 12792.46,8803.08"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="-e24" from="n16" to="n15" priority="1" spreadType="center" shape="18771.69,10166.68 18103.62,9463.26 17333.47,8865.44">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="1779.60" width="50.00" shape="18686.56,10077.05 18103.62,9463.26 17366.52,8891.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="460.1"/>
    </edge>
    <edge id="-e25" from="n21" to="n20" priority="1" spreadType="center" shape="-17.90,11091.59 1353.81,9719.88">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="1887.87" width="50.00" shape="-17.68,11091.37 1317.25,9756.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="-e26" from="n22" to="n20" priority="1" spreadType="center" shape="12890.59,10791.13 1782.93,10149.00 1353.81,9755.23">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="11609.61" width="50.00" shape="12846.67,10788.59 1782.93,10149.00 1394.34,9792.43"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="401.1"/>
    </edge>
    <edge id="-e27" from="n23" to="n16" priority="1" spreadType="center" shape="18695.87,10695.62 18764.56,10145.90">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="307.92" width="50.00" shape="18701.85,10647.75 18740.03,10342.20"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1187.5"/>
    </edge>
    <edge id="-e28" from="n24" to="n16" priority="1" spreadType="center" shape="19177.82,11187.42 18766.15,10158.29">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="666.47" width="50.00" shape="19087.15,10960.76 18839.63,10341.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="-e29" from="n22" to="n23" priority="1" spreadType="center" shape="12891.68,10741.17 18720.60,10672.60">
        <lane id="-e29_0" index="0" allow="ship" speed="8.00" length="5719.82" width="50.00" shape="12953.99,10740.44 18673.42,10673.15"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1027.4"/>
    </edge>
    <edge id="-e3" from="n1" to="n4" priority="1" spreadType="center" shape="4158.03,1851.51 4158.04,68.22">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="1718.76" width="50.00" shape="4158.03,1787.33 4158.04,68.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="559.9"/>
    </edge>
    <edge id="-e30" from="n24" to="n23" priority="1" spreadType="center" shape="19183.80,11195.93 18703.11,10715.27">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="407.38" width="50.00" shape="19010.92,11023.07 18722.85,10735.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="-e31" from="n25" to="n22" priority="1" spreadType="center" shape="12936.18,11183.19 12867.31,10770.28">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="354.81" width="50.00" shape="12935.93,11181.72 12877.56,10831.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="204.7"/>
    </edge>
    <edge id="-e4" from="n3" to="n5" priority="1" spreadType="center" shape="17872.90,1097.19 17872.91,273.54">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="758.60" width="50.00" shape="17872.90,1032.90 17872.91,274.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="207.5"/>
    </edge>
    <edge id="-e5" from="n6" to="n3" priority="1" spreadType="center" shape="19658.01,5153.29 17875.02,1107.27">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="4322.48" width="50.00" shape="19629.17,5087.84 17886.10,1132.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="-e6" from="n7" to="n1" priority="1" spreadType="center" shape="4158.03,5006.12 4158.03,1851.51">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="3057.68" width="50.00" shape="4158.03,4951.93 4158.03,1894.25"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2479.8"/>
    </edge>
    <edge id="-e7" from="n7" to="n8" priority="1" spreadType="center" shape="4183.03,5030.93 -0.15,5030.93">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="4129.03" width="50.00" shape="4129.03,5030.93 -0.00,5030.93"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="-e8" from="n9" to="n7" priority="1" spreadType="center" shape="4158.03,8229.11 4158.03,5005.93">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="3165.05" width="50.00" shape="4158.03,8224.97 4158.03,5059.93"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2659.9"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" spreadType="center" shape="19663.28,5129.15 19802.14,4990.08">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="118.94" width="44.81" shape="19718.10,5074.25 19802.14,4990.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="179.2"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" spreadType="center" shape="12828.47,23.64 4188.04,1875.16">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="8690.90" width="48.36" shape="12750.13,40.43 4252.14,1861.43"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e1" from="n0" to="n2" priority="1" spreadType="center" shape="12846.96,5.46 11544.02,5628.65">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="5661.59" width="48.36" shape="12828.87,83.51 11550.90,5598.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e10" from="n6" to="n11" priority="1" spreadType="center" shape="19698.86,5160.40 18807.04,6052.22">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="1197.79" width="50.00" shape="19671.48,5187.78 18824.52,6034.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="e11" from="n2" to="n12" priority="1" spreadType="center" shape="11533.19,5601.56 11606.74,5673.99">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="43.46" width="50.00" shape="11558.00,5625.99 11588.96,5656.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="317.3"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" spreadType="center" shape="11614.06,5692.22 11545.48,8778.27">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="2769.88" width="50.00" shape="11608.24,5953.77 11546.70,8722.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" spreadType="center" shape="11612.45,5682.83 12778.28,8768.86">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="2960.77" width="50.00" shape="11704.90,5927.56 12751.24,8697.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="e14" from="n11" to="n15" priority="1" spreadType="center" shape="18811.62,6045.94 17371.47,8857.66">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="2905.13" width="50.00" shape="18715.29,6234.00 17390.91,8819.70"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="e15" from="n11" to="n16" priority="1" spreadType="center" shape="18814.37,6034.54 18814.37,10149.15">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="3782.73" width="50.00" shape="18814.37,6245.84 18814.37,10028.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1798.2"/>
    </edge>
    <edge id="e16" from="n9" to="n17" priority="1" spreadType="center" shape="4206.52,8220.36 4208.03,8297.49">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="61.00" width="50.00" shape="4206.60,8224.51 4207.80,8285.50"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2522.8"/>
    </edge>
    <edge id="e17" from="n17" to="n18" priority="1" spreadType="center" shape="4207.07,8304.36 4069.55,8785.58">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="250.02" width="50.00" shape="4157.90,8476.43 4089.20,8716.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="e18" from="n17" to="n19" priority="1" spreadType="center" shape="4207.07,8290.63 4344.53,8771.86">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="250.06" width="50.00" shape="4256.23,8462.71 4324.91,8703.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="e19" from="n18" to="n20" priority="1" spreadType="center" shape="4052.75,8801.55 1645.78,9463.26 1389.16,9755.23">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="2798.63" width="50.00" shape="4021.25,8810.21 1645.78,9463.26 1424.61,9714.90"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="312.9"/>
    </edge>
    <edge id="e2" from="n0" to="n3" priority="1" spreadType="center" shape="12828.51,-23.63 17903.12,1073.58">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="5074.50" width="48.36" shape="12878.99,-12.72 17838.88,1059.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e20" from="n18" to="n19" priority="1" spreadType="center" shape="4045.89,8752.51 4322.45,8752.62">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="133.83" width="50.00" shape="4116.13,8752.54 4249.96,8752.59"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="e21" from="n19" to="n13" priority="1" spreadType="center" shape="4320.10,8752.51 11520.49,8752.51">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="7105.72" width="50.00" shape="4361.87,8752.51 11467.59,8752.51"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="e22" from="n13" to="n14" priority="1" spreadType="center" shape="11520.49,8752.51 12755.33,8752.52">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="1102.88" width="50.00" shape="11575.61,8752.51 12678.49,8752.52"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1591.7"/>
    </edge>
    <edge id="e23" from="n14" to="n15" priority="1" spreadType="center" shape="12755.20,8752.52 17349.81,8821.09">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="4522.75" width="50.00" shape="12793.20,8753.08 17315.45,8820.58"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="e24" from="n15" to="n16" priority="1" spreadType="center" shape="17365.14,8826.74 18103.62,9463.26 18807.04,10131.32">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="1779.55" width="50.00" shape="17397.78,8854.87 18103.62,9463.26 18718.28,10047.02"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="460.1"/>
    </edge>
    <edge id="e25" from="n20" to="n21" priority="1" spreadType="center" shape="1389.16,9755.23 17.45,11126.95">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="1887.87" width="50.00" shape="1352.60,9791.79 17.68,11126.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="e26" from="n20" to="n22" priority="1" spreadType="center" shape="1389.16,9719.88 1782.93,10149.00 12893.36,10741.21">
        <lane id="e26_0" index="0" allow="ship" speed="8.00" length="11607.68" width="50.00" shape="1427.74,9761.92 1782.93,10149.00 12849.55,10738.87"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="false"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="401.1"/>
    </edge>
    <edge id="e27" from="n16" to="n23" priority="1" spreadType="center" shape="18814.17,10152.10 18745.43,10701.81">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="307.92" width="50.00" shape="18789.63,10348.40 18751.42,10653.94"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1187.5"/>
    </edge>
    <edge id="e28" from="n16" to="n24" priority="1" spreadType="center" shape="18812.58,10139.72 19224.23,11168.86">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="666.47" width="50.00" shape="18886.05,10323.40 19133.56,10942.20"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="e29" from="n23" to="n22" priority="1" spreadType="center" shape="18721.19,10722.59 12892.27,10791.17">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="5719.82" width="50.00" shape="18674.00,10723.15 12954.58,10790.43"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1027.4"/>
    </edge>
    <edge id="e3" from="n4" to="n1" priority="1" spreadType="center" shape="4208.03,68.22 4208.03,1851.51">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="1718.76" width="50.00" shape="4208.03,68.57 4208.03,1787.33"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="559.9"/>
    </edge>
    <edge id="e30" from="n23" to="n24" priority="1" spreadType="center" shape="18738.47,10679.92 19219.13,11160.60">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="407.38" width="50.00" shape="18758.21,10699.66 19046.26,10987.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="e31" from="n22" to="n25" priority="1" spreadType="center" shape="12916.63,10762.06 12985.41,11174.99">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="354.80" width="50.00" shape="12926.87,10823.53 12985.16,11173.52"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="204.7"/>
    </edge>
    <edge id="e4" from="n5" to="n3" priority="1" spreadType="center" shape="17922.89,273.54 17922.90,1097.19">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="758.61" width="50.00" shape="17922.89,274.30 17922.90,1032.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="207.5"/>
    </edge>
    <edge id="e5" from="n3" to="n6" priority="1" spreadType="center" shape="17920.78,1087.11 19703.77,5133.12">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="4322.48" width="50.00" shape="17931.85,1112.24 19674.92,5067.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="e6" from="n1" to="n7" priority="1" spreadType="center" shape="4208.03,1851.51 4208.03,5006.12">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="3057.68" width="50.00" shape="4208.03,1894.25 4208.03,4951.93"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2479.8"/>
    </edge>
    <edge id="e7" from="n8" to="n7" priority="1" spreadType="center" shape="-0.15,4980.93 4183.03,4980.93">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="4129.03" width="50.00" shape="-0.00,4980.93 4129.03,4980.93"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="e8" from="n7" to="n9" priority="1" spreadType="center" shape="4208.03,5005.93 4208.03,8229.11">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="3165.05" width="50.00" shape="4208.03,5059.93 4208.03,8224.97"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2659.9"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" spreadType="center" shape="19833.82,5021.77 19694.75,5160.63">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="118.91" width="44.81" shape="19833.82,5021.77 19749.68,5105.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="179.2"/>
    </edge>

    <junction id="n0" type="unregulated" x="12823.40" y="0.00" incLanes="-e2_0 -e0_0 -e1_0" intLanes=":n0_0_0 :n0_1_0 :n0_2_0 :n0_3_0 :n0_4_0 :n0_5_0 :n0_6_0 :n0_7_0 :n0_8_0" shape="12863.66,58.18 12884.10,-36.35 12853.93,-38.40 12809.52,-37.37 12765.11,-34.37 12734.93,-30.50 12755.20,64.07 12757.90,64.42 12758.35,65.48 12758.20,67.13 12852.43,88.96 12855.88,75.18 12858.90,65.46 12861.50,59.79">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="4183.03" y="1851.51" incLanes="-e6_0 e0_0 e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="4133.03,1894.25 4233.03,1894.25 4234.55,1892.18 4239.08,1889.96 4246.63,1887.59 4257.21,1885.07 4236.95,1790.50 4234.01,1790.13 4233.28,1789.03 4233.03,1787.33 4133.03,1787.33">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n10" type="unregulated" x="19817.98" y="5005.93" incLanes="-e9_0" intLanes=":n10_0_0" shape="19817.98,5005.93 19849.64,5037.64 19786.27,4974.26">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n11" type="unregulated" x="18789.37" y="6034.54" incLanes="-e15_0 e10_0 -e14_0" intLanes=":n11_0_0 :n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_8_0" shape="18739.37,6245.84 18839.37,6245.84 18837.32,6207.56 18834.15,6146.38 18834.29,6086.59 18842.19,6052.42 18771.48,5981.71 18746.42,6020.12 18707.66,6089.05 18670.07,6158.83 18648.54,6199.81 18737.54,6245.40">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n12" type="unregulated" x="11589.06" y="5691.67" incLanes="-e13_0 e11_0 -e12_0" intLanes=":n12_0_0 :n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_8_0" shape="11634.74,5954.06 11728.29,5918.72 11708.08,5867.61 11670.90,5776.64 11632.04,5686.77 11606.78,5638.94 11535.80,5708.84 11533.26,5952.10 11633.24,5954.32">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n13" type="unregulated" x="11520.49" y="8777.51" incLanes="-e22_0 e12_0 e21_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_8_0" shape="11575.61,8827.51 11575.61,8727.51 11572.63,8726.51 11571.91,8725.26 11571.70,8723.52 11471.73,8721.29 11471.41,8724.01 11470.62,8725.96 11469.35,8727.13 11467.59,8727.51 11467.59,8827.51">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="12754.83" y="8777.51" incLanes="-e23_0 e13_0 e22_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_8_0" shape="12792.09,8828.08 12793.58,8728.09 12790.89,8725.59 12786.84,8718.14 12781.42,8705.76 12774.62,8688.44 12681.08,8723.78 12681.14,8726.58 12680.15,8727.28 12678.49,8727.52 12678.49,8827.51">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="17349.31" y="8846.09" incLanes="-e24_0 e14_0 e23_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="17350.17,8910.04 17414.11,8835.95 17412.68,8833.71 17412.68,8832.45 17413.16,8831.09 17324.16,8785.51 17321.69,8789.93 17319.48,8793.09 17317.53,8794.97 17315.83,8795.58 17314.34,8895.57 17325.94,8896.29 17333.77,8898.47 17340.85,8902.83">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="18789.37" y="10149.00" incLanes="-e28_0 e15_0 e24_0 -e27_0" intLanes=":n16_0_0 :n16_1_0 :n16_2_0 :n16_3_0 :n16_4_0 :n16_5_0 :n16_6_0 :n16_7_0 :n16_8_0 :n16_9_0 :n16_10_0 :n16_11_0 :n16_12_0 :n16_13_0 :n16_14_0 :n16_15_0" shape="18816.41,10351.25 18909.26,10314.11 18894.42,10263.22 18870.83,10172.01 18848.98,10080.47 18839.37,10028.57 18739.37,10028.57 18738.64,10030.88 18737.73,10030.77 18736.47,10029.81 18668.40,10094.23 18715.22,10339.10 18814.43,10351.50">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n17" type="unregulated" x="4183.03" y="8297.49" incLanes="-e18_0 e16_0 -e17_0" intLanes=":n17_0_0 :n17_1_0 :n17_2_0 :n17_3_0 :n17_4_0 :n17_5_0 :n17_6_0 :n17_7_0 :n17_8_0" shape="4184.13,8483.30 4280.27,8455.84 4254.15,8371.28 4239.47,8319.70 4232.81,8286.00 4133.29,8284.03 4126.63,8318.04 4111.94,8370.29 4096.05,8422.36 4085.81,8455.83 4181.93,8483.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n18" type="unregulated" x="4045.89" y="8777.51" incLanes="-e20_0 e17_0 -e19_0" intLanes=":n18_0_0 :n18_1_0 :n18_2_0 :n18_3_0 :n18_4_0 :n18_5_0 :n18_6_0 :n18_7_0 :n18_8_0" shape="4116.10,8827.49 4116.14,8727.54 4113.41,8726.58 4113.00,8725.38 4113.24,8723.69 4017.13,8696.24 4011.75,8714.31 4007.36,8727.38 4003.96,8735.44 4001.55,8738.51 4027.88,8834.32 4048.32,8830.46 4071.65,8828.42 4095.16,8827.63">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n19" type="unregulated" x="4320.18" y="8777.51" incLanes="-e21_0 e18_0 e20_0" intLanes=":n19_0_0 :n19_1_0 :n19_2_0 :n19_3_0 :n19_4_0 :n19_5_0 :n19_6_0 :n19_7_0 :n19_8_0" shape="4361.87,8827.51 4361.87,8727.51 4359.56,8725.56 4356.64,8719.71 4353.10,8709.95 4348.95,8696.28 4252.85,8723.75 4252.67,8726.63 4251.63,8727.35 4249.95,8727.59 4249.98,8827.44">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n2" type="unregulated" x="11520.49" y="5623.09" incLanes="-e11_0 e1_0" intLanes=":n2_0_0 :n2_1_0" shape="11506.10,5678.69 11575.54,5608.18 11574.47,5606.46 11574.33,5605.48 11574.45,5604.43 11480.23,5582.60 11476.94,5609.80 11480.15,5634.88 11489.87,5657.84">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="1371.49" y="9737.55" incLanes="-e26_0 e19_0 -e25_0" intLanes=":n20_0_0 :n20_1_0 :n20_2_0 :n20_3_0 :n20_4_0 :n20_5_0 :n20_6_0 :n20_7_0 :n20_8_0" shape="1375.81,9809.35 1446.20,9745.05 1443.05,9741.27 1441.16,9738.15 1440.53,9735.71 1441.17,9733.94 1379.97,9663.60 1299.57,9738.76 1370.28,9809.47 1373.02,9808.09 1374.41,9808.39">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n21" type="unregulated" x="0.00" y="11109.04" incLanes="e25_0" intLanes=":n21_0_0" shape="0.00,11109.04 35.35,11144.40 -0.00,11109.04">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n22" type="unregulated" x="12891.97" y="10766.17" incLanes="-e31_0 e29_0 e26_0" intLanes=":n22_0_0 :n22_1_0 :n22_2_0 :n22_3_0 :n22_4_0 :n22_5_0 :n22_6_0 :n22_7_0 :n22_8_0" shape="12852.90,10835.85 12951.53,10819.43 12952.04,10816.45 12953.17,10815.70 12954.88,10815.43 12953.70,10715.44 12850.99,10713.91 12845.23,10813.55 12847.21,10815.03 12849.15,10819.24 12851.04,10826.18">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n23" type="unregulated" x="18720.79" y="10697.60" incLanes="-e30_0 e27_0 -e29_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_8_0" shape="18705.17,10752.69 18775.88,10681.98 18774.98,10679.49 18774.74,10674.51 18775.15,10667.03 18776.23,10657.04 18677.04,10644.65 18675.85,10647.26 18674.68,10647.92 18673.12,10648.15 18674.30,10748.15 18685.99,10748.31 18695.03,10749.13 18701.43,10750.58">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="19200.81" y="11177.62" incLanes="e28_0 e30_0" intLanes=":n24_0_0 :n24_1_0" shape="19156.78,10932.91 19063.94,10970.05 18993.24,11040.74">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n25" type="unregulated" x="12960.55" y="11177.62" incLanes="e31_0" intLanes=":n25_0_0" shape="12960.59,11177.61 12911.27,11185.83 13009.82,11169.41">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n3" type="unregulated" x="17897.90" y="1097.19" incLanes="-e5_0 e4_0 e2_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0" shape="17863.22,1142.48 17954.73,1102.15 17949.41,1085.20 17947.53,1068.32 17947.55,1051.05 17947.90,1032.90 17847.90,1032.90 17846.92,1035.69 17845.70,1036.18 17843.99,1036.06 17823.55,1130.59 17840.30,1134.42 17852.50,1137.68 17860.13,1140.36">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="4183.03" y="68.57" incLanes="-e3_0" intLanes=":n4_0_0" shape="4183.03,68.57 4133.04,68.57 4183.04,68.57">
        <param key="kind" value="terminal:HRBFAC"/>
    </junction>
    <junction id="n5" type="unregulated" x="17897.90" y="274.30" incLanes="-e4_0" intLanes=":n5_0_0" shape="17897.89,274.30 17947.89,274.30 17847.91,274.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n6" type="unregulated" x="19680.83" y="5143.07" incLanes="e9_0 e5_0 -e10_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="19765.53,5121.62 19702.24,5058.42 19699.72,5059.63 19698.68,5059.02 19697.80,5057.59 19606.29,5097.92 19612.67,5112.97 19616.83,5124.13 19618.75,5131.39 19618.45,5134.75 19689.15,5205.46">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="4183.03" y="5005.93" incLanes="-e8_0 e6_0 e7_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="4133.03,5059.93 4233.03,5059.93 4233.03,4951.93 4133.03,4951.93 4132.03,4954.93 4130.78,4955.68 4129.03,4955.93 4129.03,5055.93 4132.03,5056.93 4132.78,5058.18">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="0.00" y="5005.93" incLanes="-e7_0" intLanes=":n8_0_0" shape="0.00,5005.93 -0.00,5055.93 0.00,5005.93">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="4183.03" y="8228.92" incLanes="e8_0 -e16_0" intLanes=":n9_0_0 :n9_1_0" shape="4134.43,8225.92 4231.60,8224.02 4233.03,8224.97 4133.03,8224.97">
        <param key="kind" value="terminal:track"/>
    </junction>

    <connection from="-e0" to="e2" fromLane="0" toLane="0" via=":n0_3_0" dir="s" state="M"/>
    <connection from="-e0" to="e1" fromLane="0" toLane="0" via=":n0_4_0" dir="l" state="M"/>
    <connection from="-e0" to="e0" fromLane="0" toLane="0" via=":n0_5_0" dir="t" state="M"/>
    <connection from="-e1" to="e0" fromLane="0" toLane="0" via=":n0_6_0" dir="r" state="M"/>
    <connection from="-e1" to="e2" fromLane="0" toLane="0" via=":n0_7_0" dir="l" state="M"/>
    <connection from="-e1" to="e1" fromLane="0" toLane="0" via=":n0_8_0" dir="t" state="M"/>
    <connection from="-e10" to="-e5" fromLane="0" toLane="0" via=":n6_6_0" dir="r" state="M"/>
    <connection from="-e10" to="-e9" fromLane="0" toLane="0" via=":n6_7_0" dir="s" state="M"/>
    <connection from="-e10" to="e10" fromLane="0" toLane="0" via=":n6_8_0" dir="t" state="M"/>
    <connection from="-e11" to="-e1" fromLane="0" toLane="0" via=":n2_0_0" dir="l" state="M"/>
    <connection from="-e12" to="-e11" fromLane="0" toLane="0" via=":n12_6_0" dir="r" state="M"/>
    <connection from="-e12" to="e13" fromLane="0" toLane="0" via=":n12_7_0" dir="l" state="M"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" via=":n12_8_0" dir="t" state="M"/>
    <connection from="-e13" to="e12" fromLane="0" toLane="0" via=":n12_0_0" dir="r" state="M"/>
    <connection from="-e13" to="-e11" fromLane="0" toLane="0" via=":n12_1_0" dir="s" state="M"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" via=":n12_2_0" dir="t" state="M"/>
    <connection from="-e14" to="-e10" fromLane="0" toLane="0" via=":n11_6_0" dir="s" state="M"/>
    <connection from="-e14" to="e15" fromLane="0" toLane="0" via=":n11_7_0" dir="l" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" via=":n11_8_0" dir="t" state="M"/>
    <connection from="-e15" to="e14" fromLane="0" toLane="0" via=":n11_0_0" dir="r" state="M"/>
    <connection from="-e15" to="-e10" fromLane="0" toLane="0" via=":n11_1_0" dir="l" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" via=":n11_2_0" dir="t" state="M"/>
    <connection from="-e16" to="-e8" fromLane="0" toLane="0" via=":n9_1_0" dir="s" state="M"/>
    <connection from="-e17" to="-e16" fromLane="0" toLane="0" via=":n17_6_0" dir="s" state="M"/>
    <connection from="-e17" to="e18" fromLane="0" toLane="0" via=":n17_7_0" dir="l" state="M"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" via=":n17_8_0" dir="t" state="M"/>
    <connection from="-e18" to="e17" fromLane="0" toLane="0" via=":n17_0_0" dir="r" state="M"/>
    <connection from="-e18" to="-e16" fromLane="0" toLane="0" via=":n17_1_0" dir="s" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" via=":n17_2_0" dir="t" state="M"/>
    <connection from="-e19" to="-e17" fromLane="0" toLane="0" via=":n18_6_0" dir="r" state="M"/>
    <connection from="-e19" to="e20" fromLane="0" toLane="0" via=":n18_7_0" dir="s" state="M"/>
    <connection from="-e19" to="e19" fromLane="0" toLane="0" via=":n18_8_0" dir="t" state="M"/>
    <connection from="-e2" to="e1" fromLane="0" toLane="0" via=":n0_0_0" dir="r" state="M"/>
    <connection from="-e2" to="e0" fromLane="0" toLane="0" via=":n0_1_0" dir="s" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" via=":n0_2_0" dir="t" state="M"/>
    <connection from="-e20" to="e19" fromLane="0" toLane="0" via=":n18_0_0" dir="s" state="M"/>
    <connection from="-e20" to="-e17" fromLane="0" toLane="0" via=":n18_1_0" dir="l" state="M"/>
    <connection from="-e20" to="e20" fromLane="0" toLane="0" via=":n18_2_0" dir="t" state="M"/>
    <connection from="-e21" to="-e20" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="-e21" to="-e18" fromLane="0" toLane="0" via=":n19_1_0" dir="l" state="M"/>
    <connection from="-e21" to="e21" fromLane="0" toLane="0" via=":n19_2_0" dir="t" state="M"/>
    <connection from="-e22" to="-e21" fromLane="0" toLane="0" via=":n13_0_0" dir="s" state="M"/>
    <connection from="-e22" to="-e12" fromLane="0" toLane="0" via=":n13_1_0" dir="l" state="M"/>
    <connection from="-e22" to="e22" fromLane="0" toLane="0" via=":n13_2_0" dir="t" state="M"/>
    <connection from="-e23" to="-e22" fromLane="0" toLane="0" via=":n14_0_0" dir="s" state="M"/>
    <connection from="-e23" to="-e13" fromLane="0" toLane="0" via=":n14_1_0" dir="l" state="M"/>
    <connection from="-e23" to="e23" fromLane="0" toLane="0" via=":n14_2_0" dir="t" state="M"/>
    <connection from="-e24" to="-e23" fromLane="0" toLane="0" via=":n15_0_0" dir="s" state="M"/>
    <connection from="-e24" to="-e14" fromLane="0" toLane="0" via=":n15_1_0" dir="l" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" via=":n15_2_0" dir="t" state="M"/>
    <connection from="-e25" to="-e19" fromLane="0" toLane="0" via=":n20_6_0" dir="s" state="M"/>
    <connection from="-e25" to="e26" fromLane="0" toLane="0" via=":n20_7_0" dir="l" state="M"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" via=":n20_8_0" dir="t" state="M"/>
    <connection from="-e26" to="e25" fromLane="0" toLane="0" via=":n20_0_0" dir="r" state="M"/>
    <connection from="-e26" to="-e19" fromLane="0" toLane="0" via=":n20_1_0" dir="l" state="M"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" via=":n20_2_0" dir="t" state="M"/>
    <connection from="-e27" to="-e24" fromLane="0" toLane="0" via=":n16_12_0" dir="r" state="M"/>
    <connection from="-e27" to="-e15" fromLane="0" toLane="0" via=":n16_13_0" dir="s" state="M"/>
    <connection from="-e27" to="e28" fromLane="0" toLane="0" via=":n16_14_0" dir="l" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" via=":n16_15_0" dir="t" state="M"/>
    <connection from="-e28" to="e27" fromLane="0" toLane="0" via=":n16_0_0" dir="r" state="M"/>
    <connection from="-e28" to="-e24" fromLane="0" toLane="0" via=":n16_1_0" dir="R" state="M"/>
    <connection from="-e28" to="-e15" fromLane="0" toLane="0" via=":n16_2_0" dir="s" state="M"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" via=":n16_3_0" dir="t" state="M"/>
    <connection from="-e29" to="-e27" fromLane="0" toLane="0" via=":n23_6_0" dir="r" state="M"/>
    <connection from="-e29" to="e30" fromLane="0" toLane="0" via=":n23_7_0" dir="l" state="M"/>
    <connection from="-e29" to="e29" fromLane="0" toLane="0" via=":n23_8_0" dir="t" state="M"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" via=":n4_0_0" dir="t" state="M"/>
    <connection from="-e30" to="e29" fromLane="0" toLane="0" via=":n23_0_0" dir="r" state="M"/>
    <connection from="-e30" to="-e27" fromLane="0" toLane="0" via=":n23_1_0" dir="l" state="M"/>
    <connection from="-e30" to="e30" fromLane="0" toLane="0" via=":n23_2_0" dir="t" state="M"/>
    <connection from="-e31" to="-e26" fromLane="0" toLane="0" via=":n22_0_0" dir="r" state="M"/>
    <connection from="-e31" to="-e29" fromLane="0" toLane="0" via=":n22_1_0" dir="l" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" via=":n22_2_0" dir="t" state="M"/>
    <connection from="-e4" to="e4" fromLane="0" toLane="0" via=":n5_0_0" dir="t" state="M"/>
    <connection from="-e5" to="-e2" fromLane="0" toLane="0" via=":n3_0_0" dir="r" state="M"/>
    <connection from="-e5" to="-e4" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="M"/>
    <connection from="-e5" to="e5" fromLane="0" toLane="0" via=":n3_2_0" dir="t" state="M"/>
    <connection from="-e6" to="-e3" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="-e6" to="-e0" fromLane="0" toLane="0" via=":n1_1_0" dir="l" state="M"/>
    <connection from="-e6" to="e6" fromLane="0" toLane="0" via=":n1_2_0" dir="t" state="M"/>
    <connection from="-e7" to="e7" fromLane="0" toLane="0" via=":n8_0_0" dir="t" state="M"/>
    <connection from="-e8" to="-e7" fromLane="0" toLane="0" via=":n7_0_0" dir="r" state="M"/>
    <connection from="-e8" to="-e6" fromLane="0" toLane="0" via=":n7_1_0" dir="s" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n7_2_0" dir="t" state="M"/>
    <connection from="-e9" to="e9" fromLane="0" toLane="0" via=":n10_0_0" dir="t" state="M"/>
    <connection from="e0" to="e6" fromLane="0" toLane="0" via=":n1_3_0" dir="r" state="M"/>
    <connection from="e0" to="-e3" fromLane="0" toLane="0" via=":n1_4_0" dir="l" state="M"/>
    <connection from="e0" to="-e0" fromLane="0" toLane="0" via=":n1_5_0" dir="t" state="M"/>
    <connection from="e1" to="e11" fromLane="0" toLane="0" via=":n2_1_0" dir="r" state="M"/>
    <connection from="e10" to="e15" fromLane="0" toLane="0" via=":n11_3_0" dir="r" state="M"/>
    <connection from="e10" to="e14" fromLane="0" toLane="0" via=":n11_4_0" dir="s" state="M"/>
    <connection from="e10" to="-e10" fromLane="0" toLane="0" via=":n11_5_0" dir="t" state="M"/>
    <connection from="e11" to="e13" fromLane="0" toLane="0" via=":n12_3_0" dir="s" state="M"/>
    <connection from="e11" to="e12" fromLane="0" toLane="0" via=":n12_4_0" dir="l" state="M"/>
    <connection from="e11" to="-e11" fromLane="0" toLane="0" via=":n12_5_0" dir="t" state="M"/>
    <connection from="e12" to="e22" fromLane="0" toLane="0" via=":n13_3_0" dir="r" state="M"/>
    <connection from="e12" to="-e21" fromLane="0" toLane="0" via=":n13_4_0" dir="l" state="M"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" via=":n13_5_0" dir="t" state="M"/>
    <connection from="e13" to="e23" fromLane="0" toLane="0" via=":n14_3_0" dir="r" state="M"/>
    <connection from="e13" to="-e22" fromLane="0" toLane="0" via=":n14_4_0" dir="l" state="M"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" via=":n14_5_0" dir="t" state="M"/>
    <connection from="e14" to="e24" fromLane="0" toLane="0" via=":n15_3_0" dir="r" state="M"/>
    <connection from="e14" to="-e23" fromLane="0" toLane="0" via=":n15_4_0" dir="l" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" via=":n15_5_0" dir="t" state="M"/>
    <connection from="e15" to="e28" fromLane="0" toLane="0" via=":n16_4_0" dir="R" state="M"/>
    <connection from="e15" to="e27" fromLane="0" toLane="0" via=":n16_5_0" dir="s" state="M"/>
    <connection from="e15" to="-e24" fromLane="0" toLane="0" via=":n16_6_0" dir="l" state="M"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" via=":n16_7_0" dir="t" state="M"/>
    <connection from="e16" to="e18" fromLane="0" toLane="0" via=":n17_3_0" dir="R" state="M"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":n17_4_0" dir="s" state="M"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" via=":n17_5_0" dir="t" state="M"/>
    <connection from="e17" to="e20" fromLane="0" toLane="0" via=":n18_3_0" dir="r" state="M"/>
    <connection from="e17" to="e19" fromLane="0" toLane="0" via=":n18_4_0" dir="l" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n18_5_0" dir="t" state="M"/>
    <connection from="e18" to="e21" fromLane="0" toLane="0" via=":n19_3_0" dir="r" state="M"/>
    <connection from="e18" to="-e20" fromLane="0" toLane="0" via=":n19_4_0" dir="l" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" via=":n19_5_0" dir="t" state="M"/>
    <connection from="e19" to="e26" fromLane="0" toLane="0" via=":n20_3_0" dir="r" state="M"/>
    <connection from="e19" to="e25" fromLane="0" toLane="0" via=":n20_4_0" dir="s" state="M"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" via=":n20_5_0" dir="t" state="M"/>
    <connection from="e2" to="-e4" fromLane="0" toLane="0" via=":n3_6_0" dir="r" state="M"/>
    <connection from="e2" to="e5" fromLane="0" toLane="0" via=":n3_7_0" dir="l" state="M"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" via=":n3_8_0" dir="t" state="M"/>
    <connection from="e20" to="-e18" fromLane="0" toLane="0" via=":n19_6_0" dir="r" state="M"/>
    <connection from="e20" to="e21" fromLane="0" toLane="0" via=":n19_7_0" dir="s" state="M"/>
    <connection from="e20" to="-e20" fromLane="0" toLane="0" via=":n19_8_0" dir="t" state="M"/>
    <connection from="e21" to="-e12" fromLane="0" toLane="0" via=":n13_6_0" dir="r" state="M"/>
    <connection from="e21" to="e22" fromLane="0" toLane="0" via=":n13_7_0" dir="s" state="M"/>
    <connection from="e21" to="-e21" fromLane="0" toLane="0" via=":n13_8_0" dir="t" state="M"/>
    <connection from="e22" to="-e13" fromLane="0" toLane="0" via=":n14_6_0" dir="r" state="M"/>
    <connection from="e22" to="e23" fromLane="0" toLane="0" via=":n14_7_0" dir="s" state="M"/>
    <connection from="e22" to="-e22" fromLane="0" toLane="0" via=":n14_8_0" dir="t" state="M"/>
    <connection from="e23" to="-e14" fromLane="0" toLane="0" via=":n15_6_0" dir="r" state="M"/>
    <connection from="e23" to="e24" fromLane="0" toLane="0" via=":n15_7_0" dir="s" state="M"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" via=":n15_8_0" dir="t" state="M"/>
    <connection from="e24" to="-e15" fromLane="0" toLane="0" via=":n16_8_0" dir="r" state="M"/>
    <connection from="e24" to="e28" fromLane="0" toLane="0" via=":n16_9_0" dir="s" state="M"/>
    <connection from="e24" to="e27" fromLane="0" toLane="0" via=":n16_10_0" dir="l" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" via=":n16_11_0" dir="t" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" via=":n21_0_0" dir="t" state="M"/>
    <connection from="e26" to="-e29" fromLane="0" toLane="0" via=":n22_6_0" dir="s" state="M"/>
    <connection from="e26" to="e31" fromLane="0" toLane="0" via=":n22_7_0" dir="l" state="M"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" via=":n22_8_0" dir="t" state="M"/>
    <connection from="e27" to="e30" fromLane="0" toLane="0" via=":n23_3_0" dir="r" state="M"/>
    <connection from="e27" to="e29" fromLane="0" toLane="0" via=":n23_4_0" dir="l" state="M"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" via=":n23_5_0" dir="t" state="M"/>
    <connection from="e28" to="-e30" fromLane="0" toLane="0" via=":n24_0_0" dir="l" state="M"/>
    <connection from="e29" to="e31" fromLane="0" toLane="0" via=":n22_3_0" dir="r" state="M"/>
    <connection from="e29" to="-e26" fromLane="0" toLane="0" via=":n22_4_0" dir="s" state="M"/>
    <connection from="e29" to="-e29" fromLane="0" toLane="0" via=":n22_5_0" dir="t" state="M"/>
    <connection from="e3" to="-e0" fromLane="0" toLane="0" via=":n1_6_0" dir="r" state="M"/>
    <connection from="e3" to="e6" fromLane="0" toLane="0" via=":n1_7_0" dir="s" state="M"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" via=":n1_8_0" dir="t" state="M"/>
    <connection from="e30" to="-e28" fromLane="0" toLane="0" via=":n24_1_0" dir="r" state="M"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" via=":n25_0_0" dir="t" state="M"/>
    <connection from="e4" to="e5" fromLane="0" toLane="0" via=":n3_3_0" dir="s" state="M"/>
    <connection from="e4" to="-e2" fromLane="0" toLane="0" via=":n3_4_0" dir="l" state="M"/>
    <connection from="e4" to="-e4" fromLane="0" toLane="0" via=":n3_5_0" dir="t" state="M"/>
    <connection from="e5" to="-e9" fromLane="0" toLane="0" via=":n6_3_0" dir="r" state="M"/>
    <connection from="e5" to="e10" fromLane="0" toLane="0" via=":n6_4_0" dir="l" state="M"/>
    <connection from="e5" to="-e5" fromLane="0" toLane="0" via=":n6_5_0" dir="t" state="M"/>
    <connection from="e6" to="e8" fromLane="0" toLane="0" via=":n7_3_0" dir="s" state="M"/>
    <connection from="e6" to="-e7" fromLane="0" toLane="0" via=":n7_4_0" dir="l" state="M"/>
    <connection from="e6" to="-e6" fromLane="0" toLane="0" via=":n7_5_0" dir="t" state="M"/>
    <connection from="e7" to="-e6" fromLane="0" toLane="0" via=":n7_6_0" dir="r" state="M"/>
    <connection from="e7" to="e8" fromLane="0" toLane="0" via=":n7_7_0" dir="l" state="M"/>
    <connection from="e7" to="-e7" fromLane="0" toLane="0" via=":n7_8_0" dir="t" state="M"/>
    <connection from="e8" to="e16" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="e9" to="-e5" fromLane="0" toLane="0" via=":n6_1_0" dir="l" state="M"/>
    <connection from="e9" to="-e9" fromLane="0" toLane="0" via=":n6_2_0" dir="t" state="M"/>

    <connection from=":n0_0" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1" to="e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2" to="e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_3" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_4" to="e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_5" to="e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_6" to="e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_7" to="e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_8" to="e1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_0" to="-e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="-e0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2" to="e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_3" to="e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4" to="-e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_5" to="-e0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6" to="-e0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_7" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_8" to="-e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n10_0" to="e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_0" to="e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_1" to="-e10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_2" to="e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_3" to="e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_4" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_5" to="-e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n11_6" to="-e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_7" to="e15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n11_8" to="e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_0" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_1" to="-e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_2" to="e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_3" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_4" to="e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_5" to="-e11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n12_6" to="-e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_7" to="e13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_8" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_0" to="-e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_1" to="-e12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_2" to="e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_3" to="e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_4" to="-e21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n13_5" to="-e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_6" to="-e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_7" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_8" to="-e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_0" to="-e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_1" to="-e13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_2" to="e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_3" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_4" to="-e22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n14_5" to="-e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_6" to="-e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_7" to="e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_8" to="-e22" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_0" to="-e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_1" to="-e14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_2" to="e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_3" to="e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_4" to="-e23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_5" to="-e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_6" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_7" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_8" to="-e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_0" to="e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n16_1" to="-e24" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n16_2" to="-e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_3" to="e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_4" to="e28" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n16_5" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_6" to="-e24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_7" to="-e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_8" to="-e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n16_9" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_10" to="e27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_11" to="-e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n16_12" to="-e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n16_13" to="-e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_14" to="e28" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n16_15" to="e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_0" to="e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n17_1" to="-e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_2" to="e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_3" to="e18" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n17_4" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_5" to="-e16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_6" to="-e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_7" to="e18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n17_8" to="e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_0" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_1" to="-e17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n18_2" to="e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_3" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n18_4" to="e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n18_5" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_6" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n18_7" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_8" to="e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_0" to="-e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_1" to="-e18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n19_2" to="e21" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_3" to="e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n19_4" to="-e20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n19_5" to="-e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_6" to="-e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n19_7" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_8" to="-e20" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_0" to="-e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1" to="e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_0" to="e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_1" to="-e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n20_2" to="e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n20_3" to="e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_4" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_5" to="-e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n20_6" to="-e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_7" to="e26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n20_8" to="e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_0" to="-e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_0" to="-e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_1" to="-e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n22_2" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_3" to="e31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_4" to="-e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_5" to="-e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_6" to="-e29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_7" to="e31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n22_8" to="-e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_0" to="e29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_1" to="-e27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_2" to="e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_3" to="e30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_4" to="e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_5" to="-e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_6" to="-e27" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_7" to="e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_8" to="e29" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_0" to="-e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n24_1" to="-e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_0" to="-e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0" to="-e2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1" to="-e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2" to="e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_3" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4" to="-e2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5" to="-e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_6" to="-e4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_7" to="e5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_8" to="-e2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0" to="e3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_0" to="e4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_1" to="-e5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_2" to="-e9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_3" to="-e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_4" to="e10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_5" to="-e5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n6_6" to="-e5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n6_7" to="-e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_8" to="e10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_0" to="-e7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_1" to="-e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_2" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_3" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_4" to="-e7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_5" to="-e6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n7_6" to="-e6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n7_7" to="e8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n7_8" to="-e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_1" to="-e8" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
