<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 16:02:01 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="-500094.02,-5706164.69" convBoundary="0.00,0.00,19834.74,11198.28" origBoundary="3.001358,51.506466,3.287429,51.607092" projParameter="+proj=utm +zone=31 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="130.65" width="48.36" shape="12930.10,70.09 12835.17,159.85"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" allow="ship" speed="8.00" length="230.75" width="48.36" shape="12930.10,70.09 12892.69,70.63 12814.79,72.94 12736.89,75.64 12699.48,77.36"/>
    </edge>
    <edge id=":n0_2" function="internal">
        <lane id=":n0_2_0" index="0" allow="ship" speed="8.00" length="105.94" width="48.36" shape="12930.10,70.09 12907.34,46.62 12902.31,26.97 12915.01,11.16 12945.43,-0.81"/>
    </edge>
    <edge id=":n0_3" function="internal">
        <lane id=":n0_3_0" index="0" allow="ship" speed="8.00" length="261.26" width="48.36" shape="12684.28,6.43 12726.46,4.71 12814.86,2.02 12903.25,-0.27 12945.43,-0.81"/>
    </edge>
    <edge id=":n0_4" function="internal">
        <lane id=":n0_4_0" index="0" allow="ship" speed="8.00" length="215.19" width="48.36" shape="12684.28,6.43 12835.17,159.85"/>
    </edge>
    <edge id=":n0_5" function="internal">
        <lane id=":n0_5_0" index="0" allow="ship" speed="8.00" length="105.94" width="48.36" shape="12684.28,6.43 12714.68,18.47 12727.34,34.30 12722.28,53.93 12699.48,77.36"/>
    </edge>
    <edge id=":n0_6" function="internal">
        <lane id=":n0_6_0" index="0" allow="ship" speed="8.00" length="121.55" width="48.36" shape="12764.50,143.48 12767.76,107.76 12758.00,84.83 12735.24,74.70 12699.48,77.36"/>
    </edge>
    <edge id=":n0_7" function="internal">
        <lane id=":n0_7_0" index="0" allow="ship" speed="8.00" length="231.42" width="48.36" shape="12764.50,143.48 12945.43,-0.81"/>
    </edge>
    <edge id=":n0_8" function="internal">
        <lane id=":n0_8_0" index="0" allow="ship" speed="8.00" length="105.94" width="48.36" shape="12764.50,143.48 12788.31,121.07 12808.02,116.33 12823.64,129.26 12835.17,159.85"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="723.65" width="50.00" shape="4154.37,2211.76 4154.37,1488.11"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="610.71" width="48.36" shape="4154.37,2211.76 4552.78,1748.90"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4154.37,2211.76 4173.12,2183.63 4191.87,2174.26 4210.62,2183.63 4229.37,2211.76"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="517.94" width="50.00" shape="4567.98,1819.83 4229.37,2211.76"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="530.19" width="50.00" shape="4567.98,1819.83 4154.37,1488.11"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="105.94" width="48.36" shape="4567.98,1819.83 4537.58,1807.80 4524.91,1791.96 4529.98,1772.33 4552.78,1748.90"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="415.45" width="48.36" shape="4229.37,1488.11 4552.78,1748.90"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="723.65" width="50.00" shape="4229.37,1488.11 4229.37,2211.76"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4229.37,1488.11 4210.62,1516.24 4191.87,1525.61 4173.12,1516.24 4154.37,1488.11"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="98.16" width="44.81" shape="19803.06,4993.98 19832.76,4988.04 19850.58,4993.98 19856.52,5011.81 19850.58,5041.51"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="189.29" width="50.00" shape="18760.70,6605.49 18576.69,6561.10"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" allow="ship" speed="8.00" length="851.05" width="50.00" shape="18760.70,6605.49 18797.93,6476.36 18880.09,6196.90 18962.91,5917.71 19002.13,5789.41"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18760.70,6605.49 18779.45,6577.36 18798.20,6567.99 18816.95,6577.36 18835.70,6605.49"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" allow="ship" speed="8.00" length="793.98" width="50.00" shape="19055.16,5842.44 19019.38,5962.46 18944.11,6223.41 18869.50,6484.65 18835.70,6605.49"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" allow="ship" speed="8.00" length="863.37" width="50.00" shape="19055.16,5842.44 18979.23,5955.60 18815.45,6201.43 18651.92,6447.43 18576.69,6561.10"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="19055.16,5842.44 19022.01,5849.07 19002.13,5842.44 18995.50,5822.55 19002.13,5789.41"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" allow="ship" speed="8.00" length="886.66" width="50.00" shape="18509.94,6526.91 18587.31,6410.30 18755.56,6157.82 18924.05,5905.51 19002.13,5789.41"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" allow="ship" speed="8.00" length="335.11" width="50.00" shape="18509.94,6526.91 18835.70,6605.49"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18509.94,6526.91 18539.45,6510.43 18560.41,6510.63 18572.82,6527.52 18576.69,6561.10"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="80.78" width="50.00" shape="11605.53,5658.09 11618.69,5673.98 11627.96,5691.43 11633.32,5710.45 11634.80,5731.02"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="20.19" width="50.00" shape="11559.82,5729.36 11559.45,5724.21 11558.11,5719.46 11555.79,5715.10 11552.50,5711.12"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="455.27" width="50.00" shape="11574.07,8463.85 11892.40,8789.34"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11574.07,8463.85 11554.70,8491.56 11535.74,8500.51 11517.21,8490.72 11499.09,8462.19"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="465.90" width="50.00" shape="11167.37,8789.34 11499.09,8462.19"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="725.03" width="50.00" shape="11167.37,8789.34 11892.40,8789.34"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="571.84" width="50.00" shape="12665.55,8448.77 13120.91,8794.67"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12665.55,8448.77 12658.78,8481.89 12644.95,8497.64 12624.05,8496.03 12596.08,8477.04"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="376.37" width="50.00" shape="12386.01,8789.34 12596.08,8477.04"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="734.92" width="50.00" shape="12386.01,8789.34 13120.91,8794.67"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="1013.89" width="50.00" shape="17778.44,9250.25 17628.67,8247.48"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17778.44,9250.25 17768.55,9217.92 17773.17,9197.48 17792.30,9188.90 17825.94,9192.20"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="919.83" width="50.00" shape="17695.42,8281.67 17825.94,9192.20"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17695.42,8281.67 17665.91,8298.16 17644.95,8297.96 17632.54,8281.06 17628.67,8247.48"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="1105.25" width="50.00" shape="16700.86,8848.10 17628.67,8247.48"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="1176.53" width="50.00" shape="16700.86,8848.10 16878.22,8901.45 17263.82,9018.99 17649.21,9137.11 17825.94,9192.20"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="136.34" width="50.00" shape="18921.83,10570.85 18788.01,10544.73"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="731.40" width="50.00" shape="18921.83,10570.85 18861.05,10472.43 18728.88,10260.17 18596.40,10048.12 18534.67,9950.33"/>
    </edge>
    <edge id=":n16_2" function="internal">
        <lane id=":n16_2_0" index="0" allow="ship" speed="8.00" length="762.44" width="50.00" shape="18921.83,10570.85 18895.87,10453.15 18840.57,10198.38 18785.62,9943.53 18760.70,9825.63"/>
    </edge>
    <edge id=":n16_3" function="internal">
        <lane id=":n16_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18921.83,10570.85 18928.79,10537.77 18942.72,10522.10 18963.61,10523.84 18991.46,10542.99"/>
    </edge>
    <edge id=":n16_4" function="internal">
        <lane id=":n16_4_0" index="0" allow="ship" speed="8.00" length="734.08" width="50.00" shape="18835.70,9825.63 18859.78,9939.18 18912.89,10184.45 18966.34,10429.65 18991.46,10542.99"/>
    </edge>
    <edge id=":n16_5" function="internal">
        <lane id=":n16_5_0" index="0" allow="ship" speed="8.00" length="720.67" width="50.00" shape="18835.70,9825.63 18828.34,9939.40 18812.09,10185.19 18795.72,10430.98 18788.01,10544.73"/>
    </edge>
    <edge id=":n16_6" function="internal">
        <lane id=":n16_6_0" index="0" allow="ship" speed="8.00" length="325.83" width="50.00" shape="18835.70,9825.63 18534.67,9950.33"/>
    </edge>
    <edge id=":n16_7" function="internal">
        <lane id=":n16_7_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18835.70,9825.63 18816.95,9853.76 18798.20,9863.13 18779.45,9853.76 18760.70,9825.63"/>
    </edge>
    <edge id=":n16_8" function="internal">
        <lane id=":n16_8_0" index="0" allow="ship" speed="8.00" length="187.25" width="50.00" shape="18587.71,9897.29 18760.70,9825.63"/>
    </edge>
    <edge id=":n16_9" function="internal">
        <lane id=":n16_9_0" index="0" allow="ship" speed="8.00" length="761.55" width="50.00" shape="18587.71,9897.29 18652.02,9999.02 18790.21,10219.73 18928.09,10440.64 18991.46,10542.99"/>
    </edge>
    <edge id=":n16_10" function="internal">
        <lane id=":n16_10_0" index="0" allow="ship" speed="8.00" length="677.71" width="50.00" shape="18587.71,9897.29 18788.01,10544.73"/>
    </edge>
    <edge id=":n16_11" function="internal">
        <lane id=":n16_11_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18587.71,9897.29 18594.34,9930.44 18587.71,9950.33 18567.82,9956.95 18534.67,9950.33"/>
    </edge>
    <edge id=":n16_12" function="internal">
        <lane id=":n16_12_0" index="0" allow="ship" speed="8.00" length="611.84" width="50.00" shape="18713.59,10535.42 18534.67,9950.33"/>
    </edge>
    <edge id=":n16_13" function="internal">
        <lane id=":n16_13_0" index="0" allow="ship" speed="8.00" length="711.35" width="50.00" shape="18713.59,10535.42 18721.21,10423.13 18737.38,10180.54 18753.43,9937.95 18760.70,9825.63"/>
    </edge>
    <edge id=":n16_14" function="internal">
        <lane id=":n16_14_0" index="0" allow="ship" speed="8.00" length="277.98" width="50.00" shape="18713.59,10535.42 18991.46,10542.99"/>
    </edge>
    <edge id=":n16_15" function="internal">
        <lane id=":n16_15_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18713.59,10535.42 18735.68,10509.84 18755.45,10502.86 18772.89,10514.49 18788.01,10544.73"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="60.66" width="50.00" shape="4222.20,8551.97 4161.54,8551.97"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="282.57" width="50.00" shape="4222.20,8551.97 4211.02,8507.78 4187.77,8414.89 4164.78,8321.96 4154.37,8277.66"/>
    </edge>
    <edge id=":n17_2" function="internal">
        <lane id=":n17_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4222.20,8551.97 4232.50,8519.78 4247.96,8505.61 4268.56,8509.47 4294.32,8531.37"/>
    </edge>
    <edge id=":n17_3" function="internal">
        <lane id=":n17_3_0" index="0" allow="ship" speed="8.00" length="261.89" width="50.00" shape="4229.37,8277.66 4239.33,8318.74 4261.33,8404.59 4283.59,8490.40 4294.32,8531.37"/>
    </edge>
    <edge id=":n17_4" function="internal">
        <lane id=":n17_4_0" index="0" allow="ship" speed="8.00" length="282.57" width="50.00" shape="4229.37,8277.66 4218.97,8321.96 4195.97,8414.89 4172.72,8507.78 4161.54,8551.97"/>
    </edge>
    <edge id=":n17_5" function="internal">
        <lane id=":n17_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4229.37,8277.66 4210.62,8305.79 4191.87,8315.16 4173.12,8305.79 4154.37,8277.66"/>
    </edge>
    <edge id=":n17_6" function="internal">
        <lane id=":n17_6_0" index="0" allow="ship" speed="8.00" length="261.89" width="50.00" shape="4089.43,8531.37 4100.16,8490.40 4122.42,8404.59 4144.42,8318.74 4154.37,8277.66"/>
    </edge>
    <edge id=":n17_7" function="internal">
        <lane id=":n17_7_0" index="0" allow="ship" speed="8.00" length="204.89" width="50.00" shape="4089.43,8531.37 4294.32,8531.37"/>
    </edge>
    <edge id=":n17_8" function="internal">
        <lane id=":n17_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4089.43,8531.37 4115.18,8509.47 4135.79,8505.61 4151.24,8519.78 4161.54,8551.97"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="135.70" width="50.00" shape="4127.94,8669.58 4191.77,8789.34"/>
    </edge>
    <edge id=":n18_1" function="internal">
        <lane id=":n18_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4127.94,8669.58 4102.18,8691.48 4081.58,8695.34 4066.13,8681.17 4055.83,8648.98"/>
    </edge>
    <edge id=":n18_2" function="internal">
        <lane id=":n18_2_0" index="0" allow="ship" speed="8.00" length="232.12" width="50.00" shape="3911.02,8830.39 4055.83,8648.98"/>
    </edge>
    <edge id=":n18_3" function="internal">
        <lane id=":n18_3_0" index="0" allow="ship" speed="8.00" length="283.74" width="50.00" shape="3911.02,8830.39 3956.21,8823.40 4051.32,8809.35 4146.47,8795.56 4191.77,8789.34"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="205.69" width="50.00" shape="4327.92,8648.98 4478.28,8789.34"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4327.92,8648.98 4317.62,8681.17 4302.17,8695.34 4281.56,8691.48 4255.81,8669.58"/>
    </edge>
    <edge id=":n19_2" function="internal">
        <lane id=":n19_2_0" index="0" allow="ship" speed="8.00" length="135.70" width="50.00" shape="4191.97,8789.34 4255.81,8669.58"/>
    </edge>
    <edge id=":n19_3" function="internal">
        <lane id=":n19_3_0" index="0" allow="ship" speed="8.00" length="286.31" width="50.00" shape="4191.97,8789.34 4478.28,8789.34"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="158.98" width="48.36" shape="11548.46,5707.09 11523.77,5675.66 11509.03,5640.70 11504.24,5602.23 11509.40,5560.24"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="84.07" width="50.00" shape="11580.07,5576.61 11577.46,5598.50 11580.16,5618.71 11588.17,5637.23 11601.49,5654.05"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="406.44" width="50.00" shape="1610.06,9979.12 1203.62,9979.12"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="433.67" width="50.00" shape="1610.06,9979.12 1583.64,9546.25"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" allow="ship" speed="8.00" length="576.03" width="50.00" shape="1150.59,9926.08 1583.64,9546.25"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="1150.59,9926.08 1183.73,9919.45 1203.62,9926.08 1210.25,9945.97 1203.62,9979.12"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="35.36,11147.38 2.21,11154.01 -17.68,11147.38 -24.31,11127.49 -17.68,11094.35"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="8.00" length="266.90" width="50.00" shape="12892.42,10955.75 12703.67,10767.04"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12892.42,10955.75 12906.29,10924.92 12923.25,10912.59 12943.28,10918.76 12966.40,10943.42"/>
    </edge>
    <edge id=":n22_2" function="internal">
        <lane id=":n22_2_0" index="0" allow="ship" speed="8.00" length="218.90" width="50.00" shape="13106.91,10775.57 12966.40,10943.42"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" allow="ship" speed="8.00" length="403.32" width="50.00" shape="13106.91,10775.57 12703.67,10767.04"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="411.93" width="50.00" shape="18855.05,10887.87 18482.40,10712.33"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="379.60" width="50.00" shape="18855.05,10887.87 18713.56,10535.62"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18855.05,10887.87 18848.42,10854.72 18855.05,10834.84 18874.94,10828.21 18908.08,10834.84"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="313.80" width="50.00" shape="18787.98,10544.92 18908.08,10834.84"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="348.43" width="50.00" shape="18787.98,10544.92 18482.40,10712.33"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="18787.98,10544.92 18765.89,10570.51 18746.12,10577.48 18728.68,10565.86 18713.56,10535.62"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="195.92" width="50.00" shape="19131.38,10892.79 18967.82,11000.64"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="48.98" width="50.00" shape="19020.86,10947.61 19061.75,10920.65"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13006.38,11183.27 12992.51,11214.10 12975.55,11226.43 12955.52,11220.26 12932.40,11195.60"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="ship" speed="8.00" length="77.37" width="50.00" shape="11698.56,6271.72 11622.47,6285.74"/>
    </edge>
    <edge id=":n26_1" function="internal">
        <lane id=":n26_1_0" index="0" allow="ship" speed="8.00" length="463.99" width="50.00" shape="11698.56,6271.72 11675.72,6201.40 11627.33,6050.84 11579.30,5900.20 11557.59,5829.67"/>
    </edge>
    <edge id=":n26_2" function="internal">
        <lane id=":n26_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11698.56,6271.72 11705.33,6238.61 11719.16,6222.85 11740.06,6224.47 11768.03,6243.45"/>
    </edge>
    <edge id=":n26_3" function="internal">
        <lane id=":n26_3_0" index="0" allow="ship" speed="8.00" length="433.81" width="50.00" shape="11632.57,5831.34 11653.42,5897.19 11699.55,6037.53 11746.05,6177.81 11768.03,6243.45"/>
    </edge>
    <edge id=":n26_4" function="internal">
        <lane id=":n26_4_0" index="0" allow="ship" speed="8.00" length="454.51" width="50.00" shape="11632.57,5831.34 11622.47,6285.74"/>
    </edge>
    <edge id=":n26_5" function="internal">
        <lane id=":n26_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11632.57,5831.34 11613.20,5859.04 11594.24,5868.00 11575.71,5858.21 11557.59,5829.67"/>
    </edge>
    <edge id=":n26_6" function="internal">
        <lane id=":n26_6_0" index="0" allow="ship" speed="8.00" length="454.51" width="50.00" shape="11547.49,6284.07 11557.59,5829.67"/>
    </edge>
    <edge id=":n26_7" function="internal">
        <lane id=":n26_7_0" index="0" allow="ship" speed="8.00" length="224.25" width="50.00" shape="11547.49,6284.07 11768.03,6243.45"/>
    </edge>
    <edge id=":n26_8" function="internal">
        <lane id=":n26_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11547.49,6284.07 11566.86,6256.37 11585.81,6247.42 11604.35,6257.20 11622.47,6285.74"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="550.39" width="48.36" shape="17994.86,1401.98 17555.69,1070.22"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="654.79" width="50.00" shape="17994.86,1401.98 17974.38,1300.34 17931.29,1080.82 17888.58,861.23 17869.24,759.35"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17994.86,1401.98 18000.68,1368.68 18014.06,1352.54 18034.99,1353.56 18063.49,1371.73"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="623.89" width="50.00" shape="17944.24,759.35 17962.59,856.50 18003.11,1065.70 18044.01,1274.82 18063.49,1371.73"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" allow="ship" speed="8.00" length="497.60" width="48.36" shape="17944.24,759.35 17555.69,1070.22"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17944.24,759.35 17925.49,787.48 17906.74,796.85 17887.99,787.48 17869.24,759.35"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" allow="ship" speed="8.00" length="382.77" width="50.00" shape="17571.02,999.32 17869.24,759.35"/>
    </edge>
    <edge id=":n3_7" function="internal">
        <lane id=":n3_7_0" index="0" allow="ship" speed="8.00" length="617.43" width="50.00" shape="17571.02,999.32 18063.49,1371.73"/>
    </edge>
    <edge id=":n3_8" function="internal">
        <lane id=":n3_8_0" index="0" allow="ship" speed="8.00" length="105.94" width="48.36" shape="17571.02,999.32 17593.78,1022.79 17598.81,1042.43 17586.11,1058.24 17555.69,1070.22"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4154.37,80.40 4173.12,52.27 4191.87,42.90 4210.62,52.27 4229.37,80.40"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17869.24,286.12 17887.99,257.99 17906.74,248.62 17925.49,257.99 17944.24,286.12"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="261.00" width="50.00" shape="19821.97,5070.13 19640.19,5257.41"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="229.64" width="50.00" shape="19821.97,5070.13 19595.25,5033.63"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="98.16" width="44.81" shape="19821.97,5070.13 19792.26,5076.07 19774.44,5070.13 19768.50,5052.30 19774.44,5022.60"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="112.22" width="44.81" shape="19663.88,5003.38 19774.44,5022.60"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="255.14" width="50.00" shape="19663.88,5003.38 19640.19,5257.41"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="19663.88,5003.38 19658.06,5036.68 19644.69,5052.82 19623.75,5051.80 19595.25,5033.63"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="170.95" width="50.00" shape="19587.15,5204.38 19595.25,5033.63"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="261.00" width="44.81" shape="19587.15,5204.38 19774.44,5022.60"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="19587.15,5204.38 19620.30,5197.75 19640.19,5204.38 19646.82,5224.27 19640.19,5257.41"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="459.62" width="50.00" shape="4154.37,5380.25 3829.37,5055.25"/>
    </edge>
    <edge id=":n7_1" function="internal">
        <lane id=":n7_1_0" index="0" allow="ship" speed="8.00" length="725.00" width="50.00" shape="4154.37,5380.25 4154.37,4655.25"/>
    </edge>
    <edge id=":n7_2" function="internal">
        <lane id=":n7_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4154.37,5380.25 4173.12,5352.12 4191.87,5342.75 4210.62,5352.12 4229.37,5380.25"/>
    </edge>
    <edge id=":n7_3" function="internal">
        <lane id=":n7_3_0" index="0" allow="ship" speed="8.00" length="725.00" width="50.00" shape="4229.37,4655.25 4229.37,5380.25"/>
    </edge>
    <edge id=":n7_4" function="internal">
        <lane id=":n7_4_0" index="0" allow="ship" speed="8.00" length="565.69" width="50.00" shape="4229.37,4655.25 3829.37,5055.25"/>
    </edge>
    <edge id=":n7_5" function="internal">
        <lane id=":n7_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4229.37,4655.25 4210.62,4683.37 4191.87,4692.75 4173.12,4683.37 4154.37,4655.25"/>
    </edge>
    <edge id=":n7_6" function="internal">
        <lane id=":n7_6_0" index="0" allow="ship" speed="8.00" length="459.62" width="50.00" shape="3829.37,4980.25 4154.37,4655.25"/>
    </edge>
    <edge id=":n7_7" function="internal">
        <lane id=":n7_7_0" index="0" allow="ship" speed="8.00" length="565.69" width="50.00" shape="3829.37,4980.25 4229.37,5380.25"/>
    </edge>
    <edge id=":n7_8" function="internal">
        <lane id=":n7_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="3829.37,4980.25 3857.50,4999.00 3866.87,5017.75 3857.50,5036.50 3829.37,5055.25"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="8.84,5055.25 -19.29,5036.50 -28.66,5017.75 -19.29,4999.00 8.84,4980.25"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="0.10" width="50.00" shape="4154.37,8240.74 4154.37,8240.74"/>
    </edge>
    <edge id=":n9_1" function="internal">
        <lane id=":n9_1_0" index="0" allow="ship" speed="8.00" length="0.10" width="50.00" shape="4229.37,8240.74 4229.37,8240.74"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" shape="4189.34,1851.51 12829.70,0.00">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="8316.10" width="48.36" shape="4552.78,1748.90 12684.28,6.43"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e1" from="n2" to="n0" priority="1" shape="11517.55,5632.19 12820.46,9.09">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="5560.27" width="48.36" shape="11509.40,5560.24 12764.50,143.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e10" from="n11" to="n6" priority="1" shape="18789.37,6037.52 19680.83,5146.06">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="827.36" width="50.00" shape="19002.13,5789.41 19587.15,5204.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="-e11" from="n12" to="n2" priority="1" shape="11589.06,5712.33 11520.49,5643.76">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="5.71" width="50.00" shape="11552.50,5711.12 11548.46,5707.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="317.3"/>
    </edge>
    <edge id="-e12" from="n13" to="n26" priority="1" shape="11516.83,8789.06 11580.74,5913.16">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="2178.65" width="50.00" shape="11499.09,8462.19 11547.49,6284.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="-e13" from="n14" to="n26" priority="1" shape="12752.09,8794.05 11581.66,5918.15">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="2380.96" width="50.00" shape="12596.08,8477.04 11698.56,6271.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="-e14" from="n15" to="n11" priority="1" shape="17347.02,8852.21 18787.08,6040.66">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="1933.13" width="50.00" shape="17628.67,8247.48 18509.94,6526.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="-e15" from="n16" to="n11" priority="1" shape="18785.70,10160.82 18785.70,6046.36">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="3220.15" width="50.00" shape="18760.70,9825.63 18760.70,6605.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1798.2"/>
    </edge>
    <edge id="-e16" from="n17" to="n9" priority="1" shape="4179.37,8309.32 4179.37,8240.74">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="36.92" width="50.00" shape="4154.37,8277.66 4154.37,8240.74"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2522.8"/>
    </edge>
    <edge id="-e17" from="n18" to="n17" priority="1" shape="4042.71,8785.90 4179.85,8305.88">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="122.32" width="50.00" shape="4055.83,8648.98 4089.43,8531.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="-e18" from="n19" to="n17" priority="1" shape="4317.00,8792.77 4179.85,8312.75">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="122.32" width="50.00" shape="4255.81,8669.58 4222.20,8551.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="-e19" from="n20" to="n18" priority="1" spreadType="center" shape="1380.33,9749.38 1581.33,9548.37 1606.22,9525.50 1632.94,9504.82 1661.32,9486.47 1691.15,9470.57 1722.21,9457.25 1754.29,9446.60 4054.72,8789.34">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="2442.68" width="50.00" shape="1583.64,9546.25 1606.22,9525.50 1632.94,9504.82 1661.32,9486.47 1691.15,9470.57 1722.21,9457.25 1754.29,9446.60 3911.02,8830.39"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="312.9"/>
    </edge>
    <edge id="-e2" from="n3" to="n0" priority="1" shape="17904.18,1120.83 12829.68,23.64">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="4732.48" width="48.36" shape="17555.69,1070.22 12930.10,70.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="-e24" from="n16" to="n15" priority="1" shape="18789.37,10169.66 18117.84,9498.14 18103.74,9484.72 18088.98,9472.02 17350.23,8867.58">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="1031.71" width="50.00" shape="18534.67,9950.33 18100.38,9516.03 18086.96,9503.26 18072.91,9491.17 17778.44,9250.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="460.1"/>
    </edge>
    <edge id="-e25" from="n21" to="n20" priority="1" shape="0.00,11112.02 1371.49,9740.54">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="1652.17" width="50.00" shape="-17.68,11094.35 1150.59,9926.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="-e26" from="n22" to="n20" priority="1" spreadType="center" shape="12900.81,10777.99 1868.07,10165.06 1851.93,10163.51 1835.96,10160.65 1820.29,10156.51 1805.00,10151.11 1790.19,10144.49 1775.97,10136.69 1762.43,10127.77 1749.66,10117.78 1737.74,10106.79 1380.33,9749.38">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="11178.81" width="50.00" shape="12703.67,10767.04 1868.07,10165.06 1851.93,10163.51 1835.96,10160.65 1820.29,10156.51 1805.00,10151.11 1790.19,10144.49 1775.97,10136.69 1762.43,10127.77 1749.66,10117.78 1737.74,10106.79 1610.06,9979.12"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="401.1"/>
    </edge>
    <edge id="-e27" from="n23" to="n16" priority="1" shape="18717.23,10707.87 18785.80,10159.27">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="18713.56,10535.62 18713.59,10535.42"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1187.5"/>
    </edge>
    <edge id="-e28" from="n24" to="n16" priority="1" shape="19198.04,11194.08 18786.60,10165.47">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="376.75" width="50.00" shape="19061.75,10920.65 18921.83,10570.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="-e3" from="n1" to="n4" priority="1" shape="4179.37,1863.33 4179.37,80.40">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="1407.72" width="50.00" shape="4154.37,1488.11 4154.37,80.40"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="559.9"/>
    </edge>
    <edge id="-e30" from="n24" to="n23" priority="1" shape="19200.81,11198.28 18720.79,10718.26">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="159.49" width="50.00" shape="18967.82,11000.64 18855.05,10887.87"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="-e31" from="n25" to="n22" priority="1" shape="12957.06,11191.49 12888.48,10780.05">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="243.16" width="50.00" shape="12932.40,11195.60 12892.42,10955.75"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="204.7"/>
    </edge>
    <edge id="-e32" from="n26" to="n12" priority="1" shape="11580.74,5913.16 11585.40,5703.21">
        <lane id="-e32_0" index="0" allow="ship" speed="8.00" length="100.34" width="50.00" shape="11557.59,5829.67 11559.82,5729.36"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="-e4" from="n3" to="n5" priority="1" shape="17894.24,1109.01 17894.24,286.12">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="473.23" width="50.00" shape="17869.24,759.35 17869.24,286.12"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="207.5"/>
    </edge>
    <edge id="-e5" from="n6" to="n3" priority="1" shape="19678.23,5159.94 17895.30,1114.05">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="3968.64" width="50.00" shape="19595.25,5033.63 17994.86,1401.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="-e6" from="n7" to="n1" priority="1" shape="4179.37,5017.75 4179.37,1863.33">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="2443.49" width="50.00" shape="4154.37,4655.25 4154.37,2211.76"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2479.8"/>
    </edge>
    <edge id="-e7" from="n7" to="n8" priority="1" shape="4191.87,5030.25 8.84,5030.25">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="3820.53" width="50.00" shape="3829.37,5055.25 8.84,5055.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="-e8" from="n9" to="n7" priority="1" shape="4179.37,8240.74 4179.37,5017.75">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="2860.49" width="50.00" shape="4154.37,8240.74 4154.37,5380.25"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2659.9"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" shape="19681.75,5146.98 19818.90,5009.83">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="40.47" width="44.81" shape="19774.44,5022.60 19803.06,4993.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="179.2"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" shape="12834.77,23.64 4194.41,1875.15">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="8316.10" width="48.36" shape="12699.48,77.36 4567.98,1819.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e1" from="n0" to="n2" priority="1" shape="12844.02,14.55 11541.10,5637.65">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="5560.27" width="48.36" shape="12835.17,159.85 11580.07,5576.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e10" from="n6" to="n11" priority="1" shape="19698.51,5163.74 18807.04,6055.20">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="827.36" width="50.00" shape="19640.19,5257.41 19055.16,5842.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="e11" from="n2" to="n12" priority="1" shape="11538.16,5626.08 11606.74,5694.65">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="5.71" width="50.00" shape="11601.49,5654.05 11605.53,5658.09"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="317.3"/>
    </edge>
    <edge id="e12" from="n26" to="n13" priority="1" shape="11605.73,5913.72 11541.82,8789.61">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="2178.65" width="50.00" shape="11622.47,6285.74 11574.07,8463.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="e13" from="n26" to="n14" priority="1" shape="11604.81,5908.73 12775.24,8784.62">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="2380.96" width="50.00" shape="11768.03,6243.45 12665.55,8448.77"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="e14" from="n11" to="n15" priority="1" shape="18809.33,6052.06 17369.27,8863.61">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="1933.13" width="50.00" shape="18576.69,6561.10 17695.42,8281.67"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="e15" from="n11" to="n16" priority="1" shape="18810.70,6046.36 18810.70,10160.82">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="3220.15" width="50.00" shape="18835.70,6605.49 18835.70,9825.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1798.2"/>
    </edge>
    <edge id="e16" from="n9" to="n17" priority="1" shape="4204.37,8240.74 4204.37,8309.32">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="36.92" width="50.00" shape="4229.37,8240.74 4229.37,8277.66"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2522.8"/>
    </edge>
    <edge id="e17" from="n17" to="n18" priority="1" shape="4203.89,8312.75 4066.74,8792.77">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="122.32" width="50.00" shape="4161.54,8551.97 4127.94,8669.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="e18" from="n17" to="n19" priority="1" shape="4203.89,8305.88 4341.04,8785.90">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="122.32" width="50.00" shape="4294.32,8531.37 4327.92,8648.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="e2" from="n0" to="n3" priority="1" shape="12834.79,0.00 17909.29,1097.19">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="4732.48" width="48.36" shape="12945.43,-0.81 17571.02,999.32"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="193.4"/>
    </edge>
    <edge id="e20" from="n18" to="n19" priority="1" spreadType="center">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="4191.77,8789.34 4191.97,8789.34"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1562.2"/>
    </edge>
    <edge id="e21" from="n19" to="n13" priority="1" spreadType="center">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="6689.09" width="50.00" shape="4478.28,8789.34 11167.37,8789.34"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1563.3"/>
    </edge>
    <edge id="e22" from="n13" to="n14" priority="1" spreadType="center">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="493.61" width="50.00" shape="11892.40,8789.34 12386.01,8789.34"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1591.7"/>
    </edge>
    <edge id="e23" from="n14" to="n15" priority="1" spreadType="center">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="3580.35" width="50.00" shape="13120.91,8794.67 16700.86,8848.10"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="90.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1477.5"/>
    </edge>
    <edge id="e24" from="n15" to="n16" priority="1" shape="17366.06,8848.24 18105.06,9452.87 18120.52,9466.18 18135.30,9480.24 18807.04,10151.98">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="1039.19" width="50.00" shape="17825.94,9192.20 18121.13,9433.72 18137.30,9447.64 18152.75,9462.34 18587.71,9897.29"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="460.1"/>
    </edge>
    <edge id="e25" from="n20" to="n21" priority="1" shape="1389.16,9758.22 17.68,11129.70">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="1652.17" width="50.00" shape="1203.62,9979.12 35.36,11147.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="e27" from="n16" to="n23" priority="1" shape="18810.61,10162.37 18742.03,10710.97">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="0.20" width="50.00" shape="18788.01,10544.73 18787.98,10544.92"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1187.5"/>
    </edge>
    <edge id="e28" from="n16" to="n24" priority="1" shape="18809.81,10156.18 19221.26,11184.80">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="376.75" width="50.00" shape="18991.46,10542.99 19131.38,10892.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="e29" from="n23" to="n22" priority="1" spreadType="center">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="5375.87" width="50.00" shape="18482.40,10712.33 13106.91,10775.57"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="tss_orient_deg" value="270.0"/>
        <param key="tss_with_traffic" value="true"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="1027.4"/>
    </edge>
    <edge id="e3" from="n4" to="n1" priority="1" shape="4204.37,80.40 4204.37,1863.33">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="1407.72" width="50.00" shape="4229.37,80.40 4229.37,1488.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="559.9"/>
    </edge>
    <edge id="e30" from="n23" to="n24" priority="1" shape="18738.47,10700.58 19218.49,11180.60">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="159.49" width="50.00" shape="18908.08,10834.84 19020.86,10947.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="229.4"/>
    </edge>
    <edge id="e31" from="n22" to="n25" priority="1" shape="12913.14,10775.94 12981.72,11187.38">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="243.16" width="50.00" shape="12966.40,10943.42 13006.38,11183.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="204.7"/>
    </edge>
    <edge id="e32" from="n12" to="n26" priority="1" shape="11610.40,5703.77 11605.73,5913.72">
        <lane id="e32_0" index="0" allow="ship" speed="8.00" length="100.34" width="50.00" shape="11634.80,5731.02 11632.57,5831.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="483.9"/>
    </edge>
    <edge id="e4" from="n5" to="n3" priority="1" shape="17919.24,286.12 17919.24,1109.01">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="473.23" width="50.00" shape="17944.24,286.12 17944.24,759.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="2.00"/>
        <param key="water_width_m" value="207.5"/>
    </edge>
    <edge id="e5" from="n3" to="n6" priority="1" shape="17918.18,1103.97 19701.11,5149.86">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="3968.64" width="50.00" shape="18063.49,1371.73 19663.88,5003.38"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="452.5"/>
    </edge>
    <edge id="e6" from="n1" to="n7" priority="1" shape="4204.37,1863.33 4204.37,5017.75">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="2443.49" width="50.00" shape="4229.37,2211.76 4229.37,4655.25"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2479.8"/>
    </edge>
    <edge id="e7" from="n8" to="n7" priority="1" shape="8.84,5005.25 4191.87,5005.25">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="3820.53" width="50.00" shape="8.84,4980.25 3829.37,4980.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="205.7"/>
    </edge>
    <edge id="e8" from="n7" to="n9" priority="1" shape="4204.37,5017.75 4204.37,8240.74">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="2860.49" width="50.00" shape="4229.37,5380.25 4229.37,8240.74"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="2659.9"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" shape="19834.74,5025.67 19697.59,5162.82">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="40.47" width="44.81" shape="19850.58,5041.51 19821.97,5070.13"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="15.00"/>
        <param key="water_width_m" value="179.2"/>
    </edge>

    <junction id="n0" type="unregulated" x="12832.24" y="11.82" incLanes="-e2_0 -e0_0 -e1_0" intLanes=":n0_0_0 :n0_1_0 :n0_2_0 :n0_3_0 :n0_4_0 :n0_5_0 :n0_6_0 :n0_7_0 :n0_8_0" shape="12924.99,93.72 12950.54,-24.45 12901.27,-26.28 12814.88,-24.77 12728.48,-21.29 12679.21,-17.21 12704.55,101.01 12723.04,100.29 12735.76,106.71 12741.97,119.53 12740.95,138.02 12858.73,165.31 12869.98,130.15 12884.77,106.51 12903.11,94.36" radius="48.40">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="4191.87" y="1863.33" incLanes="-e6_0 e0_0 e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="4129.37,2211.76 4254.37,2211.76 4573.05,1843.47 4547.71,1725.25 4254.37,1488.11 4129.37,1488.11" radius="300.00">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n10" type="unregulated" x="19826.82" y="5017.75" incLanes="-e9_0" intLanes=":n10_0_0" shape="19834.74,5025.67 19787.21,4978.14 19818.90,5009.83" radius="44.80">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n11" type="unregulated" x="18798.20" y="6046.36" incLanes="-e15_0 e10_0 -e14_0" intLanes=":n11_0_0 :n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_8_0" shape="18735.70,6605.49 18860.70,6605.49 18891.36,6480.96 18960.14,6230.06 19032.23,5980.52 19072.84,5860.12 18984.45,5771.73 18900.97,5892.28 18733.71,6141.91 18567.63,6392.40 18487.69,6515.51 18598.94,6572.50" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n12" type="unregulated" x="11597.90" y="5703.49" incLanes="e11_0 -e32_0" intLanes=":n12_0_0 :n12_1_0" shape="11623.21,5640.41 11534.82,5728.80 11659.79,5731.58 11657.95,5705.86 11651.24,5682.09 11639.66,5660.27" radius="32.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n13" type="unregulated" x="11529.33" y="8789.34" incLanes="e12_0 e21_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0" shape="11892.40,8814.34 11892.40,8764.34 11599.06,8464.41 11474.09,8461.63 11167.37,8764.34 11167.37,8814.34" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="12763.66" y="8789.34" incLanes="e13_0 e22_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0" shape="13120.54,8819.67 13121.28,8769.67 12688.70,8439.35 12572.92,8486.47 12386.01,8764.34 12386.01,8814.34" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n15" type="unregulated" x="17358.14" y="8857.91" incLanes="-e24_0 e14_0 e23_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0" shape="17762.61,9269.59 17841.77,9172.85 17717.67,8293.07 17606.42,8236.09 16701.23,8823.10 16700.49,8873.10 16874.27,8932.98 17233.67,9065.55 17592.01,9201.02" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="18798.20" y="10160.82" incLanes="-e28_0 e15_0 e24_0 -e27_0" intLanes=":n16_0_0 :n16_1_0 :n16_2_0 :n16_3_0 :n16_4_0 :n16_5_0 :n16_6_0 :n16_7_0 :n16_8_0 :n16_9_0 :n16_10_0 :n16_11_0 :n16_12_0 :n16_13_0 :n16_14_0 :n16_15_0" shape="18898.61,10580.13 19014.67,10533.71 18986.70,10416.80 18934.21,10180.34 18883.46,9943.55 18860.70,9825.63 18735.70,9825.63 18605.39,9879.61 18517.00,9968.00 18683.27,10576.39 18807.31,10591.89" radius="184.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n17" type="unregulated" x="4191.87" y="8309.32" incLanes="-e18_0 e16_0 -e17_0" intLanes=":n17_0_0 :n17_1_0 :n17_2_0 :n17_3_0 :n17_4_0 :n17_5_0 :n17_6_0 :n17_7_0 :n17_8_0" shape="4198.16,8558.84 4318.35,8524.50 4305.46,8479.30 4283.79,8401.44 4263.40,8323.40 4254.37,8277.66 4129.37,8277.66 4120.34,8323.40 4099.96,8401.44 4078.29,8479.30 4065.39,8524.50 4185.58,8558.84 4188.09,8555.06 4191.87,8553.80 4195.66,8555.06" radius="22.90">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n18" type="unregulated" x="4054.72" y="8789.34" incLanes="e17_0 -e19_0" intLanes=":n18_0_0 :n18_1_0 :n18_2_0 :n18_3_0" shape="4218.27,8814.34 4218.27,8764.34 4179.75,8758.87 4155.89,8742.45 4146.65,8714.99 4151.98,8676.45 4031.79,8642.11 3904.15,8806.36 3917.89,8854.43 3971.45,8845.27 4067.72,8831.81 4164.17,8819.64" radius="91.40">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n19" type="unregulated" x="4329.02" y="8789.34" incLanes="e18_0 e20_0" intLanes=":n19_0_0 :n19_1_0 :n19_2_0 :n19_3_0" shape="4478.28,8814.34 4478.28,8764.34 4351.96,8642.11 4231.77,8676.45 4237.10,8714.99 4227.86,8742.45 4204.00,8758.87 4165.48,8764.34 4165.48,8814.34" radius="91.40">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n2" type="unregulated" x="11529.33" y="5634.92" incLanes="-e11_0 e1_0" intLanes=":n2_0_0 :n2_1_0" shape="11530.78,5724.76 11619.17,5636.37 11609.64,5624.42 11603.87,5611.38 11601.86,5597.26 11603.62,5582.07 11485.84,5554.78" radius="32.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="1380.33" y="9749.38" incLanes="-e26_0 -e25_0" intLanes=":n20_0_0 :n20_1_0 :n20_2_0 :n20_3_0" shape="1592.39,9996.79 1627.74,9961.44 1601.33,9563.94 1565.95,9528.56 1132.91,9908.41 1221.30,9996.79" radius="262.40">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n21" type="unregulated" x="8.84" y="11120.86" incLanes="e25_0" intLanes=":n21_0_0" shape="-0.00,11112.02 53.03,11165.06 17.68,11129.70" radius="51.40">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n22" type="unregulated" x="12900.81" y="10777.99" incLanes="-e31_0 e29_0" intLanes=":n22_0_0 :n22_1_0 :n22_2_0 :n22_3_0" shape="12867.76,10959.86 12991.06,10939.31 13107.20,10800.57 13106.61,10750.57 12705.06,10742.08 12702.28,10792.00" radius="139.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n23" type="unregulated" x="18729.63" y="10709.42" incLanes="-e30_0 e27_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0" shape="18837.37,10905.55 18925.76,10817.16 18818.30,10503.96 18694.26,10488.46 18482.11,10687.33 18482.69,10737.32" radius="184.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="19209.65" y="11189.44" incLanes="e28_0 e30_0" intLanes=":n24_0_0 :n24_1_0" shape="19154.59,10883.51 19038.53,10929.93 18950.15,11018.32" radius="57.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n25" type="unregulated" x="12969.39" y="11189.44" incLanes="e31_0" intLanes=":n25_0_0" shape="12957.06,11191.49 13031.04,11179.16 12981.72,11187.38" radius="51.20">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n26" type="unregulated" x="11593.23" y="5913.44" incLanes="-e13_0 e32_0 -e12_0" intLanes=":n26_0_0 :n26_1_0 :n26_2_0 :n26_3_0 :n26_4_0 :n26_5_0 :n26_6_0 :n26_7_0 :n26_8_0" shape="11675.41,6281.15 11791.19,6234.03 11766.25,6164.94 11720.63,6033.65 11676.88,5902.02 11657.56,5831.90 11532.59,5829.12 11522.50,6283.52 11647.46,6286.29 11651.14,6276.78 11659.34,6272.32 11668.58,6273.57" radius="70.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n3" type="unregulated" x="17906.74" y="1109.01" incLanes="-e5_0 e4_0 e2_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0 :n3_6_0 :n3_7_0 :n3_8_0" shape="17971.98,1412.06 18086.37,1361.65 18063.82,1261.41 18024.02,1061.30 17986.12,860.79 17969.24,759.35 17844.24,759.35 17576.13,975.68 17550.58,1093.85" radius="274.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="4191.87" y="80.40" incLanes="-e3_0" intLanes=":n4_0_0" shape="4204.37,80.40 4129.37,80.40 4179.37,80.40" radius="140.00">
        <param key="kind" value="terminal:HRBFAC"/>
    </junction>
    <junction id="n5" type="unregulated" x="17906.74" y="286.12" incLanes="-e4_0" intLanes=":n5_0_0" shape="17919.24,286.12 17844.24,286.12 17894.24,286.12" radius="51.90">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n6" type="unregulated" x="19689.67" y="5154.90" incLanes="e9_0 e5_0 -e10_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="19837.81,5085.97 19758.60,5006.76 19737.56,5021.99 19718.05,5024.73 19700.85,5015.12 19686.76,4993.30 19572.37,5043.71 19569.48,5186.70 19657.87,5275.09" radius="64.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="4191.87" y="5017.75" incLanes="-e8_0 e6_0 e7_0" intLanes=":n7_0_0 :n7_1_0 :n7_2_0 :n7_3_0 :n7_4_0 :n7_5_0 :n7_6_0 :n7_7_0 :n7_8_0" shape="4129.37,5380.25 4254.37,5380.25 4254.37,4655.25 4129.37,4655.25 3829.37,4955.25 3829.37,5080.25" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="8.84" y="5017.75" incLanes="-e7_0" intLanes=":n8_0_0" shape="8.84,5005.25 8.84,5080.25 8.84,5030.25" radius="51.40">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="4191.87" y="8240.74" incLanes="-e16_0 e8_0" intLanes=":n9_0_0 :n9_1_0" shape="4129.37,8240.74 4254.37,8240.74 4129.37,8240.74" radius="22.90">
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
    <connection from="-e12" to="-e32" fromLane="0" toLane="0" via=":n26_6_0" dir="s" state="M"/>
    <connection from="-e12" to="e13" fromLane="0" toLane="0" via=":n26_7_0" dir="l" state="M"/>
    <connection from="-e12" to="e12" fromLane="0" toLane="0" via=":n26_8_0" dir="t" state="M"/>
    <connection from="-e13" to="e12" fromLane="0" toLane="0" via=":n26_0_0" dir="r" state="M"/>
    <connection from="-e13" to="-e32" fromLane="0" toLane="0" via=":n26_1_0" dir="s" state="M"/>
    <connection from="-e13" to="e13" fromLane="0" toLane="0" via=":n26_2_0" dir="t" state="M"/>
    <connection from="-e14" to="-e10" fromLane="0" toLane="0" via=":n11_6_0" dir="s" state="M"/>
    <connection from="-e14" to="e15" fromLane="0" toLane="0" via=":n11_7_0" dir="l" state="M"/>
    <connection from="-e14" to="e14" fromLane="0" toLane="0" via=":n11_8_0" dir="t" state="M"/>
    <connection from="-e15" to="e14" fromLane="0" toLane="0" via=":n11_0_0" dir="r" state="M"/>
    <connection from="-e15" to="-e10" fromLane="0" toLane="0" via=":n11_1_0" dir="l" state="M"/>
    <connection from="-e15" to="e15" fromLane="0" toLane="0" via=":n11_2_0" dir="t" state="M"/>
    <connection from="-e16" to="-e8" fromLane="0" toLane="0" via=":n9_0_0" dir="s" state="M"/>
    <connection from="-e17" to="-e16" fromLane="0" toLane="0" via=":n17_6_0" dir="s" state="M"/>
    <connection from="-e17" to="e18" fromLane="0" toLane="0" via=":n17_7_0" dir="l" state="M"/>
    <connection from="-e17" to="e17" fromLane="0" toLane="0" via=":n17_8_0" dir="t" state="M"/>
    <connection from="-e18" to="e17" fromLane="0" toLane="0" via=":n17_0_0" dir="r" state="M"/>
    <connection from="-e18" to="-e16" fromLane="0" toLane="0" via=":n17_1_0" dir="s" state="M"/>
    <connection from="-e18" to="e18" fromLane="0" toLane="0" via=":n17_2_0" dir="t" state="M"/>
    <connection from="-e19" to="-e17" fromLane="0" toLane="0" via=":n18_2_0" dir="r" state="M"/>
    <connection from="-e19" to="e20" fromLane="0" toLane="0" via=":n18_3_0" dir="s" state="M"/>
    <connection from="-e2" to="e1" fromLane="0" toLane="0" via=":n0_0_0" dir="r" state="M"/>
    <connection from="-e2" to="e0" fromLane="0" toLane="0" via=":n0_1_0" dir="s" state="M"/>
    <connection from="-e2" to="e2" fromLane="0" toLane="0" via=":n0_2_0" dir="t" state="M"/>
    <connection from="-e24" to="-e14" fromLane="0" toLane="0" via=":n15_0_0" dir="l" state="M"/>
    <connection from="-e24" to="e24" fromLane="0" toLane="0" via=":n15_1_0" dir="t" state="M"/>
    <connection from="-e25" to="-e19" fromLane="0" toLane="0" via=":n20_2_0" dir="s" state="M"/>
    <connection from="-e25" to="e25" fromLane="0" toLane="0" via=":n20_3_0" dir="t" state="M"/>
    <connection from="-e26" to="e25" fromLane="0" toLane="0" via=":n20_0_0" dir="r" state="M"/>
    <connection from="-e26" to="-e19" fromLane="0" toLane="0" via=":n20_1_0" dir="l" state="M"/>
    <connection from="-e27" to="-e24" fromLane="0" toLane="0" via=":n16_12_0" dir="r" state="M"/>
    <connection from="-e27" to="-e15" fromLane="0" toLane="0" via=":n16_13_0" dir="s" state="M"/>
    <connection from="-e27" to="e28" fromLane="0" toLane="0" via=":n16_14_0" dir="l" state="M"/>
    <connection from="-e27" to="e27" fromLane="0" toLane="0" via=":n16_15_0" dir="t" state="M"/>
    <connection from="-e28" to="e27" fromLane="0" toLane="0" via=":n16_0_0" dir="r" state="M"/>
    <connection from="-e28" to="-e24" fromLane="0" toLane="0" via=":n16_1_0" dir="R" state="M"/>
    <connection from="-e28" to="-e15" fromLane="0" toLane="0" via=":n16_2_0" dir="s" state="M"/>
    <connection from="-e28" to="e28" fromLane="0" toLane="0" via=":n16_3_0" dir="t" state="M"/>
    <connection from="-e3" to="e3" fromLane="0" toLane="0" via=":n4_0_0" dir="t" state="M"/>
    <connection from="-e30" to="e29" fromLane="0" toLane="0" via=":n23_0_0" dir="r" state="M"/>
    <connection from="-e30" to="-e27" fromLane="0" toLane="0" via=":n23_1_0" dir="l" state="M"/>
    <connection from="-e30" to="e30" fromLane="0" toLane="0" via=":n23_2_0" dir="t" state="M"/>
    <connection from="-e31" to="-e26" fromLane="0" toLane="0" via=":n22_0_0" dir="r" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" via=":n22_1_0" dir="t" state="M"/>
    <connection from="-e32" to="-e11" fromLane="0" toLane="0" via=":n12_1_0" dir="r" state="M"/>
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
    <connection from="e11" to="e32" fromLane="0" toLane="0" via=":n12_0_0" dir="l" state="M"/>
    <connection from="e12" to="e22" fromLane="0" toLane="0" via=":n13_0_0" dir="r" state="M"/>
    <connection from="e12" to="-e12" fromLane="0" toLane="0" via=":n13_1_0" dir="t" state="M"/>
    <connection from="e13" to="e23" fromLane="0" toLane="0" via=":n14_0_0" dir="r" state="M"/>
    <connection from="e13" to="-e13" fromLane="0" toLane="0" via=":n14_1_0" dir="t" state="M"/>
    <connection from="e14" to="e24" fromLane="0" toLane="0" via=":n15_2_0" dir="r" state="M"/>
    <connection from="e14" to="-e14" fromLane="0" toLane="0" via=":n15_3_0" dir="t" state="M"/>
    <connection from="e15" to="e28" fromLane="0" toLane="0" via=":n16_4_0" dir="R" state="M"/>
    <connection from="e15" to="e27" fromLane="0" toLane="0" via=":n16_5_0" dir="s" state="M"/>
    <connection from="e15" to="-e24" fromLane="0" toLane="0" via=":n16_6_0" dir="l" state="M"/>
    <connection from="e15" to="-e15" fromLane="0" toLane="0" via=":n16_7_0" dir="t" state="M"/>
    <connection from="e16" to="e18" fromLane="0" toLane="0" via=":n17_3_0" dir="R" state="M"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":n17_4_0" dir="s" state="M"/>
    <connection from="e16" to="-e16" fromLane="0" toLane="0" via=":n17_5_0" dir="t" state="M"/>
    <connection from="e17" to="e20" fromLane="0" toLane="0" via=":n18_0_0" dir="r" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n18_1_0" dir="t" state="M"/>
    <connection from="e18" to="e21" fromLane="0" toLane="0" via=":n19_0_0" dir="r" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" via=":n19_1_0" dir="t" state="M"/>
    <connection from="e2" to="-e4" fromLane="0" toLane="0" via=":n3_6_0" dir="r" state="M"/>
    <connection from="e2" to="e5" fromLane="0" toLane="0" via=":n3_7_0" dir="l" state="M"/>
    <connection from="e2" to="-e2" fromLane="0" toLane="0" via=":n3_8_0" dir="t" state="M"/>
    <connection from="e20" to="-e18" fromLane="0" toLane="0" via=":n19_2_0" dir="r" state="M"/>
    <connection from="e20" to="e21" fromLane="0" toLane="0" via=":n19_3_0" dir="s" state="M"/>
    <connection from="e21" to="-e12" fromLane="0" toLane="0" via=":n13_2_0" dir="r" state="M"/>
    <connection from="e21" to="e22" fromLane="0" toLane="0" via=":n13_3_0" dir="s" state="M"/>
    <connection from="e22" to="-e13" fromLane="0" toLane="0" via=":n14_2_0" dir="r" state="M"/>
    <connection from="e22" to="e23" fromLane="0" toLane="0" via=":n14_3_0" dir="s" state="M"/>
    <connection from="e23" to="-e14" fromLane="0" toLane="0" via=":n15_4_0" dir="r" state="M"/>
    <connection from="e23" to="e24" fromLane="0" toLane="0" via=":n15_5_0" dir="s" state="M"/>
    <connection from="e24" to="-e15" fromLane="0" toLane="0" via=":n16_8_0" dir="r" state="M"/>
    <connection from="e24" to="e28" fromLane="0" toLane="0" via=":n16_9_0" dir="s" state="M"/>
    <connection from="e24" to="e27" fromLane="0" toLane="0" via=":n16_10_0" dir="l" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" via=":n16_11_0" dir="t" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" via=":n21_0_0" dir="t" state="M"/>
    <connection from="e27" to="e30" fromLane="0" toLane="0" via=":n23_3_0" dir="r" state="M"/>
    <connection from="e27" to="e29" fromLane="0" toLane="0" via=":n23_4_0" dir="l" state="M"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" via=":n23_5_0" dir="t" state="M"/>
    <connection from="e28" to="-e30" fromLane="0" toLane="0" via=":n24_0_0" dir="l" state="M"/>
    <connection from="e29" to="e31" fromLane="0" toLane="0" via=":n22_2_0" dir="r" state="M"/>
    <connection from="e29" to="-e26" fromLane="0" toLane="0" via=":n22_3_0" dir="s" state="M"/>
    <connection from="e3" to="-e0" fromLane="0" toLane="0" via=":n1_6_0" dir="r" state="M"/>
    <connection from="e3" to="e6" fromLane="0" toLane="0" via=":n1_7_0" dir="s" state="M"/>
    <connection from="e3" to="-e3" fromLane="0" toLane="0" via=":n1_8_0" dir="t" state="M"/>
    <connection from="e30" to="-e28" fromLane="0" toLane="0" via=":n24_1_0" dir="r" state="M"/>
    <connection from="e31" to="-e31" fromLane="0" toLane="0" via=":n25_0_0" dir="t" state="M"/>
    <connection from="e32" to="e13" fromLane="0" toLane="0" via=":n26_3_0" dir="R" state="M"/>
    <connection from="e32" to="e12" fromLane="0" toLane="0" via=":n26_4_0" dir="s" state="M"/>
    <connection from="e32" to="-e32" fromLane="0" toLane="0" via=":n26_5_0" dir="t" state="M"/>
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
    <connection from="e8" to="e16" fromLane="0" toLane="0" via=":n9_1_0" dir="s" state="M"/>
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
    <connection from=":n12_0" to="e32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n12_1" to="-e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_0" to="e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_1" to="-e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n13_2" to="-e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_3" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_0" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_1" to="-e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n14_2" to="-e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n14_3" to="e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="-e14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n15_1" to="e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_2" to="e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_3" to="-e14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n15_4" to="-e14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n15_5" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n18_0" to="e20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n18_1" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n18_2" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n18_3" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_0" to="e21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n19_1" to="-e18" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n19_2" to="-e18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n19_3" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="-e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1" to="e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_0" to="e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_1" to="-e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n20_2" to="-e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_3" to="e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_0" to="-e25" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_0" to="-e26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_1" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n22_2" to="e31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_3" to="-e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_0" to="e29" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_1" to="-e27" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_2" to="e30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n23_3" to="e30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_4" to="e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n23_5" to="-e27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n24_0" to="-e30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n24_1" to="-e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n25_0" to="-e31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_0" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n26_1" to="-e32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_2" to="e13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_3" to="e13" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n26_4" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_5" to="-e32" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_6" to="-e32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_7" to="e13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n26_8" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n9_0" to="-e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n9_1" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
