<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 16:01:55 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="-366007.34,-4251834.29" convBoundary="0.00,0.00,38354.48,65448.89" origBoundary="-76.541682,38.406999,-76.098261,38.996615" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16264.68,-7.05 16290.60,-28.75 16311.23,-32.45 16326.58,-18.16 16336.63,14.11"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" allow="ship" speed="8.00" length="723.69" width="50.00" shape="15239.19,3745.41 15040.29,4441.24"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="ship" speed="8.00" length="580.34" width="50.00" shape="15239.19,3745.41 14736.80,4035.93"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="15239.19,3745.41 15213.26,3767.10 15192.63,3770.81 15177.29,3756.52 15167.23,3724.25"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" allow="ship" speed="8.00" length="477.91" width="50.00" shape="14753.07,3962.72 15167.23,3724.25"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" allow="ship" speed="8.00" length="558.10" width="50.00" shape="14753.07,3962.72 15040.29,4441.24"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14753.07,3962.72 14776.45,3987.12 14781.54,4007.46 14768.32,4023.73 14736.80,4035.93"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" allow="ship" speed="8.00" length="449.30" width="50.00" shape="14968.02,4421.16 14736.80,4035.93"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" allow="ship" speed="8.00" length="724.83" width="50.00" shape="14968.02,4421.16 15167.23,3724.25"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14968.02,4421.16 14993.62,4399.08 15014.19,4395.07 15029.75,4409.12 15040.29,4441.24"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="ship" speed="8.00" length="310.88" width="50.00" shape="4819.42,13867.99 4795.86,13823.92 4745.26,13731.34 4694.27,13639.00 4669.58,13595.62"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" allow="ship" speed="8.00" length="294.75" width="50.00" shape="4819.42,13867.99 4993.05,13629.81"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4819.42,13867.99 4828.67,13835.48 4843.65,13820.81 4864.37,13824.00 4890.83,13845.04"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" allow="ship" speed="8.00" length="173.53" width="50.00" shape="4993.05,13704.81 4890.83,13845.04"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" allow="ship" speed="8.00" length="341.40" width="50.00" shape="4993.05,13704.81 4669.58,13595.62"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4993.05,13704.81 4964.92,13686.06 4955.55,13667.31 4964.92,13648.56 4993.05,13629.81"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" allow="ship" speed="8.00" length="284.15" width="50.00" shape="4722.62,13542.58 4993.05,13629.81"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" allow="ship" speed="8.00" length="346.09" width="50.00" shape="4722.62,13542.58 4750.18,13590.66 4807.47,13693.35 4864.40,13796.27 4890.83,13845.04"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4722.62,13542.58 4729.25,13575.73 4722.62,13595.62 4702.73,13602.25 4669.58,13595.62"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="ship" speed="8.00" length="546.93" width="50.00" shape="7308.36,20338.51 6949.09,20750.89"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" allow="ship" speed="8.00" length="746.48" width="50.00" shape="7308.36,20338.51 7191.01,20351.21 6937.23,20378.08 6683.43,20404.76 6566.01,20416.84"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" allow="ship" speed="8.00" length="599.70" width="50.00" shape="7308.36,20338.51 6798.01,20023.58"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7308.36,20338.51 7276.84,20326.31 7263.62,20310.04 7268.71,20289.70 7292.09,20265.30"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" allow="ship" speed="8.00" length="498.71" width="50.00" shape="6869.41,20000.63 7292.09,20265.30"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" allow="ship" speed="8.00" length="754.48" width="50.00" shape="6869.41,20000.63 6882.58,20119.17 6910.03,20375.68 6937.09,20632.24 6949.09,20750.89"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" allow="ship" speed="8.00" length="515.06" width="50.00" shape="6869.41,20000.63 6566.01,20416.84"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6869.41,20000.63 6860.17,20033.15 6845.18,20047.81 6824.47,20044.62 6798.01,20023.58"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" allow="ship" speed="8.00" length="393.84" width="50.00" shape="6566.01,20341.84 6798.01,20023.58"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" allow="ship" speed="8.00" length="730.11" width="50.00" shape="6566.01,20341.84 6680.88,20330.04 6929.10,20303.98 7177.29,20277.71 7292.09,20265.30"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" allow="ship" speed="8.00" length="560.42" width="50.00" shape="6566.01,20341.84 6949.09,20750.89"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6566.01,20341.84 6594.14,20360.59 6603.51,20379.34 6594.14,20398.09 6566.01,20416.84"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" allow="ship" speed="8.00" length="448.81" width="50.00" shape="6874.53,20742.79 6566.01,20416.84"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" allow="ship" speed="8.00" length="723.27" width="50.00" shape="6874.53,20742.79 6863.02,20628.98 6837.05,20383.11 6810.69,20137.27 6798.01,20023.58"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" allow="ship" speed="8.00" length="634.32" width="50.00" shape="6874.53,20742.79 7292.09,20265.30"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6874.53,20742.79 6896.21,20716.85 6915.86,20709.56 6933.49,20720.90 6949.09,20750.89"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="ship" speed="8.00" length="278.86" width="50.00" shape="9983.13,14295.01 9705.63,14322.48"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" allow="ship" speed="8.00" length="391.93" width="50.00" shape="9983.13,14295.01 9790.83,13953.49"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9983.13,14295.01 9970.13,14263.80 9972.73,14243.00 9990.93,14232.60 10024.73,14232.60"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" allow="ship" speed="8.00" length="321.17" width="50.00" shape="9865.83,13953.49 10024.73,14232.60"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" allow="ship" speed="8.00" length="402.27" width="50.00" shape="9865.83,13953.49 9705.63,14322.48"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9865.83,13953.49 9847.08,13981.62 9828.33,13990.99 9809.58,13981.62 9790.83,13953.49"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" allow="ship" speed="8.00" length="344.88" width="50.00" shape="9652.59,14269.45 9790.83,13953.49"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" allow="ship" speed="8.00" length="373.96" width="50.00" shape="9652.59,14269.45 10024.73,14232.60"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9652.59,14269.45 9685.74,14262.82 9705.63,14269.45 9712.25,14289.34 9705.63,14322.48"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="ship" speed="8.00" length="678.36" width="50.00" shape="13149.86,17625.42 13129.96,17519.87 13086.61,17292.16 13043.02,17064.50 13022.40,16959.14"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" allow="ship" speed="8.00" length="563.47" width="50.00" shape="13149.86,17625.42 13546.85,17225.54"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" allow="ship" speed="8.00" length="110.29" width="50.00" shape="13149.86,17625.42 13168.73,17597.09 13187.60,17587.64 13206.49,17597.07 13225.38,17625.38"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" allow="ship" speed="8.00" length="457.01" width="50.00" shape="13546.85,17300.54 13225.38,17625.38"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" allow="ship" speed="8.00" length="625.78" width="50.00" shape="13546.85,17300.54 13022.40,16959.14"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13546.85,17300.54 13518.73,17281.79 13509.35,17263.04 13518.73,17244.29 13546.85,17225.54"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" allow="ship" speed="8.00" length="541.70" width="50.00" shape="13092.04,16931.28 13546.85,17225.54"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" allow="ship" speed="8.00" length="706.79" width="50.00" shape="13092.04,16931.28 13113.57,17041.00 13159.19,17278.21 13204.56,17515.48 13225.38,17625.38"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13092.04,16931.28 13085.07,16964.36 13071.15,16980.03 13050.26,16978.29 13022.40,16959.14"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="ship" speed="8.00" length="7.62" width="50.00" shape="9147.56,15590.08 9146.74,15592.18 9146.28,15593.67 9146.04,15595.20 9145.84,15597.45"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9147.56,15590.08 9119.70,15609.23 9098.81,15610.97 9084.89,15595.30 9077.92,15562.22"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" allow="ship" speed="8.00" length="30.29" width="50.00" shape="9071.07,15591.69 9072.04,15585.64 9073.94,15576.83 9076.12,15568.09 9077.92,15562.22"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9071.07,15591.69 9091.92,15565.09 9111.33,15557.18 9129.31,15567.97 9145.84,15597.45"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="ship" speed="8.00" length="491.89" width="50.00" shape="9197.83,20248.10 8764.74,20014.87"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" allow="ship" speed="8.00" length="722.18" width="50.00" shape="9197.83,20248.10 9166.63,20138.19 9099.48,19900.66 9032.44,19663.09 9001.58,19553.10"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" allow="ship" speed="8.00" length="75.99" width="34.69" shape="9197.83,20248.10 9204.00,20225.47 9214.28,20215.19 9228.68,20217.25 9247.19,20231.64"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" allow="ship" speed="8.00" length="714.29" width="34.69" shape="9075.13,19538.39 9102.20,19648.11 9160.93,19885.08 9219.78,20122.01 9247.19,20231.64"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" allow="ship" speed="8.00" length="568.66" width="50.00" shape="9075.13,19538.39 8764.74,20014.87"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9075.13,19538.39 9062.26,19569.64 9045.71,19582.51 9025.48,19577.00 9001.58,19553.10"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" allow="ship" speed="8.00" length="463.73" width="50.00" shape="8748.47,19941.66 9001.58,19553.10"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" allow="ship" speed="8.00" length="576.90" width="34.69" shape="8748.47,19941.66 9247.19,20231.64"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="8748.47,19941.66 8779.99,19953.86 8793.21,19970.13 8788.13,19990.47 8764.74,20014.87"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="ship" speed="8.00" length="363.24" width="50.00" shape="17230.74,17183.03 16919.68,16995.46"/>
    </edge>
    <edge id=":n16_1" function="internal">
        <lane id=":n16_1_0" index="0" allow="ship" speed="8.00" length="697.13" width="50.00" shape="17230.74,17183.03 17464.00,16526.09"/>
    </edge>
    <edge id=":n16_2" function="internal">
        <lane id=":n16_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17230.74,17183.03 17248.87,17154.51 17267.41,17144.72 17286.36,17153.69 17305.72,17181.40"/>
    </edge>
    <edge id=":n16_3" function="internal">
        <lane id=":n16_3_0" index="0" allow="ship" speed="8.00" length="638.27" width="50.00" shape="17517.04,16579.12 17305.72,17181.40"/>
    </edge>
    <edge id=":n16_4" function="internal">
        <lane id=":n16_4_0" index="0" allow="ship" speed="8.00" length="728.13" width="50.00" shape="17517.04,16579.12 17422.84,16645.35 17218.71,16787.78 17014.40,16929.96 16919.68,16995.46"/>
    </edge>
    <edge id=":n16_5" function="internal">
        <lane id=":n16_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17517.04,16579.12 17483.89,16585.75 17464.00,16579.12 17457.38,16559.23 17464.00,16526.09"/>
    </edge>
    <edge id=":n16_6" function="internal">
        <lane id=":n16_6_0" index="0" allow="ship" speed="8.00" length="704.11" width="50.00" shape="16886.14,16928.37 16977.82,16865.07 17175.42,16727.72 17372.85,16590.12 17464.00,16526.09"/>
    </edge>
    <edge id=":n16_7" function="internal">
        <lane id=":n16_7_0" index="0" allow="ship" speed="8.00" length="489.97" width="50.00" shape="16886.14,16928.37 17305.72,17181.40"/>
    </edge>
    <edge id=":n16_8" function="internal">
        <lane id=":n16_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16886.14,16928.37 16919.68,16932.57 16936.45,16945.14 16936.45,16966.11 16919.68,16995.46"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="ship" speed="8.00" length="150.53" width="12.85" shape="17461.73,23815.26 17461.82,23790.29 17461.86,23739.87 17461.57,23689.53 17460.61,23664.75"/>
    </edge>
    <edge id=":n17_1" function="internal">
        <lane id=":n17_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17461.73,23815.26 17480.48,23787.13 17499.23,23777.76 17517.98,23787.13 17536.73,23815.26"/>
    </edge>
    <edge id=":n17_2" function="internal">
        <lane id=":n17_2_0" index="0" allow="ship" speed="8.00" length="168.09" width="50.00" shape="17478.51,23657.59 17488.39,23683.49 17508.31,23736.29 17527.89,23789.17 17536.73,23815.26"/>
    </edge>
    <edge id=":n17_3" function="internal">
        <lane id=":n17_3_0" index="0" allow="ship" speed="8.00" length="28.15" width="12.85" shape="17478.51,23657.59 17476.72,23666.10 17473.14,23670.12 17467.77,23669.68 17460.61,23664.75"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="ship" speed="8.00" length="601.48" width="50.00" shape="14301.57,19435.68 13956.74,18942.86"/>
    </edge>
    <edge id=":n18_1" function="internal">
        <lane id=":n18_1_0" index="0" allow="ship" speed="8.00" length="28.15" width="12.85" shape="14301.57,19435.68 14301.57,19426.99 14304.25,19422.31 14309.59,19421.65 14317.61,19424.99"/>
    </edge>
    <edge id=":n18_2" function="internal">
        <lane id=":n18_2_0" index="0" allow="ship" speed="8.00" length="599.24" width="12.85" shape="14021.05,18904.27 14317.61,19424.99"/>
    </edge>
    <edge id=":n18_3" function="internal">
        <lane id=":n18_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14021.05,18904.27 14019.44,18938.04 14008.19,18955.72 13987.29,18957.33 13956.74,18942.86"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="ship" speed="8.00" length="593.46" width="34.69" shape="10313.00,24276.90 10295.31,24184.45 10256.98,23985.50 10218.53,23786.59 10200.46,23694.21"/>
    </edge>
    <edge id=":n19_1" function="internal">
        <lane id=":n19_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10313.00,24276.90 10327.59,24246.41 10344.82,24234.48 10364.71,24241.11 10387.25,24266.30"/>
    </edge>
    <edge id=":n19_2" function="internal">
        <lane id=":n19_2_0" index="0" allow="ship" speed="8.00" length="602.12" width="50.00" shape="10250.49,23679.92 10272.34,23772.87 10319.12,23973.05 10365.78,24173.26 10387.25,24266.30"/>
    </edge>
    <edge id=":n19_3" function="internal">
        <lane id=":n19_3_0" index="0" allow="ship" speed="8.00" length="75.99" width="34.69" shape="10250.49,23679.92 10243.35,23702.25 10232.62,23712.08 10218.33,23709.40 10200.46,23694.21"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" allow="ship" speed="8.00" length="31.11" width="50.00" shape="10822.40,3166.07 10814.23,3165.32 10807.06,3166.95 10800.89,3170.95 10795.72,3177.31"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10822.40,3166.07 10799.01,3141.66 10793.92,3121.32 10807.14,3105.05 10838.67,3092.85"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" allow="ship" speed="8.00" length="124.42" width="50.00" shape="10731.95,3137.83 10752.64,3112.38 10777.32,3096.39 10806.00,3089.88 10838.67,3092.85"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10731.95,3137.83 10762.69,3123.79 10783.57,3125.69 10794.58,3143.53 10795.72,3177.31"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="ship" speed="8.00" length="153.06" width="50.00" shape="5489.24,20458.98 5587.76,20341.84"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="5489.24,20458.98 5502.90,20428.06 5519.76,20415.61 5539.84,20421.63 5563.13,20446.13"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" allow="ship" speed="8.00" length="45.59" width="50.00" shape="5587.76,20416.84 5575.08,20418.67 5566.74,20424.16 5562.76,20433.31 5563.13,20446.13"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="5587.76,20416.84 5559.64,20398.09 5550.26,20379.34 5559.64,20360.59 5587.76,20341.84"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="ship" speed="8.00" length="95.90" width="50.00" shape="6503.70,25854.41 6505.30,25879.08 6501.20,25901.94 6491.40,25923.00 6475.89,25942.26"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6503.70,25854.41 6490.05,25885.33 6473.18,25897.78 6453.11,25891.76 6429.81,25867.26"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" allow="ship" speed="8.00" length="23.97" width="50.00" shape="6422.86,25889.22 6426.74,25884.41 6429.19,25879.14 6430.21,25873.43 6429.81,25867.26"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6422.86,25889.22 6456.01,25882.59 6475.89,25889.22 6482.52,25909.11 6475.89,25942.26"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="38354.48,20821.27 38382.60,20840.02 38391.98,20858.77 38382.60,20877.52 38354.48,20896.27"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="ship" speed="8.00" length="734.25" width="50.00" shape="29738.32,27350.72 29657.01,27267.79 29481.35,27088.50 29305.77,26909.15 29224.69,26826.01"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" allow="ship" speed="8.00" length="531.07" width="50.00" shape="29738.32,27350.72 29733.08,26819.67"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" allow="ship" speed="5.62" length="12.45" width="5.68" shape="29738.32,27350.72 29737.56,27346.95 29738.32,27344.69 29740.58,27343.94 29744.34,27344.69"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" allow="ship" speed="8.00" length="470.43" width="5.68" shape="29788.37,26876.33 29744.34,27344.69"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" allow="ship" speed="8.00" length="565.91" width="50.00" shape="29788.37,26876.33 29224.69,26826.01"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" allow="ship" speed="8.00" length="115.61" width="50.00" shape="29788.37,26876.33 29753.30,26882.89 29732.39,26875.64 29725.66,26854.56 29733.08,26819.67"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" allow="ship" speed="8.00" length="451.65" width="50.00" shape="29283.26,26779.16 29733.08,26819.67"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" allow="ship" speed="8.00" length="729.67" width="5.68" shape="29283.26,26779.16 29356.12,26868.68 29513.65,27062.06 29671.25,27255.38 29744.34,27344.69"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="29283.26,26779.16 29286.18,26812.84 29277.40,26831.87 29256.90,26836.26 29224.69,26826.01"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="ship" speed="8.00" length="95.23" width="23.47" shape="17521.81,24161.39 17426.59,24159.71"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" allow="ship" speed="8.00" length="215.37" width="50.00" shape="17521.81,24161.39 17511.75,24127.78 17491.18,24058.08 17470.89,23988.33 17461.73,23954.57"/>
    </edge>
    <edge id=":n24_2" function="internal">
        <lane id=":n24_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17521.81,24161.39 17530.70,24128.78 17545.52,24113.95 17566.28,24116.92 17592.96,24137.67"/>
    </edge>
    <edge id=":n24_3" function="internal">
        <lane id=":n24_3_0" index="0" allow="ship" speed="8.00" length="191.55" width="50.00" shape="17536.73,23954.57 17545.29,23984.62 17564.25,24046.22 17583.50,24107.76 17592.96,24137.67"/>
    </edge>
    <edge id=":n24_4" function="internal">
        <lane id=":n24_4_0" index="0" allow="ship" speed="8.00" length="232.85" width="23.47" shape="17536.73,23954.57 17519.84,23988.11 17482.50,24057.34 17444.75,24126.47 17426.59,24159.71"/>
    </edge>
    <edge id=":n24_5" function="internal">
        <lane id=":n24_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17536.73,23954.57 17517.98,23982.70 17499.23,23992.07 17480.48,23982.70 17461.73,23954.57"/>
    </edge>
    <edge id=":n24_6" function="internal">
        <lane id=":n24_6_0" index="0" allow="ship" speed="8.00" length="200.79" width="50.00" shape="17395.10,24143.97 17406.46,24113.19 17429.26,24049.47 17451.63,23985.65 17461.73,23954.57"/>
    </edge>
    <edge id=":n24_7" function="internal">
        <lane id=":n24_7_0" index="0" allow="ship" speed="8.00" length="197.95" width="50.00" shape="17395.10,24143.97 17592.96,24137.67"/>
    </edge>
    <edge id=":n24_8" function="internal">
        <lane id=":n24_8_0" index="0" allow="ship" speed="8.00" length="51.42" width="23.47" shape="17395.10,24143.97 17408.88,24136.09 17418.72,24136.09 17424.63,24143.97 17426.59,24159.71"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="ship" speed="8.00" length="374.34" width="50.00" shape="10749.70,28112.72 10485.00,27848.02"/>
    </edge>
    <edge id=":n25_1" function="internal">
        <lane id=":n25_1_0" index="0" allow="ship" speed="8.00" length="604.40" width="50.00" shape="10749.70,28112.72 10749.70,27508.32"/>
    </edge>
    <edge id=":n25_2" function="internal">
        <lane id=":n25_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10749.70,28112.72 10768.45,28084.60 10787.20,28075.22 10805.95,28084.60 10824.70,28112.72"/>
    </edge>
    <edge id=":n25_3" function="internal">
        <lane id=":n25_3_0" index="0" allow="ship" speed="8.00" length="604.40" width="50.00" shape="10824.70,27508.32 10824.70,28112.72"/>
    </edge>
    <edge id=":n25_4" function="internal">
        <lane id=":n25_4_0" index="0" allow="ship" speed="8.00" length="480.41" width="50.00" shape="10824.70,27508.32 10485.00,27848.02"/>
    </edge>
    <edge id=":n25_5" function="internal">
        <lane id=":n25_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10824.70,27508.32 10805.95,27536.45 10787.20,27545.82 10768.45,27536.45 10749.70,27508.32"/>
    </edge>
    <edge id=":n25_6" function="internal">
        <lane id=":n25_6_0" index="0" allow="ship" speed="8.00" length="374.34" width="50.00" shape="10485.00,27773.02 10749.70,27508.32"/>
    </edge>
    <edge id=":n25_7" function="internal">
        <lane id=":n25_7_0" index="0" allow="ship" speed="8.00" length="480.41" width="50.00" shape="10485.00,27773.02 10824.70,28112.72"/>
    </edge>
    <edge id=":n25_8" function="internal">
        <lane id=":n25_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10485.00,27773.02 10513.12,27791.77 10522.50,27810.52 10513.12,27829.27 10485.00,27848.02"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="ship" speed="8.00" length="228.72" width="23.47" shape="15874.46,34628.83 15851.71,34599.50 15804.85,34538.12 15758.06,34476.68 15735.49,34447.17"/>
    </edge>
    <edge id=":n26_1" function="internal">
        <lane id=":n26_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="15874.46,34628.83 15867.83,34595.69 15874.46,34575.80 15894.35,34569.17 15927.50,34575.80"/>
    </edge>
    <edge id=":n26_2" function="internal">
        <lane id=":n26_2_0" index="0" allow="ship" speed="8.00" length="223.75" width="50.00" shape="15762.54,34424.64 15789.16,34449.38 15844.89,34500.33 15900.68,34551.23 15927.50,34575.80"/>
    </edge>
    <edge id=":n26_3" function="internal">
        <lane id=":n26_3_0" index="0" allow="ship" speed="8.00" length="51.42" width="23.47" shape="15762.54,34424.64 15764.23,34440.41 15760.28,34449.43 15750.70,34451.68 15735.49,34447.17"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" allow="ship" speed="8.00" length="536.50" width="50.00" shape="22141.35,28063.29 21625.76,27914.93"/>
    </edge>
    <edge id=":n27_1" function="internal">
        <lane id=":n27_1_0" index="0" allow="ship" speed="8.00" length="38.12" width="17.40" shape="22141.35,28063.29 22131.56,28056.76 22128.30,28050.24 22131.56,28043.71 22141.35,28037.19"/>
    </edge>
    <edge id=":n27_2" function="internal">
        <lane id=":n27_2_0" index="0" allow="ship" speed="8.00" length="494.65" width="17.40" shape="21678.80,27861.89 22141.35,28037.19"/>
    </edge>
    <edge id=":n27_3" function="internal">
        <lane id=":n27_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="21678.80,27861.89 21685.43,27895.04 21678.80,27914.93 21658.91,27921.56 21625.76,27914.93"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="29451.46,23958.30 29480.81,23941.53 29501.77,23941.53 29514.35,23958.30 29518.55,23991.85"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" allow="ship" speed="8.00" length="479.10" width="50.00" shape="28719.47,26194.49 28246.67,26117.04"/>
    </edge>
    <edge id=":n29_1" function="internal">
        <lane id=":n29_1_0" index="0" allow="ship" speed="8.00" length="627.03" width="50.00" shape="28719.47,26194.49 28644.65,25571.93"/>
    </edge>
    <edge id=":n29_2" function="internal">
        <lane id=":n29_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="28719.47,26194.49 28716.54,26160.81 28725.33,26141.78 28745.82,26137.39 28778.03,26147.64"/>
    </edge>
    <edge id=":n29_3" function="internal">
        <lane id=":n29_3_0" index="0" allow="ship" speed="8.00" length="546.20" width="50.00" shape="28711.73,25605.47 28778.03,26147.64"/>
    </edge>
    <edge id=":n29_4" function="internal">
        <lane id=":n29_4_0" index="0" allow="ship" speed="8.00" length="691.37" width="50.00" shape="28711.73,25605.47 28638.71,25686.91 28479.94,25861.92 28320.79,26036.60 28246.67,26117.04"/>
    </edge>
    <edge id=":n29_5" function="internal">
        <lane id=":n29_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="28711.73,25605.47 28682.38,25622.24 28661.42,25622.24 28648.84,25605.47 28644.65,25571.93"/>
    </edge>
    <edge id=":n29_6" function="internal">
        <lane id=":n29_6_0" index="0" allow="ship" speed="8.00" length="651.67" width="50.00" shape="28206.11,26053.95 28276.09,25978.13 28426.12,25813.61 28575.78,25648.75 28644.65,25571.93"/>
    </edge>
    <edge id=":n29_7" function="internal">
        <lane id=":n29_7_0" index="0" allow="ship" speed="8.00" length="579.55" width="50.00" shape="28206.11,26053.95 28778.03,26147.64"/>
    </edge>
    <edge id=":n29_8" function="internal">
        <lane id=":n29_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="28206.11,26053.95 28239.91,26054.52 28257.93,26065.22 28260.19,26086.06 28246.67,26117.04"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" allow="ship" speed="8.00" length="187.22" width="50.00" shape="7052.24,8291.61 7118.09,8116.35"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7052.24,8291.61 7043.42,8258.98 7048.71,8238.70 7068.11,8230.76 7101.63,8235.17"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" allow="ship" speed="8.00" length="80.36" width="50.00" shape="7118.09,8191.35 7092.11,8194.09 7080.71,8202.31 7083.88,8216.00 7101.63,8235.17"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7118.09,8191.35 7089.96,8172.60 7080.59,8153.85 7089.96,8135.10 7118.09,8116.35"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" allow="ship" speed="8.00" length="496.38" width="50.00" shape="4865.28,27848.02 4368.91,27848.02"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" allow="ship" speed="8.00" length="307.08" width="50.00" shape="4865.28,27848.02 4747.77,27564.32"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4865.28,27848.02 4837.16,27829.27 4827.78,27810.52 4837.16,27791.77 4865.28,27773.02"/>
    </edge>
    <edge id=":n30_3" function="internal">
        <lane id=":n30_3_0" index="0" allow="ship" speed="8.00" length="168.50" width="50.00" shape="4800.80,27617.35 4865.28,27773.02"/>
    </edge>
    <edge id=":n30_4" function="internal">
        <lane id=":n30_4_0" index="0" allow="ship" speed="8.00" length="489.64" width="50.00" shape="4800.80,27617.35 4368.91,27848.02"/>
    </edge>
    <edge id=":n30_5" function="internal">
        <lane id=":n30_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4800.80,27617.35 4767.65,27623.98 4747.77,27617.35 4741.14,27597.46 4747.77,27564.32"/>
    </edge>
    <edge id=":n30_6" function="internal">
        <lane id=":n30_6_0" index="0" allow="ship" speed="8.00" length="432.54" width="50.00" shape="4368.91,27773.02 4747.77,27564.32"/>
    </edge>
    <edge id=":n30_7" function="internal">
        <lane id=":n30_7_0" index="0" allow="ship" speed="8.00" length="496.38" width="50.00" shape="4368.91,27773.02 4865.28,27773.02"/>
    </edge>
    <edge id=":n30_8" function="internal">
        <lane id=":n30_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4368.91,27773.02 4397.03,27791.77 4406.41,27810.52 4397.03,27829.27 4368.91,27848.02"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" allow="ship" speed="8.00" length="489.36" width="17.40" shape="25181.90,28397.31 24824.25,28063.29"/>
    </edge>
    <edge id=":n31_1" function="internal">
        <lane id=":n31_1_0" index="0" allow="ship" speed="8.00" length="602.96" width="50.00" shape="25181.90,28397.31 25421.56,27844.02"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" allow="ship" speed="8.00" length="84.30" width="38.48" shape="25181.90,28397.31 25193.70,28374.12 25207.19,28365.27 25222.36,28370.75 25239.22,28390.56"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" allow="ship" speed="8.00" length="532.36" width="38.48" shape="25462.11,27907.11 25239.22,28390.56"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" allow="ship" speed="8.00" length="656.71" width="17.40" shape="25462.11,27907.11 25361.38,27932.66 25143.48,27986.21 24925.44,28039.27 24824.25,28063.29"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="25462.11,27907.11 25428.32,27906.55 25410.29,27895.85 25408.04,27875.00 25421.56,27844.02"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" allow="ship" speed="8.00" length="627.77" width="50.00" shape="24824.25,28037.19 24919.10,28007.39 25123.20,27941.62 25327.16,27875.35 25421.56,27844.02"/>
    </edge>
    <edge id=":n31_7" function="internal">
        <lane id=":n31_7_0" index="0" allow="ship" speed="8.00" length="545.04" width="38.48" shape="24824.25,28037.19 25239.22,28390.56"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" allow="ship" speed="8.00" length="38.12" width="17.40" shape="24824.25,28037.19 24834.04,28043.71 24837.30,28050.24 24834.04,28056.76 24824.25,28063.29"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" allow="ship" speed="5.62" length="12.45" width="5.68" shape="32124.89,32362.10 32125.64,32365.87 32124.89,32368.13 32122.63,32368.88 32118.86,32368.13"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4075.16,27848.02 4047.04,27829.27 4037.66,27810.52 4047.04,27791.77 4075.16,27773.02"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" allow="ship" speed="8.00" length="426.50" width="50.00" shape="11089.40,28567.17 10742.34,28815.08"/>
    </edge>
    <edge id=":n34_1" function="internal">
        <lane id=":n34_1_0" index="0" allow="ship" speed="8.00" length="480.41" width="50.00" shape="11089.40,28567.17 10749.70,28227.47"/>
    </edge>
    <edge id=":n34_2" function="internal">
        <lane id=":n34_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11089.40,28567.17 11061.27,28548.42 11051.90,28529.67 11061.27,28510.92 11089.40,28492.17"/>
    </edge>
    <edge id=":n34_3" function="internal">
        <lane id=":n34_3_0" index="0" allow="ship" speed="8.00" length="374.34" width="50.00" shape="10824.70,28227.47 11089.40,28492.17"/>
    </edge>
    <edge id=":n34_4" function="internal">
        <lane id=":n34_4_0" index="0" allow="ship" speed="8.00" length="593.35" width="50.00" shape="10824.70,28227.47 10812.03,28320.72 10784.05,28521.35 10755.81,28721.94 10742.34,28815.08"/>
    </edge>
    <edge id=":n34_5" function="internal">
        <lane id=":n34_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10824.70,28227.47 10805.95,28255.59 10787.20,28264.97 10768.45,28255.59 10749.70,28227.47"/>
    </edge>
    <edge id=":n34_6" function="internal">
        <lane id=":n34_6_0" index="0" allow="ship" speed="8.00" length="571.97" width="50.00" shape="10670.39,28793.91 10683.38,28704.09 10710.57,28510.77 10737.50,28317.41 10749.70,28227.47"/>
    </edge>
    <edge id=":n34_7" function="internal">
        <lane id=":n34_7_0" index="0" allow="ship" speed="8.00" length="516.35" width="50.00" shape="10670.39,28793.91 11089.40,28492.17"/>
    </edge>
    <edge id=":n34_8" function="internal">
        <lane id=":n34_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10670.39,28793.91 10696.31,28772.22 10716.95,28768.52 10732.29,28782.80 10742.34,28815.08"/>
    </edge>
    <edge id=":n35_0" function="internal">
        <lane id=":n35_0_0" index="0" allow="ship" speed="8.00" length="84.30" width="38.48" shape="24957.79,34992.86 24950.94,35017.96 24939.54,35029.37 24923.57,35027.08 24903.03,35011.11"/>
    </edge>
    <edge id=":n36_0" function="internal">
        <lane id=":n36_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12704.92,28492.17 12733.05,28510.92 12742.42,28529.67 12733.05,28548.42 12704.92,28567.17"/>
    </edge>
    <edge id=":n37_0" function="internal">
        <lane id=":n37_0_0" index="0" allow="ship" speed="8.00" length="5.60" width="50.00" shape="9626.58,32608.68 9626.12,32610.28 9625.86,32611.39 9625.72,32612.52 9625.61,32614.18"/>
    </edge>
    <edge id=":n37_1" function="internal">
        <lane id=":n37_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9626.58,32608.68 9600.65,32630.37 9580.02,32634.08 9564.68,32619.79 9554.62,32587.52"/>
    </edge>
    <edge id=":n37_2" function="internal">
        <lane id=":n37_2_0" index="0" allow="ship" speed="8.00" length="22.34" width="50.00" shape="9550.75,32609.50 9551.29,32604.63 9552.28,32598.44 9553.47,32592.28 9554.62,32587.52"/>
    </edge>
    <edge id=":n37_3" function="internal">
        <lane id=":n37_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9550.75,32609.50 9571.22,32582.60 9590.52,32574.41 9608.65,32584.94 9625.61,32614.18"/>
    </edge>
    <edge id=":n38_0" function="internal">
        <lane id=":n38_0_0" index="0" allow="ship" speed="8.00" length="450.75" width="50.00" shape="9311.40,36662.58 9325.59,36212.05"/>
    </edge>
    <edge id=":n38_1" function="internal">
        <lane id=":n38_1_0" index="0" allow="ship" speed="8.00" length="370.27" width="50.00" shape="9311.40,36662.58 9575.23,36402.78"/>
    </edge>
    <edge id=":n38_2" function="internal">
        <lane id=":n38_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9311.40,36662.58 9330.15,36634.46 9348.90,36625.08 9367.65,36634.46 9386.40,36662.58"/>
    </edge>
    <edge id=":n38_3" function="internal">
        <lane id=":n38_3_0" index="0" allow="ship" speed="8.00" length="264.21" width="50.00" shape="9575.23,36477.78 9386.40,36662.58"/>
    </edge>
    <edge id=":n38_4" function="internal">
        <lane id=":n38_4_0" index="0" allow="ship" speed="8.00" length="364.59" width="50.00" shape="9575.23,36477.78 9325.59,36212.05"/>
    </edge>
    <edge id=":n38_5" function="internal">
        <lane id=":n38_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9575.23,36477.78 9547.11,36459.03 9537.73,36440.28 9547.11,36421.53 9575.23,36402.78"/>
    </edge>
    <edge id=":n38_6" function="internal">
        <lane id=":n38_6_0" index="0" allow="ship" speed="8.00" length="255.27" width="50.00" shape="9400.45,36216.73 9575.23,36402.78"/>
    </edge>
    <edge id=":n38_7" function="internal">
        <lane id=":n38_7_0" index="0" allow="ship" speed="8.00" length="446.07" width="50.00" shape="9400.45,36216.73 9386.40,36662.58"/>
    </edge>
    <edge id=":n38_8" function="internal">
        <lane id=":n38_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9400.45,36216.73 9379.98,36243.63 9360.68,36251.82 9342.55,36241.29 9325.59,36212.05"/>
    </edge>
    <edge id=":n39_0" function="internal">
        <lane id=":n39_0_0" index="0" allow="ship" speed="8.00" length="182.62" width="50.00" shape="13488.00,36557.25 13461.53,36543.34 13406.36,36516.19 13350.92,36489.70 13323.63,36477.78"/>
    </edge>
    <edge id=":n39_1" function="internal">
        <lane id=":n39_1_0" index="0" allow="ship" speed="8.00" length="267.55" width="20.44" shape="13488.00,36557.25 13510.12,36290.62"/>
    </edge>
    <edge id=":n39_2" function="internal">
        <lane id=":n39_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13488.00,36557.25 13481.37,36524.10 13488.00,36504.21 13507.89,36497.59 13541.03,36504.21"/>
    </edge>
    <edge id=":n39_3" function="internal">
        <lane id=":n39_3_0" index="0" allow="ship" speed="8.00" length="196.10" width="50.00" shape="13535.24,36308.20 13541.03,36504.21"/>
    </edge>
    <edge id=":n39_4" function="internal">
        <lane id=":n39_4_0" index="0" allow="ship" speed="8.00" length="271.18" width="50.00" shape="13535.24,36308.20 13323.63,36477.78"/>
    </edge>
    <edge id=":n39_5" function="internal">
        <lane id=":n39_5_0" index="0" allow="ship" speed="8.00" length="44.78" width="20.44" shape="13535.24,36308.20 13522.36,36313.22 13513.89,36311.97 13509.80,36304.43 13510.12,36290.62"/>
    </edge>
    <edge id=":n39_6" function="internal">
        <lane id=":n39_6_0" index="0" allow="ship" speed="8.00" length="217.62" width="20.44" shape="13323.63,36402.78 13510.12,36290.62"/>
    </edge>
    <edge id=":n39_7" function="internal">
        <lane id=":n39_7_0" index="0" allow="ship" speed="8.00" length="239.94" width="50.00" shape="13323.63,36402.78 13359.21,36418.13 13432.88,36452.17 13506.28,36486.87 13541.03,36504.21"/>
    </edge>
    <edge id=":n39_8" function="internal">
        <lane id=":n39_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13323.63,36402.78 13351.75,36421.53 13361.13,36440.28 13351.75,36459.03 13323.63,36477.78"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" allow="ship" speed="8.00" length="50.94" width="50.00" shape="13944.03,8387.76 13939.96,8396.17 13932.03,8410.22 13923.70,8424.03 13918.39,8431.71"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13944.03,8387.76 13918.44,8409.85 13897.86,8413.86 13882.30,8399.81 13871.77,8367.69"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" allow="ship" speed="8.00" length="12.89" width="50.00" shape="13865.36,8378.68 13867.66,8376.15 13869.39,8373.67 13870.70,8370.94 13871.77,8367.69"/>
    </edge>
    <edge id=":n4_3" function="internal">
        <lane id=":n4_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13865.36,8378.68 13898.50,8372.05 13918.39,8378.68 13925.02,8398.57 13918.39,8431.71"/>
    </edge>
    <edge id=":n40_0" function="internal">
        <lane id=":n40_0_0" index="0" allow="ship" speed="8.00" length="264.74" width="50.00" shape="16253.04,34767.85 16210.24,34764.58 16120.68,34757.14 16031.40,34749.04 15989.42,34743.79"/>
    </edge>
    <edge id=":n40_1" function="internal">
        <lane id=":n40_1_0" index="0" allow="ship" speed="6.43" length="16.28" width="7.43" shape="16253.04,34767.85 16248.86,34765.06 16247.46,34762.27 16248.86,34759.49 16253.04,34756.70"/>
    </edge>
    <edge id=":n40_2" function="internal">
        <lane id=":n40_2_0" index="0" allow="ship" speed="8.00" length="220.70" width="7.43" shape="16042.46,34690.76 16076.15,34702.55 16147.20,34725.05 16218.52,34746.89 16253.04,34756.70"/>
    </edge>
    <edge id=":n40_3" function="internal">
        <lane id=":n40_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16042.46,34690.76 16049.09,34723.90 16042.46,34743.79 16022.57,34750.42 15989.42,34743.79"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" allow="ship" speed="6.43" length="16.28" width="7.43" shape="16540.37,34756.70 16544.55,34759.49 16545.94,34762.27 16544.55,34765.06 16540.37,34767.85"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" allow="ship" speed="8.00" length="302.84" width="50.00" shape="9378.11,37125.91 9126.60,36957.21"/>
    </edge>
    <edge id=":n42_1" function="internal">
        <lane id=":n42_1_0" index="0" allow="ship" speed="8.00" length="433.66" width="50.00" shape="9378.11,37125.91 9367.02,37057.65 9344.16,36911.75 9321.60,36765.81 9311.40,36697.41"/>
    </edge>
    <edge id=":n42_2" function="internal">
        <lane id=":n42_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9378.11,37125.91 9387.00,37093.29 9401.82,37078.47 9422.58,37081.44 9449.26,37102.19"/>
    </edge>
    <edge id=":n42_3" function="internal">
        <lane id=":n42_3_0" index="0" allow="ship" speed="8.00" length="409.63" width="50.00" shape="9386.40,36697.41 9396.00,36762.10 9417.24,36899.90 9438.77,37037.64 9449.26,37102.19"/>
    </edge>
    <edge id=":n42_4" function="internal">
        <lane id=":n42_4_0" index="0" allow="ship" speed="8.00" length="367.41" width="50.00" shape="9386.40,36697.41 9126.60,36957.21"/>
    </edge>
    <edge id=":n42_5" function="internal">
        <lane id=":n42_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9386.40,36697.41 9367.65,36725.54 9348.90,36734.91 9330.15,36725.54 9311.40,36697.41"/>
    </edge>
    <edge id=":n42_6" function="internal">
        <lane id=":n42_6_0" index="0" allow="ship" speed="8.00" length="261.35" width="50.00" shape="9126.60,36882.21 9311.40,36697.41"/>
    </edge>
    <edge id=":n42_7" function="internal">
        <lane id=":n42_7_0" index="0" allow="ship" speed="8.00" length="390.51" width="50.00" shape="9126.60,36882.21 9449.26,37102.19"/>
    </edge>
    <edge id=":n42_8" function="internal">
        <lane id=":n42_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9126.60,36882.21 9154.73,36900.96 9164.10,36919.71 9154.73,36938.46 9126.60,36957.21"/>
    </edge>
    <edge id=":n43_0" function="internal">
        <lane id=":n43_0_0" index="0" allow="ship" speed="8.00" length="32.07" width="50.00" shape="13656.08,36718.07 13650.63,36714.70 13642.74,36709.19 13635.02,36703.44 13630.09,36699.34"/>
    </edge>
    <edge id=":n43_1" function="internal">
        <lane id=":n43_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13656.08,36718.07 13639.31,36688.72 13639.31,36667.76 13656.08,36655.18 13689.62,36650.99"/>
    </edge>
    <edge id=":n43_2" function="internal">
        <lane id=":n43_2_0" index="0" allow="ship" speed="8.00" length="8.07" width="50.00" shape="13683.13,36646.31 13684.83,36647.98 13686.09,36649.04 13687.50,36649.90 13689.62,36650.99"/>
    </edge>
    <edge id=":n43_3" function="internal">
        <lane id=":n43_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13683.13,36646.31 13689.76,36679.45 13683.13,36699.34 13663.24,36705.97 13630.09,36699.34"/>
    </edge>
    <edge id=":n44_0" function="internal">
        <lane id=":n44_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14639.41,37125.89 14656.19,37155.23 14656.19,37176.20 14639.41,37188.78 14605.87,37192.97"/>
    </edge>
    <edge id=":n45_0" function="internal">
        <lane id=":n45_0_0" index="0" allow="ship" speed="8.00" length="43.07" width="19.66" shape="0.00,36934.46 -11.06,36927.08 -14.75,36919.71 -11.06,36912.34 -0.00,36904.97"/>
    </edge>
    <edge id=":n46_0" function="internal">
        <lane id=":n46_0_0" index="0" allow="ship" speed="8.00" length="7.72" width="19.66" shape="236.49,36937.34 234.97,36936.08 233.31,36935.18 231.50,36934.64 229.54,36934.46"/>
    </edge>
    <edge id=":n46_1" function="internal">
        <lane id=":n46_1_0" index="0" allow="ship" speed="8.00" length="43.07" width="19.66" shape="236.49,36937.34 233.88,36924.30 236.49,36916.48 244.31,36913.88 257.34,36916.48"/>
    </edge>
    <edge id=":n46_2" function="internal">
        <lane id=":n46_2_0" index="0" allow="ship" speed="8.00" length="30.89" width="19.66" shape="229.54,36904.97 237.38,36905.68 244.63,36907.84 251.28,36911.44 257.34,36916.48"/>
    </edge>
    <edge id=":n46_3" function="internal">
        <lane id=":n46_3_0" index="0" allow="ship" speed="8.00" length="43.07" width="19.66" shape="229.54,36904.97 240.60,36912.34 244.28,36919.71 240.60,36927.08 229.54,36934.46"/>
    </edge>
    <edge id=":n47_0" function="internal">
        <lane id=":n47_0_0" index="0" allow="ship" speed="8.00" length="229.31" width="19.66" shape="549.03,37255.23 522.90,37228.75 469.11,37173.06 415.42,37117.26 389.58,37090.43"/>
    </edge>
    <edge id=":n47_1" function="internal">
        <lane id=":n47_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="549.03,37255.23 537.04,37223.62 540.31,37202.91 558.84,37193.11 592.63,37194.20"/>
    </edge>
    <edge id=":n47_2" function="internal">
        <lane id=":n47_2_0" index="0" allow="ship" speed="8.00" length="220.73" width="50.00" shape="410.44,37069.58 439.82,37090.13 501.33,37132.12 562.94,37174.00 592.63,37194.20"/>
    </edge>
    <edge id=":n47_3" function="internal">
        <lane id=":n47_3_0" index="0" allow="ship" speed="8.00" length="43.07" width="19.66" shape="410.44,37069.58 413.04,37082.61 410.44,37090.43 402.62,37093.04 389.58,37090.43"/>
    </edge>
    <edge id=":n48_0" function="internal">
        <lane id=":n48_0_0" index="0" allow="ship" speed="8.00" length="8.07" width="50.00" shape="6482.46,36957.21 6480.07,36957.23 6478.43,36957.38 6476.83,36957.76 6474.55,36958.49"/>
    </edge>
    <edge id=":n48_1" function="internal">
        <lane id=":n48_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6482.46,36957.21 6454.34,36938.46 6444.96,36919.71 6454.34,36900.96 6482.46,36882.21"/>
    </edge>
    <edge id=":n48_2" function="internal">
        <lane id=":n48_2_0" index="0" allow="ship" speed="8.00" length="32.07" width="50.00" shape="6450.84,36887.34 6457.08,36885.87 6466.55,36884.18 6476.08,36882.79 6482.46,36882.21"/>
    </edge>
    <edge id=":n48_3" function="internal">
        <lane id=":n48_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6450.84,36887.34 6483.45,36896.24 6498.27,36911.06 6495.31,36931.81 6474.55,36958.49"/>
    </edge>
    <edge id=":n49_0" function="internal">
        <lane id=":n49_0_0" index="0" allow="ship" speed="8.00" length="6.67" width="50.00" shape="10032.92,41010.44 10032.52,41008.50 10032.16,41007.19 10031.64,41005.93 10030.77,41004.16"/>
    </edge>
    <edge id=":n49_1" function="internal">
        <lane id=":n49_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10032.92,41010.44 10045.79,40979.18 10062.34,40966.31 10082.56,40971.83 10106.46,40995.73"/>
    </edge>
    <edge id=":n49_2" function="internal">
        <lane id=":n49_2_0" index="0" allow="ship" speed="8.00" length="26.57" width="50.00" shape="10097.85,40970.62 10100.00,40975.74 10102.63,40983.01 10105.02,40990.36 10106.46,40995.73"/>
    </edge>
    <edge id=":n49_3" function="internal">
        <lane id=":n49_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10097.85,40970.62 10093.66,41004.16 10081.08,41020.93 10060.11,41020.93 10030.77,41004.16"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" allow="ship" speed="8.00" length="685.62" width="50.00" shape="11067.19,11282.91 11003.17,11370.53 10865.60,11560.18 10728.27,11750.01 10664.98,11838.16"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" allow="ship" speed="8.00" length="574.78" width="50.00" shape="11067.19,11282.91 10492.73,11302.04"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11067.19,11282.91 11034.05,11289.54 11014.16,11282.91 11007.53,11263.02 11014.16,11229.88"/>
    </edge>
    <edge id=":n5_3" function="internal">
        <lane id=":n5_3_0" index="0" allow="ship" speed="8.00" length="472.31" width="50.00" shape="10542.11,11245.59 11014.16,11229.88"/>
    </edge>
    <edge id=":n5_4" function="internal">
        <lane id=":n5_4_0" index="0" allow="ship" speed="8.00" length="605.17" width="50.00" shape="10542.11,11245.59 10664.98,11838.16"/>
    </edge>
    <edge id=":n5_5" function="internal">
        <lane id=":n5_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10542.11,11245.59 10550.93,11278.22 10545.64,11298.51 10526.24,11306.45 10492.73,11302.04"/>
    </edge>
    <edge id=":n5_6" function="internal">
        <lane id=":n5_6_0" index="0" allow="ship" speed="8.00" length="513.47" width="50.00" shape="10597.90,11804.62 10492.73,11302.04"/>
    </edge>
    <edge id=":n5_7" function="internal">
        <lane id=":n5_7_0" index="0" allow="ship" speed="8.00" length="709.65" width="50.00" shape="10597.90,11804.62 10663.38,11713.42 10805.54,11516.90 10947.94,11320.54 11014.16,11229.88"/>
    </edge>
    <edge id=":n5_8" function="internal">
        <lane id=":n5_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10597.90,11804.62 10627.25,11787.85 10648.21,11787.85 10660.79,11804.62 10664.98,11838.16"/>
    </edge>
    <edge id=":n50_0" function="internal">
        <lane id=":n50_0_0" index="0" allow="ship" speed="8.00" length="496.01" width="50.00" shape="11200.84,44898.62 10720.98,44773.11"/>
    </edge>
    <edge id=":n50_1" function="internal">
        <lane id=":n50_1_0" index="0" allow="ship" speed="8.00" length="708.75" width="50.00" shape="11200.84,44898.62 11151.12,44798.12 11044.47,44580.61 10938.09,44362.98 10889.20,44262.06"/>
    </edge>
    <edge id=":n50_2" function="internal">
        <lane id=":n50_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="11200.84,44898.62 11199.75,44864.84 11209.56,44846.31 11230.27,44843.04 11261.87,44855.03"/>
    </edge>
    <edge id=":n50_3" function="internal">
        <lane id=":n50_3_0" index="0" allow="ship" speed="8.00" length="684.21" width="50.00" shape="10961.04,44240.51 11008.24,44337.98 11110.90,44548.04 11213.84,44757.97 11261.87,44855.03"/>
    </edge>
    <edge id=":n50_4" function="internal">
        <lane id=":n50_4_0" index="0" allow="ship" speed="8.00" length="584.20" width="50.00" shape="10961.04,44240.51 10720.98,44773.11"/>
    </edge>
    <edge id=":n50_5" function="internal">
        <lane id=":n50_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10961.04,44240.51 10951.16,44272.84 10935.89,44287.21 10915.24,44283.62 10889.20,44262.06"/>
    </edge>
    <edge id=":n50_6" function="internal">
        <lane id=":n50_6_0" index="0" allow="ship" speed="8.00" length="485.86" width="50.00" shape="10689.55,44705.01 10889.20,44262.06"/>
    </edge>
    <edge id=":n50_7" function="internal">
        <lane id=":n50_7_0" index="0" allow="ship" speed="8.00" length="591.66" width="50.00" shape="10689.55,44705.01 11261.87,44855.03"/>
    </edge>
    <edge id=":n50_8" function="internal">
        <lane id=":n50_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10689.55,44705.01 10722.94,44710.25 10739.31,44723.35 10738.65,44744.30 10720.98,44773.11"/>
    </edge>
    <edge id=":n51_0" function="internal">
        <lane id=":n51_0_0" index="0" allow="ship" speed="8.00" length="25.83" width="11.79" shape="28999.32,42439.42 28997.76,42431.60 28999.32,42426.91 29004.01,42425.35 29011.83,42426.91"/>
    </edge>
    <edge id=":n52_0" function="internal">
        <lane id=":n52_0_0" index="0" allow="ship" speed="8.00" length="210.92" width="6.34" shape="28399.99,46121.46 28189.37,46132.68"/>
    </edge>
    <edge id=":n52_1" function="internal">
        <lane id=":n52_1_0" index="0" allow="ship" speed="8.00" length="229.81" width="11.79" shape="28399.99,46121.46 28341.37,45899.25"/>
    </edge>
    <edge id=":n52_2" function="internal">
        <lane id=":n52_2_0" index="0" allow="ship" speed="6.62" length="17.26" width="7.88" shape="28399.99,46121.46 28398.22,46116.44 28398.81,46113.19 28401.76,46111.71 28407.08,46112.00"/>
    </edge>
    <edge id=":n52_3" function="internal">
        <lane id=":n52_3_0" index="0" allow="ship" speed="8.00" length="210.84" width="7.88" shape="28357.18,45907.16 28407.08,46112.00"/>
    </edge>
    <edge id=":n52_4" function="internal">
        <lane id=":n52_4_0" index="0" allow="ship" speed="8.00" length="281.12" width="6.34" shape="28357.18,45907.16 28330.52,45943.79 28273.76,46020.27 28216.77,46096.58 28189.37,46132.68"/>
    </edge>
    <edge id=":n52_5" function="internal">
        <lane id=":n52_5_0" index="0" allow="ship" speed="8.00" length="25.83" width="11.79" shape="28357.18,45907.16 28350.26,45911.11 28345.32,45911.11 28342.35,45907.16 28341.37,45899.25"/>
    </edge>
    <edge id=":n52_6" function="internal">
        <lane id=":n52_6_0" index="0" allow="ship" speed="8.00" length="276.75" width="11.79" shape="28182.64,46125.96 28208.62,46089.67 28262.49,46012.96 28316.12,45936.06 28341.37,45899.25"/>
    </edge>
    <edge id=":n52_7" function="internal">
        <lane id=":n52_7_0" index="0" allow="ship" speed="8.00" length="224.87" width="7.88" shape="28182.64,46125.96 28407.08,46112.00"/>
    </edge>
    <edge id=":n52_8" function="internal">
        <lane id=":n52_8_0" index="0" allow="ship" speed="5.94" length="13.89" width="6.34" shape="28182.64,46125.96 28186.85,46125.12 28189.37,46125.96 28190.21,46128.48 28189.37,46132.68"/>
    </edge>
    <edge id=":n53_0" function="internal">
        <lane id=":n53_0_0" index="0" allow="ship" speed="8.00" length="66.18" width="30.21" shape="14839.70,43631.74 14851.03,43614.75 14862.36,43609.09 14873.69,43614.75 14885.02,43631.74"/>
    </edge>
    <edge id=":n54_0" function="internal">
        <lane id=":n54_0_0" index="0" allow="ship" speed="8.00" length="191.32" width="50.00" shape="14982.35,43821.55 14958.53,43841.76 14910.23,43884.31 14862.10,43927.10 14838.81,43948.04"/>
    </edge>
    <edge id=":n54_1" function="internal">
        <lane id=":n54_1_0" index="0" allow="ship" speed="8.00" length="163.85" width="30.21" shape="14982.35,43821.55 14839.70,43740.93"/>
    </edge>
    <edge id=":n54_2" function="internal">
        <lane id=":n54_2_0" index="0" allow="ship" speed="8.00" length="26.35" width="12.03" shape="14982.35,43821.55 14974.28,43820.54 14970.24,43817.52 14970.24,43812.48 14974.28,43805.42"/>
    </edge>
    <edge id=":n54_3" function="internal">
        <lane id=":n54_3_0" index="0" allow="ship" speed="8.00" length="110.11" width="12.03" shape="14885.02,43740.93 14974.28,43805.42"/>
    </edge>
    <edge id=":n54_4" function="internal">
        <lane id=":n54_4_0" index="0" allow="ship" speed="8.00" length="212.24" width="50.00" shape="14885.02,43740.93 14878.29,43774.91 14863.24,43845.04 14847.52,43914.89 14838.81,43948.04"/>
    </edge>
    <edge id=":n54_5" function="internal">
        <lane id=":n54_5_0" index="0" allow="ship" speed="8.00" length="66.18" width="30.21" shape="14885.02,43740.93 14873.69,43757.93 14862.36,43763.59 14851.03,43757.93 14839.70,43740.93"/>
    </edge>
    <edge id=":n54_6" function="internal">
        <lane id=":n54_6_0" index="0" allow="ship" speed="8.00" length="163.24" width="30.21" shape="14785.78,43895.01 14839.70,43740.93"/>
    </edge>
    <edge id=":n54_7" function="internal">
        <lane id=":n54_7_0" index="0" allow="ship" speed="8.00" length="208.72" width="12.03" shape="14785.78,43895.01 14816.09,43879.83 14879.68,43849.73 14943.43,43819.86 14974.28,43805.42"/>
    </edge>
    <edge id=":n54_8" function="internal">
        <lane id=":n54_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14785.78,43895.01 14818.92,43888.38 14838.81,43895.01 14845.44,43914.90 14838.81,43948.04"/>
    </edge>
    <edge id=":n55_0" function="internal">
        <lane id=":n55_0_0" index="0" allow="ship" speed="8.00" length="26.35" width="12.03" shape="15337.76,43623.68 15345.83,43624.68 15349.86,43627.71 15349.86,43632.75 15345.83,43639.81"/>
    </edge>
    <edge id=":n56_0" function="internal">
        <lane id=":n56_0_0" index="0" allow="ship" speed="8.00" length="363.96" width="50.00" shape="14590.51,44564.98 14227.84,44595.58"/>
    </edge>
    <edge id=":n56_1" function="internal">
        <lane id=":n56_1_0" index="0" allow="ship" speed="8.00" length="450.47" width="50.00" shape="14590.51,44564.98 14565.60,44115.19"/>
    </edge>
    <edge id=":n56_2" function="internal">
        <lane id=":n56_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14590.51,44564.98 14580.26,44532.77 14584.65,44512.27 14603.68,44503.48 14637.36,44506.41"/>
    </edge>
    <edge id=":n56_3" function="internal">
        <lane id=":n56_3_0" index="0" allow="ship" speed="8.00" length="338.70" width="50.00" shape="14618.63,44168.22 14637.36,44506.41"/>
    </edge>
    <edge id=":n56_4" function="internal">
        <lane id=":n56_4_0" index="0" allow="ship" speed="8.00" length="579.09" width="50.00" shape="14618.63,44168.22 14556.53,44235.95 14423.11,44381.79 14289.75,44527.68 14227.84,44595.58"/>
    </edge>
    <edge id=":n56_5" function="internal">
        <lane id=":n56_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14618.63,44168.22 14585.48,44174.85 14565.60,44168.22 14558.97,44148.34 14565.60,44115.19"/>
    </edge>
    <edge id=":n56_6" function="internal">
        <lane id=":n56_6_0" index="0" allow="ship" speed="8.00" length="585.89" width="50.00" shape="14170.22,44547.57 14232.85,44478.88 14367.78,44331.26 14502.78,44183.70 14565.60,44115.19"/>
    </edge>
    <edge id=":n56_7" function="internal">
        <lane id=":n56_7_0" index="0" allow="ship" speed="8.00" length="468.95" width="50.00" shape="14170.22,44547.57 14637.36,44506.41"/>
    </edge>
    <edge id=":n56_8" function="internal">
        <lane id=":n56_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14170.22,44547.57 14202.63,44537.96 14223.03,44542.76 14231.44,44561.97 14227.84,44595.58"/>
    </edge>
    <edge id=":n57_0" function="internal">
        <lane id=":n57_0_0" index="0" allow="ship" speed="8.00" length="636.16" width="50.00" shape="12187.99,46607.24 12157.39,46511.27 12089.87,46304.69 12021.79,46098.29 11989.56,46002.83"/>
    </edge>
    <edge id=":n57_1" function="internal">
        <lane id=":n57_1_0" index="0" allow="ship" speed="8.00" length="628.16" width="50.00" shape="12187.99,46607.24 12524.81,46077.03"/>
    </edge>
    <edge id=":n57_2" function="internal">
        <lane id=":n57_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12187.99,46607.24 12206.74,46579.12 12225.49,46569.74 12244.24,46579.12 12262.99,46607.24"/>
    </edge>
    <edge id=":n57_3" function="internal">
        <lane id=":n57_3_0" index="0" allow="ship" speed="8.00" length="549.30" width="50.00" shape="12558.36,46144.11 12262.99,46607.24"/>
    </edge>
    <edge id=":n57_4" function="internal">
        <lane id=":n57_4_0" index="0" allow="ship" speed="8.00" length="586.08" width="50.00" shape="12558.36,46144.11 11989.56,46002.83"/>
    </edge>
    <edge id=":n57_5" function="internal">
        <lane id=":n57_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12558.36,46144.11 12524.81,46139.92 12508.04,46127.34 12508.04,46106.37 12524.81,46077.03"/>
    </edge>
    <edge id=":n57_6" function="internal">
        <lane id=":n57_6_0" index="0" allow="ship" speed="8.00" length="488.63" width="50.00" shape="12050.59,45959.24 12524.81,46077.03"/>
    </edge>
    <edge id=":n57_7" function="internal">
        <lane id=":n57_7_0" index="0" allow="ship" speed="8.00" length="681.93" width="50.00" shape="12050.59,45959.24 12085.00,46061.50 12157.88,46282.89 12230.21,46504.45 12262.99,46607.24"/>
    </edge>
    <edge id=":n57_8" function="internal">
        <lane id=":n57_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12050.59,45959.24 12051.68,45993.02 12041.87,46011.55 12021.17,46014.82 11989.56,46002.83"/>
    </edge>
    <edge id=":n58_0" function="internal">
        <lane id=":n58_0_0" index="0" allow="ship" speed="8.00" length="619.87" width="50.00" shape="20016.38,49045.39 19927.45,49003.57 19736.14,48912.85 19545.03,48821.81 19456.66,48779.01"/>
    </edge>
    <edge id=":n58_1" function="internal">
        <lane id=":n58_1_0" index="0" allow="ship" speed="8.00" length="55.42" width="25.30" shape="20016.38,49045.39 20005.87,49031.89 20004.37,49021.39 20011.87,49013.89 20028.38,49009.39"/>
    </edge>
    <edge id=":n58_2" function="internal">
        <lane id=":n58_2_0" index="0" allow="ship" speed="8.00" length="595.60" width="25.30" shape="19506.28,48722.78 19588.77,48768.73 19766.95,48866.73 19945.32,48964.40 20028.38,49009.39"/>
    </edge>
    <edge id=":n58_3" function="internal">
        <lane id=":n58_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="19506.28,48722.78 19514.96,48755.44 19509.59,48775.71 19490.15,48783.56 19456.66,48779.01"/>
    </edge>
    <edge id=":n59_0" function="internal">
        <lane id=":n59_0_0" index="0" allow="ship" speed="8.00" length="153.25" width="50.00" shape="7896.22,46096.69 7887.04,46056.10 7892.58,46021.53 7912.84,45992.97 7947.81,45970.43"/>
    </edge>
    <edge id=":n59_1" function="internal">
        <lane id=":n59_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7896.22,46096.69 7903.77,46063.74 7917.98,46048.33 7938.84,46050.44 7966.34,46070.09"/>
    </edge>
    <edge id=":n59_2" function="internal">
        <lane id=":n59_2_0" index="0" allow="ship" speed="8.00" length="38.31" width="50.00" shape="7979.24,46038.53 7970.50,46044.16 7965.43,46051.30 7964.05,46059.94 7966.34,46070.09"/>
    </edge>
    <edge id=":n59_3" function="internal">
        <lane id=":n59_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7979.24,46038.53 7945.85,46033.29 7929.48,46020.19 7930.13,45999.24 7947.81,45970.43"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" allow="ship" speed="8.00" length="261.35" width="50.00" shape="9790.83,13889.61 9606.03,13704.81"/>
    </edge>
    <edge id=":n6_1" function="internal">
        <lane id=":n6_1_0" index="0" allow="ship" speed="8.00" length="433.66" width="50.00" shape="9790.83,13889.61 9801.03,13821.22 9823.59,13675.27 9846.45,13529.37 9857.54,13461.12"/>
    </edge>
    <edge id=":n6_2" function="internal">
        <lane id=":n6_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9790.83,13889.61 9809.58,13861.48 9828.33,13852.11 9847.08,13861.48 9865.83,13889.61"/>
    </edge>
    <edge id=":n6_3" function="internal">
        <lane id=":n6_3_0" index="0" allow="ship" speed="8.00" length="409.63" width="50.00" shape="9928.69,13484.83 9918.20,13549.38 9896.67,13687.12 9875.43,13824.92 9865.83,13889.61"/>
    </edge>
    <edge id=":n6_4" function="internal">
        <lane id=":n6_4_0" index="0" allow="ship" speed="8.00" length="390.51" width="50.00" shape="9928.69,13484.83 9606.03,13704.81"/>
    </edge>
    <edge id=":n6_5" function="internal">
        <lane id=":n6_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9928.69,13484.83 9902.01,13505.59 9881.25,13508.55 9866.43,13493.73 9857.54,13461.12"/>
    </edge>
    <edge id=":n6_6" function="internal">
        <lane id=":n6_6_0" index="0" allow="ship" speed="8.00" length="302.84" width="50.00" shape="9606.03,13629.81 9857.54,13461.12"/>
    </edge>
    <edge id=":n6_7" function="internal">
        <lane id=":n6_7_0" index="0" allow="ship" speed="8.00" length="367.41" width="50.00" shape="9606.03,13629.81 9865.83,13889.61"/>
    </edge>
    <edge id=":n6_8" function="internal">
        <lane id=":n6_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9606.03,13629.81 9634.16,13648.56 9643.53,13667.31 9634.16,13686.06 9606.03,13704.81"/>
    </edge>
    <edge id=":n60_0" function="internal">
        <lane id=":n60_0_0" index="0" allow="ship" speed="8.00" length="770.58" width="50.00" shape="10518.94,53497.58 9748.76,53522.25"/>
    </edge>
    <edge id=":n60_1" function="internal">
        <lane id=":n60_1_0" index="0" allow="ship" speed="8.00" length="415.72" width="50.00" shape="10518.94,53497.58 10359.29,53113.73"/>
    </edge>
    <edge id=":n60_2" function="internal">
        <lane id=":n60_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="10518.94,53497.58 10490.81,53478.83 10481.44,53460.08 10490.81,53441.33 10518.94,53422.58"/>
    </edge>
    <edge id=":n60_3" function="internal">
        <lane id=":n60_3_0" index="0" allow="ship" speed="8.00" length="276.96" width="50.00" shape="10412.48,53166.90 10518.94,53422.58"/>
    </edge>
    <edge id=":n60_4" function="internal">
        <lane id=":n60_4_0" index="0" allow="ship" speed="8.00" length="752.87" width="50.00" shape="10412.48,53166.90 10308.05,53223.92 10081.22,53345.81 9854.09,53467.08 9748.76,53522.25"/>
    </edge>
    <edge id=":n60_5" function="internal">
        <lane id=":n60_5_0" index="0" allow="ship" speed="8.00" length="109.84" width="50.00" shape="10412.48,53166.90 10379.24,53173.56 10359.30,53166.91 10352.65,53146.97 10359.29,53113.73"/>
    </edge>
    <edge id=":n60_6" function="internal">
        <lane id=":n60_6_0" index="0" allow="ship" speed="8.00" length="700.85" width="50.00" shape="9743.01,53447.47 10359.29,53113.73"/>
    </edge>
    <edge id=":n60_7" function="internal">
        <lane id=":n60_7_0" index="0" allow="ship" speed="8.00" length="776.33" width="50.00" shape="9743.01,53447.47 10518.94,53422.58"/>
    </edge>
    <edge id=":n60_8" function="internal">
        <lane id=":n60_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="9743.01,53447.47 9772.49,53464.01 9783.27,53481.99 9775.36,53501.40 9748.76,53522.25"/>
    </edge>
    <edge id=":n61_0" function="internal">
        <lane id=":n61_0_0" index="0" allow="ship" speed="8.00" length="551.68" width="25.30" shape="25448.92,52321.07 24901.31,52388.02"/>
    </edge>
    <edge id=":n61_1" function="internal">
        <lane id=":n61_1_0" index="0" allow="ship" speed="5.94" length="13.89" width="6.34" shape="25448.92,52321.07 25444.63,52321.07 25442.32,52319.75 25441.99,52317.12 25443.64,52313.16"/>
    </edge>
    <edge id=":n61_2" function="internal">
        <lane id=":n61_2_0" index="0" allow="ship" speed="8.00" length="526.95" width="6.34" shape="24918.28,52354.08 25443.64,52313.16"/>
    </edge>
    <edge id=":n61_3" function="internal">
        <lane id=":n61_3_0" index="0" allow="ship" speed="8.00" length="55.42" width="25.30" shape="24918.28,52354.08 24926.77,52368.93 24926.77,52379.54 24918.28,52385.90 24901.31,52388.02"/>
    </edge>
    <edge id=":n62_0" function="internal">
        <lane id=":n62_0_0" index="0" allow="ship" speed="6.62" length="17.26" width="7.88" shape="31158.83,49860.17 31164.06,49859.12 31167.19,49860.17 31168.24,49863.30 31167.19,49868.53"/>
    </edge>
    <edge id=":n63_0" function="internal">
        <lane id=":n63_0_0" index="0" allow="ship" speed="8.00" length="11.07" width="50.00" shape="12188.60,49152.78 12188.27,49149.66 12188.09,49147.27 12188.01,49144.87 12187.99,49141.74"/>
    </edge>
    <edge id=":n63_1" function="internal">
        <lane id=":n63_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12188.60,49152.78 12204.13,49122.76 12221.73,49111.37 12241.40,49118.62 12263.14,49144.50"/>
    </edge>
    <edge id=":n63_2" function="internal">
        <lane id=":n63_2_0" index="0" allow="ship" speed="8.00" length="2.77" width="50.00" shape="12262.99,49141.74 12262.99,49142.56 12263.01,49143.12 12263.05,49143.68 12263.14,49144.50"/>
    </edge>
    <edge id=":n63_3" function="internal">
        <lane id=":n63_3_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12262.99,49141.74 12244.24,49169.86 12225.49,49179.24 12206.74,49169.86 12187.99,49141.74"/>
    </edge>
    <edge id=":n64_0" function="internal">
        <lane id=":n64_0_0" index="0" allow="ship" speed="8.00" length="606.26" width="50.00" shape="12896.12,53727.37 12335.09,53497.58"/>
    </edge>
    <edge id=":n64_1" function="internal">
        <lane id=":n64_1_0" index="0" allow="ship" speed="8.00" length="685.81" width="50.00" shape="12896.12,53727.37 12853.12,53627.66 12760.79,53412.22 12668.79,53196.68 12626.81,53096.65"/>
    </edge>
    <edge id=":n64_2" function="internal">
        <lane id=":n64_2_0" index="0" allow="ship" speed="8.00" length="113.92" width="50.00" shape="12896.12,53727.37 12889.45,53692.85 12896.48,53672.21 12917.21,53665.45 12951.64,53672.57"/>
    </edge>
    <edge id=":n64_3" function="internal">
        <lane id=":n64_3_0" index="0" allow="ship" speed="8.00" length="635.57" width="50.00" shape="12701.35,53088.37 12740.31,53181.16 12825.68,53380.76 12911.46,53580.22 12951.64,53672.57"/>
    </edge>
    <edge id=":n64_4" function="internal">
        <lane id=":n64_4_0" index="0" allow="ship" speed="8.00" length="549.18" width="50.00" shape="12701.35,53088.37 12335.09,53497.58"/>
    </edge>
    <edge id=":n64_5" function="internal">
        <lane id=":n64_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12701.35,53088.37 12685.82,53118.39 12668.22,53129.78 12648.55,53122.54 12626.81,53096.65"/>
    </edge>
    <edge id=":n64_6" function="internal">
        <lane id=":n64_6_0" index="0" allow="ship" speed="8.00" length="437.41" width="50.00" shape="12335.09,53422.58 12626.81,53096.65"/>
    </edge>
    <edge id=":n64_7" function="internal">
        <lane id=":n64_7_0" index="0" allow="ship" speed="8.00" length="665.30" width="50.00" shape="12335.09,53422.58 12951.64,53672.57"/>
    </edge>
    <edge id=":n64_8" function="internal">
        <lane id=":n64_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12335.09,53422.58 12363.22,53441.33 12372.59,53460.08 12363.22,53478.83 12335.09,53497.58"/>
    </edge>
    <edge id=":n65_0" function="internal">
        <lane id=":n65_0_0" index="0" allow="ship" speed="8.00" length="331.68" width="19.34" shape="7059.02,53729.15 7009.32,53748.01 6904.53,53789.32 6799.89,53831.09 6750.66,53851.29"/>
    </edge>
    <edge id=":n65_1" function="internal">
        <lane id=":n65_1_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7059.02,53729.15 7029.54,53712.62 7018.75,53694.64 7026.66,53675.23 7053.27,53654.37"/>
    </edge>
    <edge id=":n65_2" function="internal">
        <lane id=":n65_2_0" index="0" allow="ship" speed="8.00" length="362.53" width="50.00" shape="6734.57,53827.15 6785.42,53799.04 6893.61,53739.87 7001.95,53681.14 7053.27,53654.37"/>
    </edge>
    <edge id=":n65_3" function="internal">
        <lane id=":n65_3_0" index="0" allow="ship" speed="8.00" length="42.37" width="19.34" shape="6734.57,53827.15 6747.64,53827.15 6754.68,53831.17 6755.69,53839.22 6750.66,53851.29"/>
    </edge>
    <edge id=":n66_0" function="internal">
        <lane id=":n66_0_0" index="0" allow="ship" speed="8.00" length="566.88" width="50.00" shape="13223.72,57872.62 12818.37,57476.34"/>
    </edge>
    <edge id=":n66_1" function="internal">
        <lane id=":n66_1_0" index="0" allow="ship" speed="8.00" length="707.50" width="50.00" shape="13223.72,57872.62 13220.68,57760.74 13215.13,57518.99 13209.94,57277.22 13207.99,57165.30"/>
    </edge>
    <edge id=":n66_2" function="internal">
        <lane id=":n66_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13223.72,57872.62 13235.67,57841.00 13251.83,57827.65 13272.21,57832.57 13296.80,57855.76"/>
    </edge>
    <edge id=":n66_3" function="internal">
        <lane id=":n66_3_0" index="0" allow="ship" speed="8.00" length="678.29" width="50.00" shape="13281.97,57177.63 13283.78,57284.99 13288.66,57516.72 13293.90,57748.44 13296.80,57855.76"/>
    </edge>
    <edge id=":n66_4" function="internal">
        <lane id=":n66_4_0" index="0" allow="ship" speed="8.00" length="551.50" width="50.00" shape="13281.97,57177.63 12818.37,57476.34"/>
    </edge>
    <edge id=":n66_5" function="internal">
        <lane id=":n66_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13281.97,57177.63 13258.85,57202.29 13238.82,57208.46 13221.86,57196.13 13207.99,57165.30"/>
    </edge>
    <edge id=":n66_6" function="internal">
        <lane id=":n66_6_0" index="0" allow="ship" speed="8.00" length="440.48" width="50.00" shape="12837.72,57403.88 13207.99,57165.30"/>
    </edge>
    <edge id=":n66_7" function="internal">
        <lane id=":n66_7_0" index="0" allow="ship" speed="8.00" length="644.17" width="50.00" shape="12837.72,57403.88 13296.80,57855.76"/>
    </edge>
    <edge id=":n66_8" function="internal">
        <lane id=":n66_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12837.72,57403.88 12860.05,57429.25 12864.27,57449.78 12850.38,57465.48 12818.37,57476.34"/>
    </edge>
    <edge id=":n67_0" function="internal">
        <lane id=":n67_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="8150.33,56374.17 8122.20,56355.42 8112.83,56336.67 8122.20,56317.92 8150.33,56299.17"/>
    </edge>
    <edge id=":n68_0" function="internal">
        <lane id=":n68_0_0" index="0" allow="ship" speed="8.00" length="42.37" width="19.34" shape="5284.00,55867.49 5271.18,55870.06 5263.48,55867.49 5260.92,55859.80 5263.48,55846.98"/>
    </edge>
    <edge id=":n69_0" function="internal">
        <lane id=":n69_0_0" index="0" allow="ship" speed="8.00" length="405.92" width="50.00" shape="14063.12,60999.60 13660.55,60947.52"/>
    </edge>
    <edge id=":n69_1" function="internal">
        <lane id=":n69_1_0" index="0" allow="ship" speed="8.00" length="718.90" width="50.00" shape="14063.12,60999.60 14019.81,60894.45 13926.89,60666.96 13834.24,60439.37 13791.71,60333.91"/>
    </edge>
    <edge id=":n69_2" function="internal">
        <lane id=":n69_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="14063.12,60999.60 14065.14,60965.86 14076.62,60948.32 14097.54,60946.97 14127.90,60961.81"/>
    </edge>
    <edge id=":n69_3" function="internal">
        <lane id=":n69_3_0" index="0" allow="ship" speed="8.00" length="696.39" width="50.00" shape="13864.79,60317.04 13906.02,60419.23 13995.82,60639.63 14085.89,60859.93 14127.90,60961.81"/>
    </edge>
    <edge id=":n69_4" function="internal">
        <lane id=":n69_4_0" index="0" allow="ship" speed="8.00" length="662.74" width="50.00" shape="13864.79,60317.04 13660.55,60947.52"/>
    </edge>
    <edge id=":n69_5" function="internal">
        <lane id=":n69_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13864.79,60317.04 13852.84,60348.66 13836.68,60362.01 13816.31,60357.09 13791.71,60333.91"/>
    </edge>
    <edge id=":n69_6" function="internal">
        <lane id=":n69_6_0" index="0" allow="ship" speed="8.00" length="590.07" width="50.00" shape="13607.52,60894.49 13791.71,60333.91"/>
    </edge>
    <edge id=":n69_7" function="internal">
        <lane id=":n69_7_0" index="0" allow="ship" speed="8.00" length="524.72" width="50.00" shape="13607.52,60894.49 14127.90,60961.81"/>
    </edge>
    <edge id=":n69_8" function="internal">
        <lane id=":n69_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="13607.52,60894.49 13640.67,60887.86 13660.55,60894.49 13667.18,60914.38 13660.55,60947.52"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" allow="ship" speed="8.00" length="40.96" width="18.70" shape="23490.13,12215.13 23501.54,12220.59 23506.00,12227.03 23503.52,12234.47 23494.10,12242.90"/>
    </edge>
    <edge id=":n70_0" function="internal">
        <lane id=":n70_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="12012.29,62595.78 11979.14,62602.41 11959.26,62595.78 11952.63,62575.90 11959.26,62542.75"/>
    </edge>
    <edge id=":n71_0" function="internal">
        <lane id=":n71_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="16097.32,65436.76 16085.95,65468.59 16070.03,65482.23 16049.57,65477.69 16024.56,65454.95"/>
    </edge>
    <edge id=":n72_0" function="internal">
        <lane id=":n72_0_0" index="0" allow="ship" speed="8.00" length="387.51" width="12.85" shape="17428.37,23584.16 17284.45,23224.37"/>
    </edge>
    <edge id=":n72_1" function="internal">
        <lane id=":n72_1_0" index="0" allow="ship" speed="8.00" length="381.57" width="50.00" shape="17428.37,23584.16 17417.30,23524.18 17394.74,23396.39 17372.52,23268.52 17362.43,23208.34"/>
    </edge>
    <edge id=":n72_2" function="internal">
        <lane id=":n72_2_0" index="0" allow="ship" speed="8.00" length="28.15" width="12.85" shape="17428.37,23584.16 17430.16,23575.66 17433.74,23571.63 17439.11,23572.08 17446.27,23577.00"/>
    </edge>
    <edge id=":n72_3" function="internal">
        <lane id=":n72_3_0" index="0" allow="ship" speed="8.00" length="370.41" width="12.85" shape="17437.41,23206.70 17438.58,23266.02 17441.18,23391.99 17444.12,23517.89 17446.27,23577.00"/>
    </edge>
    <edge id=":n72_4" function="internal">
        <lane id=":n72_4_0" index="0" allow="ship" speed="8.00" length="153.97" width="12.85" shape="17437.41,23206.70 17284.45,23224.37"/>
    </edge>
    <edge id=":n72_5" function="internal">
        <lane id=":n72_5_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="17437.41,23206.70 17419.28,23235.23 17400.74,23245.01 17381.79,23236.05 17362.43,23208.34"/>
    </edge>
    <edge id=":n72_6" function="internal">
        <lane id=":n72_6_0" index="0" allow="ship" speed="8.00" length="60.73" width="50.00" shape="17302.35,23217.21 17362.43,23208.34"/>
    </edge>
    <edge id=":n72_7" function="internal">
        <lane id=":n72_7_0" index="0" allow="ship" speed="8.00" length="387.51" width="12.85" shape="17302.35,23217.21 17446.27,23577.00"/>
    </edge>
    <edge id=":n72_8" function="internal">
        <lane id=":n72_8_0" index="0" allow="ship" speed="8.00" length="28.15" width="12.85" shape="17302.35,23217.21 17300.56,23225.71 17296.98,23229.74 17291.61,23229.29 17284.45,23224.37"/>
    </edge>
    <edge id=":n73_0" function="internal">
        <lane id=":n73_0_0" index="0" allow="ship" speed="8.00" length="285.76" width="50.00" shape="6386.08,25615.80 6337.12,25334.27"/>
    </edge>
    <edge id=":n73_1" function="internal">
        <lane id=":n73_1_0" index="0" allow="ship" speed="8.00" length="287.15" width="50.00" shape="6386.08,25615.80 6384.10,25569.58 6380.60,25472.33 6377.37,25375.07 6376.17,25328.82"/>
    </edge>
    <edge id=":n73_2" function="internal">
        <lane id=":n73_2_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="6386.08,25615.80 6399.74,25584.88 6416.60,25572.43 6436.68,25578.45 6459.97,25602.95"/>
    </edge>
    <edge id=":n73_3" function="internal">
        <lane id=":n73_3_0" index="0" allow="ship" speed="8.00" length="284.90" width="50.00" shape="6452.77,25318.14 6453.55,25364.05 6455.85,25460.56 6458.41,25557.07 6459.97,25602.95"/>
    </edge>
    <edge id=":n73_4" function="internal">
        <lane id=":n73_4_0" index="0" allow="ship" speed="8.00" length="116.77" width="50.00" shape="6452.77,25318.14 6337.12,25334.27"/>
    </edge>
    <edge id=":n73_5" function="internal">
        <lane id=":n73_5_0" index="0" allow="ship" speed="8.00" length="112.95" width="50.00" shape="6452.77,25318.14 6437.63,25349.54 6419.81,25361.78 6399.33,25354.88 6376.17,25328.82"/>
    </edge>
    <edge id=":n73_6" function="internal">
        <lane id=":n73_6_0" index="0" allow="ship" speed="8.00" length="283.23" width="50.00" shape="6411.44,25323.91 6459.97,25602.95"/>
    </edge>
    <edge id=":n73_7" function="internal">
        <lane id=":n73_7_0" index="0" allow="ship" speed="8.00" length="131.76" width="50.00" shape="6411.44,25323.91 6401.22,25278.11 6391.94,25263.67 6383.59,25280.57 6376.17,25328.82"/>
    </edge>
    <edge id=":n73_8" function="internal">
        <lane id=":n73_8_0" index="0" allow="ship" speed="8.00" length="109.59" width="50.00" shape="6411.44,25323.91 6396.75,25354.37 6379.46,25366.25 6359.59,25359.55 6337.12,25334.27"/>
    </edge>
    <edge id=":n74_0" function="internal">
        <lane id=":n74_0_0" index="0" allow="ship" speed="8.00" length="121.91" width="20.44" shape="15374.91,34014.48 15253.28,34022.80"/>
    </edge>
    <edge id=":n74_1" function="internal">
        <lane id=":n74_1_0" index="0" allow="ship" speed="8.00" length="229.55" width="23.47" shape="15374.91,34014.48 15227.95,33838.13"/>
    </edge>
    <edge id=":n74_2" function="internal">
        <lane id=":n74_2_0" index="0" allow="ship" speed="8.00" length="51.42" width="23.47" shape="15374.91,34014.48 15373.22,33998.70 15377.16,33989.68 15386.74,33987.43 15401.95,33991.94"/>
    </edge>
    <edge id=":n74_3" function="internal">
        <lane id=":n74_3_0" index="0" allow="ship" speed="8.00" length="229.55" width="23.47" shape="15255.00,33815.59 15401.95,33991.94"/>
    </edge>
    <edge id=":n74_4" function="internal">
        <lane id=":n74_4_0" index="0" allow="ship" speed="8.00" length="207.22" width="20.44" shape="15255.00,33815.59 15253.28,34022.80"/>
    </edge>
    <edge id=":n74_5" function="internal">
        <lane id=":n74_5_0" index="0" allow="ship" speed="8.00" length="51.42" width="23.47" shape="15255.00,33815.59 15256.69,33831.37 15252.75,33840.39 15243.17,33842.64 15227.95,33838.13"/>
    </edge>
    <edge id=":n74_6" function="internal">
        <lane id=":n74_6_0" index="0" allow="ship" speed="8.00" length="168.06" width="23.47" shape="15227.51,34006.19 15227.95,33838.13"/>
    </edge>
    <edge id=":n74_7" function="internal">
        <lane id=":n74_7_0" index="0" allow="ship" speed="8.00" length="175.03" width="23.47" shape="15227.51,34006.19 15401.95,33991.94"/>
    </edge>
    <edge id=":n74_8" function="internal">
        <lane id=":n74_8_0" index="0" allow="ship" speed="8.00" length="44.78" width="20.44" shape="15227.51,34006.19 15240.18,34000.68 15248.70,34001.61 15253.07,34008.99 15253.28,34022.80"/>
    </edge>
    <edge id=":n75_0" function="internal">
        <lane id=":n75_0_0" index="0" allow="ship" speed="8.00" length="331.15" width="50.00" shape="7618.19,53736.89 7565.24,53732.42 7453.14,53723.67 7341.02,53715.19 7288.01,53711.54"/>
    </edge>
    <edge id=":n75_1" function="internal">
        <lane id=":n75_1_0" index="0" allow="ship" speed="8.00" length="125.70" width="50.00" shape="7618.19,53736.89 7613.66,53611.27"/>
    </edge>
    <edge id=":n75_2" function="internal">
        <lane id=":n75_2_0" index="0" allow="ship" speed="8.00" length="113.14" width="50.00" shape="7618.19,53736.89 7588.46,53718.58 7578.08,53699.57 7587.06,53679.87 7615.40,53659.47"/>
    </edge>
    <edge id=":n75_3" function="internal">
        <lane id=":n75_3_0" index="0" allow="ship" speed="8.00" length="329.32" width="50.00" shape="7616.36,53686.28 7288.01,53711.54"/>
    </edge>
    <edge id=":n75_4" function="internal">
        <lane id=":n75_4_0" index="0" allow="ship" speed="8.00" length="95.08" width="50.00" shape="7616.36,53686.28 7649.83,53682.03 7660.82,53676.14 7649.34,53668.62 7615.40,53659.47"/>
    </edge>
    <edge id=":n75_5" function="internal">
        <lane id=":n75_5_0" index="0" allow="ship" speed="8.00" length="109.62" width="50.00" shape="7616.36,53686.28 7587.56,53668.54 7577.51,53650.13 7586.21,53631.03 7613.66,53611.27"/>
    </edge>
    <edge id=":n75_6" function="internal">
        <lane id=":n75_6_0" index="0" allow="ship" speed="8.00" length="332.38" width="50.00" shape="7282.26,53636.76 7613.66,53611.27"/>
    </edge>
    <edge id=":n75_7" function="internal">
        <lane id=":n75_7_0" index="0" allow="ship" speed="8.00" length="333.91" width="50.00" shape="7282.26,53636.76 7335.73,53640.00 7448.87,53647.57 7561.99,53655.41 7615.40,53659.47"/>
    </edge>
    <edge id=":n75_8" function="internal">
        <lane id=":n75_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="7282.26,53636.76 7311.74,53653.30 7322.53,53671.27 7314.62,53690.69 7288.01,53711.54"/>
    </edge>
    <edge id=":n76_0" function="internal">
        <lane id=":n76_0_0" index="0" allow="ship" speed="8.00" length="361.42" width="50.00" shape="8872.60,56422.81 8815.31,56414.67 8693.60,56398.00 8571.86,56381.58 8514.47,56374.17"/>
    </edge>
    <edge id=":n76_1" function="internal">
        <lane id=":n76_1_0" index="0" allow="ship" speed="8.00" length="123.72" width="50.00" shape="8872.60,56422.81 8876.99,56299.17"/>
    </edge>
    <edge id=":n76_2" function="internal">
        <lane id=":n76_2_0" index="0" allow="ship" speed="8.00" length="112.38" width="50.00" shape="8872.60,56422.81 8844.45,56402.56 8835.52,56383.00 8845.81,56364.11 8875.33,56345.91"/>
    </edge>
    <edge id=":n76_3" function="internal">
        <lane id=":n76_3_0" index="0" allow="ship" speed="8.00" length="359.85" width="50.00" shape="8874.33,56374.17 8514.47,56374.17"/>
    </edge>
    <edge id=":n76_4" function="internal">
        <lane id=":n76_4_0" index="0" allow="ship" speed="8.00" length="28.27" width="50.00" shape="8874.33,56374.17 8875.33,56345.91"/>
    </edge>
    <edge id=":n76_5" function="internal">
        <lane id=":n76_5_0" index="0" allow="ship" speed="8.00" length="109.60" width="50.00" shape="8874.33,56374.17 8846.87,56354.42 8838.16,56335.34 8848.20,56316.92 8876.99,56299.17"/>
    </edge>
    <edge id=":n76_6" function="internal">
        <lane id=":n76_6_0" index="0" allow="ship" speed="8.00" length="362.51" width="50.00" shape="8514.47,56299.17 8876.99,56299.17"/>
    </edge>
    <edge id=":n76_7" function="internal">
        <lane id=":n76_7_0" index="0" allow="ship" speed="8.00" length="363.87" width="50.00" shape="8514.47,56299.17 8572.29,56306.29 8694.96,56322.06 8817.61,56338.06 8875.33,56345.91"/>
    </edge>
    <edge id=":n76_8" function="internal">
        <lane id=":n76_8_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="8514.47,56299.17 8542.60,56317.92 8551.97,56336.67 8542.60,56355.42 8514.47,56374.17"/>
    </edge>
    <edge id=":n8_0" function="internal">
        <lane id=":n8_0_0" index="0" allow="ship" speed="8.00" length="599.72" width="50.00" shape="18994.73,15539.95 18902.35,15562.82 18703.59,15612.41 18505.02,15662.39 18413.18,15686.45"/>
    </edge>
    <edge id=":n8_1" function="internal">
        <lane id=":n8_1_0" index="0" allow="ship" speed="8.00" length="40.96" width="18.70" shape="18994.73,15539.95 18983.04,15535.14 18978.23,15528.95 18980.29,15521.39 18989.23,15512.45"/>
    </edge>
    <edge id=":n8_2" function="internal">
        <lane id=":n8_2_0" index="0" allow="ship" speed="8.00" length="587.87" width="18.70" shape="18407.84,15599.45 18499.83,15584.96 18698.33,15555.40 18896.93,15526.11 18989.23,15512.45"/>
    </edge>
    <edge id=":n8_3" function="internal">
        <lane id=":n8_3_0" index="0" allow="ship" speed="8.00" length="127.30" width="50.00" shape="18407.84,15599.45 18441.80,15619.19 18454.01,15640.28 18444.47,15662.70 18413.18,15686.45"/>
    </edge>
    <edge id=":n9_0" function="internal">
        <lane id=":n9_0_0" index="0" allow="ship" speed="8.00" length="109.53" width="50.00" shape="4528.08,13454.11 4521.45,13420.96 4528.08,13401.08 4547.97,13394.45 4581.11,13401.08"/>
    </edge>

    <edge id="-e0" from="n1" to="n0" priority="1" shape="15090.08,4075.16 16288.66,0.00">
        <lane id="-e0_0" index="0" allow="ship" speed="8.00" length="3889.34" width="50.00" shape="15167.23,3724.25 16264.68,-7.05"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1560.7"/>
    </edge>
    <edge id="-e1" from="n3" to="n2" priority="1" shape="6951.75,8141.35 7447.81,8141.35 7480.86,8139.95 7513.41,8135.79 7545.49,8128.90 7576.87,8119.31 7607.33,8107.10 7636.64,8092.36 7664.61,8075.20 7691.02,8055.72 7715.69,8034.09 7738.44,8010.44 7759.10,7984.95 7777.69,7957.59 10776.57,3113.25">
        <lane id="-e1_0" index="0" allow="ship" speed="8.00" length="6351.64" width="50.00" shape="7118.09,8116.35 7447.28,8116.35 7478.74,8115.02 7509.19,8111.13 7539.20,8104.68 7568.55,8095.71 7597.04,8084.29 7624.47,8070.50 7650.62,8054.44 7675.33,8036.23 7698.40,8015.99 7719.69,7993.87 7739.02,7970.03 7756.71,7943.98 10731.95,3137.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="-e10" from="n11" to="n10" priority="1" shape="6939.85,20383.17 4782.41,13671.13">
        <lane id="-e10_0" index="0" allow="ship" speed="8.00" length="6465.77" width="50.00" shape="6798.01,20023.58 4819.42,13867.99"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="-e11" from="n12" to="n6" priority="1" shape="9815.83,14146.74 9815.83,13667.31">
        <lane id="-e11_0" index="0" allow="ship" speed="8.00" length="63.88" width="50.00" shape="9790.83,13953.49 9790.83,13889.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1267.9"/>
    </edge>
    <edge id="-e12" from="n13" to="n12" priority="1" shape="13172.75,17267.68 12739.55,16184.71 12725.75,16154.08 12709.49,16124.98 12690.79,16097.39 12669.79,16071.51 12646.64,16047.53 12621.52,16025.62 12594.39,16005.80 9821.40,14157.14">
        <lane id="-e12_0" index="0" allow="ship" speed="8.00" length="4164.55" width="50.00" shape="13022.40,16959.14 12716.54,16194.49 12703.40,16165.33 12688.19,16138.12 12670.70,16112.31 12651.05,16088.10 12629.40,16065.66 12605.90,16045.18 12580.08,16026.31 9983.13,14295.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="842.5"/>
    </edge>
    <edge id="-e13" from="n14" to="n12" priority="1" shape="9097.58,15580.39 9546.61,14457.81 9560.16,14427.56 9576.23,14398.29 9594.61,14370.41 9615.19,14344.10 9637.66,14319.74 9819.50,14137.90">
        <lane id="-e13_0" index="0" allow="ship" speed="8.00" length="1422.21" width="50.00" shape="9077.92,15562.22 9523.59,14448.05 9537.76,14416.42 9554.80,14385.37 9574.30,14355.80 9596.12,14327.90 9619.62,14302.42 9652.59,14269.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="822.6"/>
    </edge>
    <edge id="-e14" from="n15" to="n14" priority="1" shape="9096.93,19902.36 8868.00,18757.68 8863.44,18730.00 8860.77,18701.86 8860.03,18673.60 8861.23,18645.57 9096.73,15584.07">
        <lane id="-e14_0" index="0" allow="ship" speed="8.00" length="3986.64" width="50.00" shape="9001.58,19553.10 8843.40,18762.17 8838.63,18733.22 8835.80,18703.37 8835.02,18673.40 8836.27,18644.08 9071.07,15591.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="568.7"/>
    </edge>
    <edge id="-e15" from="n16" to="n8" priority="1" shape="17250.68,16774.77 18350.63,15674.81 18370.62,15656.34 18392.19,15639.33 18415.03,15624.07 18439.00,15610.65 18463.94,15599.15 18489.71,15589.64 18516.15,15582.19 18543.08,15576.83 18570.36,15573.60 18597.56,15572.53 18697.81,15572.53">
        <lane id="-e15_0" index="0" allow="ship" speed="8.00" length="1323.67" width="50.00" shape="17464.00,16526.09 18333.30,15656.79 18354.37,15637.31 18377.49,15619.09 18401.96,15602.74 18407.84,15599.45"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1299.0"/>
    </edge>
    <edge id="-e16" from="n13" to="n16" priority="1" shape="13184.35,17250.54 16205.98,17250.54 16236.14,17249.38 16265.87,17245.91 16295.25,17240.17 16324.10,17232.17 16352.24,17221.97 16379.74,17209.52 17253.92,16772.43">
        <lane id="-e16_0" index="0" allow="ship" speed="8.00" length="3406.31" width="50.00" shape="13546.85,17225.54 16205.50,17225.54 16234.21,17224.43 16262.02,17221.19 16289.50,17215.82 16316.49,17208.34 16342.82,17198.79 16368.99,17186.95 16886.14,16928.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="-e17" from="n72" to="n16" priority="1" shape="17393.89,23503.51 17247.02,16783.88">
        <lane id="-e17_0" index="0" allow="ship" speed="8.00" length="6026.75" width="50.00" shape="17362.43,23208.34 17230.74,17183.03"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1778.2"/>
    </edge>
    <edge id="-e18" from="n18" to="n13" priority="1" shape="14132.49,19187.20 13438.81,18031.06 13421.31,18004.41 13401.84,17979.48 13380.23,17956.03 13292.50,17868.30 13270.68,17844.69 13250.62,17819.25 13232.63,17792.32 13216.80,17764.06 13203.24,17734.65 13192.03,17704.26 13183.24,17673.09 13176.92,17641.32 13173.11,17609.15 13171.85,17577.03 13171.85,17263.04">
        <lane id="-e18_0" index="0" allow="ship" speed="8.00" length="1556.23" width="50.00" shape="13956.74,18942.86 13417.64,18044.36 13400.97,18018.99 13382.76,17995.67 13362.19,17973.34 13274.47,17885.63 13251.65,17860.94 13230.38,17833.96 13211.30,17805.40 13194.51,17775.42 13180.13,17744.22 13168.24,17711.99 13158.91,17678.93 13152.21,17645.23 13149.86,17625.42"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="882.6"/>
    </edge>
    <edge id="-e19" from="n72" to="n18" priority="1" shape="17403.40,23504.43 17061.35,22649.32 17055.26,22635.79 17048.08,22622.88 17039.82,22610.63 17030.55,22599.13 17020.34,22588.45 17009.26,22578.68 16997.39,22569.88 16984.81,22562.13 16971.63,22555.47 16957.92,22549.95 16943.80,22545.62 16929.36,22542.51 16914.70,22540.63 16899.81,22539.99 16876.99,22539.10 16854.17,22536.40 16831.64,22531.91 16809.53,22525.68 16787.98,22517.73 16767.11,22508.11 16747.07,22496.88 16727.97,22484.12 16709.93,22469.90 16693.10,22454.35 16548.91,22310.16 16527.97,22287.54 15115.32,20639.45 15100.09,20620.56 15086.03,20600.78 14619.97,19901.69 14140.54,19182.55">
        <lane id="-e19_0" index="0" allow="ship" speed="8.00" length="4910.50" width="12.85" shape="17284.45,23224.37 17055.44,22651.84 17049.52,22638.68 17042.59,22626.25 17034.64,22614.45 17025.72,22603.37 17015.89,22593.09 17005.21,22583.68 16993.78,22575.21 16981.67,22567.74 16968.97,22561.33 16955.78,22556.02 16942.17,22551.84 16928.27,22548.84 16914.16,22547.03 16899.55,22546.41 16876.48,22545.51 16853.17,22542.75 16830.14,22538.17 16807.54,22531.79 16785.52,22523.67 16764.19,22513.84 16743.71,22502.37 16724.19,22489.32 16705.75,22474.79 16688.65,22458.98 16544.28,22314.61 16523.17,22291.82 15110.38,20643.56 15094.97,20624.44 15080.74,20604.43 14614.62,19905.26 14301.57,19435.68"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="-e2" from="n1" to="n2" priority="1" shape="15099.36,4090.89 10784.48,3132.03">
        <lane id="-e2_0" index="0" allow="ship" speed="8.00" length="4009.89" width="50.00" shape="14736.80,4035.93 10822.40,3166.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="940.0"/>
    </edge>
    <edge id="-e20" from="n11" to="n15" priority="1" shape="6949.04,20367.14 9106.48,19887.71">
        <lane id="-e20_0" index="0" allow="ship" speed="8.00" length="1491.90" width="50.00" shape="7292.09,20265.30 8748.47,19941.66"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="3542.8"/>
    </edge>
    <edge id="-e21" from="n19" to="n15" priority="1" shape="10299.43,23977.46 9342.98,20629.89 9337.90,20613.47 9100.96,19902.65">
        <lane id="-e21_0" index="0" allow="ship" speed="8.00" length="3589.34" width="34.69" shape="10200.46,23694.21 9326.35,20634.83 9321.38,20618.77 9197.83,20248.10"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="138.8"/>
    </edge>
    <edge id="-e22" from="n11" to="n20" priority="1" shape="6951.75,20391.84 5513.46,20391.84">
        <lane id="-e22_0" index="0" allow="ship" speed="8.00" length="978.25" width="50.00" shape="6566.01,20416.84 5587.76,20416.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="-e23" from="n73" to="n20" priority="1" shape="6386.33,25471.30 5501.14,20381.48">
        <lane id="-e23_0" index="0" allow="ship" speed="8.00" length="4948.47" width="50.00" shape="6337.12,25334.27 5489.24,20458.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="-e24" from="n73" to="n11" priority="1" shape="6386.21,25467.81 6939.32,20377.99">
        <lane id="-e24_0" index="0" allow="ship" speed="8.00" length="4613.03" width="50.00" shape="6376.17,25328.82 6874.53,20742.79"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="2814.6"/>
    </edge>
    <edge id="-e25" from="n23" to="n22" priority="1" shape="29476.17,27082.54 29642.78,26915.93 29668.25,26892.52 29695.81,26871.19 29725.07,26852.26 29755.83,26835.87 29787.87,26822.14 29820.69,26811.24 31323.56,26381.85 31352.33,26372.41 31380.06,26360.86 31406.81,26347.20 31432.42,26331.51 31456.94,26313.74 34692.89,23771.20 34714.62,23752.82 34734.78,23733.05 34753.46,23711.88 34770.54,23689.39 34786.06,23665.54 35441.97,22572.36 35460.32,22544.42 35481.04,22517.88 35503.69,22493.30 36601.03,21395.97 36624.24,21374.48 36649.23,21354.71 36675.67,21336.92 36703.41,21321.22 36732.27,21307.72 36761.87,21296.56 38049.47,20867.36 38081.09,20858.22 38113.60,20851.59 38146.53,20847.60 38179.42,20846.27 38354.48,20846.27">
        <lane id="-e25_0" index="0" allow="ship" speed="8.00" length="10847.24" width="50.00" shape="29733.08,26819.67 29745.01,26813.31 29778.99,26798.74 29813.32,26787.35 31316.23,26357.94 31343.62,26348.96 31369.55,26338.16 31394.58,26325.38 31418.53,26310.70 31441.87,26293.78 34677.09,23751.83 34697.77,23734.32 34716.63,23715.84 34734.10,23696.03 34750.08,23674.99 34764.86,23652.28 35420.79,22559.06 35439.99,22529.84 35461.97,22501.69 35485.65,22475.99 36583.69,21377.95 36607.97,21355.48 36634.47,21334.50 36662.52,21315.63 36691.94,21298.99 36722.55,21284.66 36753.50,21273.00 38042.04,20843.49 38075.11,20833.92 38109.59,20826.89 38144.52,20822.66 38178.92,20821.27 38354.48,20821.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="-e26" from="n24" to="n17" priority="1" shape="17486.73,23975.08 17486.73,23735.36">
        <lane id="-e26_0" index="0" allow="ship" speed="8.00" length="139.31" width="50.00" shape="17461.73,23954.57 17461.73,23815.26"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="810.4"/>
    </edge>
    <edge id="-e27" from="n25" to="n19" priority="1" shape="10774.70,27810.52 10774.70,27359.74 10773.71,27332.05 10770.77,27304.50 10295.39,23976.84">
        <lane id="-e27_0" index="0" allow="ship" speed="8.00" length="3262.35" width="50.00" shape="10749.70,27508.32 10749.70,27360.18 10748.76,27333.82 10745.96,27307.60 10313.00,24276.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="682.2"/>
    </edge>
    <edge id="-e28" from="n74" to="n24" priority="1" shape="15304.57,33911.74 14674.98,33156.24 14656.95,33132.92 14640.61,33108.26 14626.10,33082.48 14613.51,33055.71 14602.91,33028.10 14594.37,32999.88 13476.83,28753.22 13469.37,28718.89 13464.91,28683.92 13463.49,28648.69 13465.14,28613.48 13469.84,28578.53 13477.56,28544.13 13488.23,28510.53 13501.78,28477.98 13518.10,28446.73 13537.07,28417.01 13558.55,28389.05 13582.28,28363.15 16969.67,24975.77 16991.24,24952.39 17010.79,24927.44 17028.27,24901.01 17043.63,24873.15 17493.98,23972.45">
        <lane id="-e28_0" index="0" allow="ship" speed="8.00" length="11609.68" width="23.47" shape="15227.95,33838.13 14665.83,33163.59 14647.41,33139.76 14630.59,33114.39 14615.66,33087.86 14602.71,33060.32 14591.80,33031.90 14583.08,33003.08 13465.41,28755.96 13457.80,28720.89 13453.20,28684.90 13451.75,28648.65 13453.45,28612.42 13458.28,28576.46 13466.22,28541.07 13477.20,28506.49 13491.14,28473.00 13507.93,28440.84 13527.45,28410.26 13549.55,28381.50 13573.81,28355.04 16961.20,24967.64 16982.29,24944.78 17001.26,24920.58 17018.22,24894.93 17033.24,24867.69 17395.10,24143.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="-e29" from="n27" to="n24" priority="1" shape="21805.27,28059.08 20913.35,27167.16 20891.20,27146.66 20867.73,27128.08 20842.89,27111.37 20816.84,27096.63 20789.72,27083.94 20761.48,27073.30 19502.35,26653.59 19472.76,26642.44 19443.89,26628.93 19416.16,26613.23 19389.72,26595.45 19364.73,26575.67 19341.52,26554.18 17814.69,25027.35 17798.76,25010.13 17784.09,24991.52 17770.92,24971.81 17759.34,24951.13 17749.41,24929.60 17741.21,24907.36 17734.78,24884.55 17730.15,24861.30 17727.37,24837.76 17726.45,24814.32 17726.45,24759.38 17725.18,24728.00 17721.43,24697.06 17715.21,24666.53 17706.48,24636.36 17487.37,23979.03">
        <lane id="-e29_0" index="0" allow="ship" speed="8.00" length="5827.05" width="50.00" shape="21625.76,27914.93 20896.01,27185.18 20874.93,27165.66 20852.97,27148.28 20829.74,27132.65 20805.37,27118.86 20780.00,27106.99 20753.12,27096.86 19493.99,26677.15 19463.04,26665.49 19432.42,26651.16 19403.00,26634.52 19374.96,26615.65 19348.45,26594.67 19324.18,26572.20 17796.66,25044.69 17779.74,25026.38 17763.85,25006.22 17749.59,24984.88 17737.05,24962.48 17726.30,24939.18 17717.42,24915.09 17710.45,24890.39 17705.44,24865.22 17702.42,24839.73 17701.45,24814.82 17701.45,24759.89 17700.24,24730.01 17696.73,24701.07 17690.91,24672.51 17682.60,24643.78 17521.81,24161.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="577.6"/>
    </edge>
    <edge id="-e3" from="n4" to="n1" priority="1" shape="13891.45,8390.22 15090.03,4075.34">
        <lane id="-e3_0" index="0" allow="ship" speed="8.00" length="4095.96" width="50.00" shape="13871.77,8367.69 14968.02,4421.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="-e30" from="n29" to="n28" priority="1" shape="28514.96,25887.21 29473.82,23969.49">
        <lane id="-e30_0" index="0" allow="ship" speed="8.00" length="1804.09" width="50.00" shape="28644.65,25571.93 29451.46,23958.30"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="648.5"/>
    </edge>
    <edge id="-e31" from="n30" to="n21" priority="1" shape="4545.76,27801.68 6463.48,25883.96">
        <lane id="-e31_0" index="0" allow="ship" speed="8.00" length="2368.94" width="50.00" shape="4747.77,27564.32 6422.86,25889.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1048.3"/>
    </edge>
    <edge id="-e32" from="n31" to="n29" priority="1" shape="25163.37,28039.72 28519.38,25882.28">
        <lane id="-e32_0" index="0" allow="ship" speed="8.00" length="3310.30" width="50.00" shape="25421.56,27844.02 28206.11,26053.95"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1577.4"/>
    </edge>
    <edge id="-e33" from="n23" to="n29" priority="1" shape="29475.24,27099.19 28516.38,25900.61">
        <lane id="-e33_0" index="0" allow="ship" speed="8.00" length="808.75" width="50.00" shape="29224.69,26826.01 28719.47,26194.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2290.3"/>
    </edge>
    <edge id="-e34" from="n32" to="n23" priority="1" shape="32120.87,32366.12 31494.30,31739.55 31472.78,31716.26 31453.15,31691.31 31435.55,31664.90 31420.09,31637.17 31406.88,31608.31 31395.98,31578.50 31387.47,31547.92 31381.42,31516.79 30941.81,28659.34 30935.78,28628.37 30927.34,28598.01 30916.52,28568.41 30903.40,28539.75 30888.05,28512.23 30870.58,28486.00 30851.08,28461.23 30829.68,28438.06 29484.00,27092.38">
        <lane id="-e34_0" index="0" allow="ship" speed="8.00" length="5823.82" width="5.68" shape="32118.86,32368.13 31492.25,31741.52 31470.61,31718.10 31450.85,31692.98 31433.12,31666.38 31417.56,31638.46 31404.25,31609.39 31393.27,31579.37 31384.71,31548.57 31378.62,31517.28 30939.01,28659.83 30933.02,28629.03 30924.63,28598.88 30913.89,28569.49 30900.86,28541.04 30885.62,28513.71 30868.27,28487.66 30848.92,28463.07 30827.63,28440.03 29738.32,27350.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="22.7"/>
    </edge>
    <edge id="-e35" from="n30" to="n33" priority="1" shape="4554.59,27823.02 4075.16,27823.02">
        <lane id="-e35_0" index="0" allow="ship" speed="8.00" length="293.74" width="50.00" shape="4368.91,27848.02 4075.16,27848.02"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="747.3"/>
    </edge>
    <edge id="-e36" from="n25" to="n30" priority="1" shape="10787.20,27823.02 4554.59,27823.02">
        <lane id="-e36_0" index="0" allow="ship" speed="8.00" length="5619.71" width="50.00" shape="10485.00,27848.02 4865.28,27848.02"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1257.9"/>
    </edge>
    <edge id="-e37" from="n34" to="n25" priority="1" shape="10774.70,28529.67 10774.70,27810.52">
        <lane id="-e37_0" index="0" allow="ship" speed="8.00" length="114.75" width="50.00" shape="10749.70,28227.47 10749.70,28112.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="656.6"/>
    </edge>
    <edge id="-e38" from="n31" to="n27" priority="1" shape="25170.13,28054.59 21814.11,28054.59">
        <lane id="-e38_0" index="0" allow="ship" speed="8.00" length="2682.91" width="17.40" shape="24824.25,28063.29 22141.35,28063.29"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="69.6"/>
    </edge>
    <edge id="-e39" from="n35" to="n31" priority="1" shape="24921.28,35005.03 24477.02,33672.24 24472.18,33655.37 24468.75,33637.95 24466.80,33620.31 24466.35,33602.56 24467.40,33584.84 24469.95,33567.27 24473.98,33549.99 24479.46,33533.10 24486.34,33516.74 24494.58,33501.02 24504.13,33486.05 24514.78,33472.10 25531.98,32251.46 25551.38,32226.17 25568.56,32199.54 25583.52,32171.61 25596.16,32142.56 25606.41,32112.58 25614.20,32081.87 25619.46,32050.63 25622.18,32019.06 25622.33,31987.38 25619.89,31955.59 25160.57,28051.36">
        <lane id="-e39_0" index="0" allow="ship" speed="8.00" length="7112.67" width="38.48" shape="24903.03,35011.11 24458.64,33677.93 24453.46,33659.89 24449.71,33640.88 24447.58,33621.61 24447.09,33602.23 24448.25,33582.89 24451.03,33563.70 24455.43,33544.83 24461.41,33526.39 24468.92,33508.52 24477.92,33491.36 24488.35,33475.02 24499.74,33460.10 25516.95,32239.45 25535.64,32215.08 25551.97,32189.77 25566.19,32163.22 25578.21,32135.60 25587.95,32107.10 25595.35,32077.90 25600.36,32048.20 25602.95,32018.19 25603.09,31988.07 25600.74,31957.45 25181.90,28397.31"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="153.9"/>
    </edge>
    <edge id="-e4" from="n5" to="n3" priority="1" shape="10778.97,11519.28 6943.52,8163.26">
        <lane id="-e4_0" index="0" allow="ship" speed="8.00" length="4571.61" width="50.00" shape="10492.73,11302.04 7052.24,8291.61"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="-e40" from="n36" to="n34" priority="1" shape="12704.92,28542.17 10787.20,28542.17">
        <lane id="-e40_0" index="0" allow="ship" speed="8.00" length="1615.52" width="50.00" shape="12704.92,28567.17 11089.40,28567.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="583.1"/>
    </edge>
    <edge id="-e41" from="n37" to="n34" priority="1" shape="9576.63,32601.31 10775.20,28526.14">
        <lane id="-e41_0" index="0" allow="ship" speed="8.00" length="3954.29" width="50.00" shape="9554.62,32587.52 10670.39,28793.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="424.2"/>
    </edge>
    <edge id="-e42" from="n38" to="n37" priority="1" shape="9336.43,36439.50 9576.14,32604.05">
        <lane id="-e42_0" index="0" allow="ship" speed="8.00" length="3609.59" width="50.00" shape="9325.59,36212.05 9550.75,32609.50"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1053.4"/>
    </edge>
    <edge id="-e43" from="n39" to="n74" priority="1" shape="13419.88,36437.35 15029.21,34138.30 15040.55,34123.41 15053.11,34109.39 15066.76,34096.42 15081.39,34084.59 15096.93,34073.96 15113.26,34064.61 15130.29,34056.59 15147.90,34049.96 15165.99,34044.76 15184.44,34041.02 15203.13,34038.76 15219.08,34038.12 15304.78,33905.21">
        <lane id="-e43_0" index="0" allow="ship" speed="8.00" length="2887.49" width="20.44" shape="13510.12,36290.62 15020.96,34132.27 15032.67,34116.89 15045.78,34102.27 15060.01,34088.73 15075.28,34076.38 15091.49,34065.29 15108.54,34055.53 15126.31,34047.17 15144.69,34040.25 15163.56,34034.82 15182.81,34030.92 15202.31,34028.57 15213.36,34028.12 15227.51,34006.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="-e44" from="n40" to="n26" priority="1" shape="16052.10,34771.11 15812.38,34531.40">
        <lane id="-e44_0" index="0" allow="ship" speed="8.00" length="162.58" width="50.00" shape="15989.42,34743.79 15874.46,34628.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="-e45" from="n41" to="n40" priority="1" shape="16540.37,34764.13 16060.94,34764.13">
        <lane id="-e45_0" index="0" allow="ship" speed="8.00" length="287.33" width="7.43" shape="16540.37,34767.85 16253.04,34767.85"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="-e46" from="n39" to="n38" priority="1" shape="13424.07,36452.78 9348.90,36452.78">
        <lane id="-e46_0" index="0" allow="ship" speed="8.00" length="3748.40" width="50.00" shape="13323.63,36477.78 9575.23,36477.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1943.6"/>
    </edge>
    <edge id="-e47" from="n42" to="n38" priority="1" shape="9336.40,36919.71 9336.40,36440.28">
        <lane id="-e47_0" index="0" allow="ship" speed="8.00" length="34.83" width="50.00" shape="9311.40,36697.41 9311.40,36662.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1147.4"/>
    </edge>
    <edge id="-e48" from="n43" to="n39" priority="1" shape="13654.94,36688.83 13415.23,36449.12">
        <lane id="-e48_0" index="0" allow="ship" speed="8.00" length="200.95" width="50.00" shape="13630.09,36699.34 13488.00,36557.25"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="-e49" from="n44" to="n43" priority="1" shape="14617.05,37170.61 13658.19,36691.18">
        <lane id="-e49_0" index="0" allow="ship" speed="8.00" length="1061.90" width="50.00" shape="14605.87,37192.97 13656.08,36718.07"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="-e5" from="n5" to="n4" priority="1" shape="10778.36,11501.03 13894.66,8384.73">
        <lane id="-e5_0" index="0" allow="ship" speed="8.00" length="4032.20" width="50.00" shape="11014.16,11229.88 13865.36,8378.68"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="-e50" from="n46" to="n45" priority="1" shape="239.72,36924.63 0.00,36924.63">
        <lane id="-e50_0" index="0" allow="ship" speed="8.00" length="229.54" width="19.66" shape="229.54,36934.46 0.00,36934.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e51" from="n47" to="n46" priority="1" shape="475.95,37162.90 236.24,36923.19">
        <lane id="-e51_0" index="0" allow="ship" speed="8.00" length="216.51" width="19.66" shape="389.58,37090.43 236.49,36937.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="-e52" from="n42" to="n48" priority="1" shape="9348.90,36932.21 6472.32,36932.21">
        <lane id="-e52_0" index="0" allow="ship" speed="8.00" length="2644.14" width="50.00" shape="9126.60,36957.21 6482.46,36957.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="537.1"/>
    </edge>
    <edge id="-e53" from="n47" to="n48" priority="1" shape="486.70,37149.25 1998.74,38229.28 2026.76,38247.54 2056.00,38263.20 2086.47,38276.31 2117.96,38286.76 2150.22,38294.48 2183.02,38299.41 2216.13,38301.52 2249.29,38300.79 2282.27,38297.23 2314.83,38290.86 2346.98,38281.65 6468.37,36907.85">
        <lane id="-e53_0" index="0" allow="ship" speed="8.00" length="6421.89" width="50.00" shape="592.63,37194.20 2012.83,38208.63 2039.51,38226.01 2066.86,38240.66 2095.37,38252.92 2124.82,38262.70 2154.99,38269.92 2185.68,38274.53 2216.65,38276.51 2247.67,38275.82 2278.52,38272.49 2308.98,38266.53 2339.58,38257.76 6450.84,36887.34"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="535.0"/>
    </edge>
    <edge id="-e54" from="n49" to="n42" priority="1" shape="10056.87,41000.46 9851.50,40589.72 9838.64,40561.35 9827.89,40531.87 9819.42,40501.65 9813.27,40470.87 9809.50,40439.95 9580.17,37687.93 9576.36,37657.10 9570.16,37626.92 9561.52,37597.09 9337.05,36923.66">
        <lane id="-e54_0" index="0" allow="ship" speed="8.00" length="3970.35" width="50.00" shape="10030.77,41004.16 9828.92,40600.48 9815.48,40570.81 9804.08,40539.53 9795.09,40507.48 9788.56,40474.84 9784.63,40442.50 9555.29,37690.50 9551.67,37661.15 9545.87,37632.92 9537.64,37604.52 9378.11,37125.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1071.8"/>
    </edge>
    <edge id="-e55" from="n50" to="n49" priority="1" shape="11014.94,44594.20 10301.16,42214.93 10296.06,42196.37 10291.85,42177.59 10055.79,40997.33">
        <lane id="-e55_0" index="0" allow="ship" speed="8.00" length="3365.89" width="50.00" shape="10889.20,44262.06 10277.13,42221.84 10271.80,42202.42 10267.39,42182.78 10032.92,41010.44"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="-e56" from="n52" to="n51" priority="1" shape="28283.79,46027.58 28960.68,44673.80 28973.35,44645.80 28983.81,44616.96 28992.00,44587.40 28997.89,44557.30 29001.44,44526.83 29002.63,44496.12 29002.63,44276.92 29001.40,44245.71 28997.74,44214.75 28991.65,44184.17 28983.19,44154.17 28972.40,44124.92 28959.35,44096.60 28944.11,44069.40 28926.79,44043.48 28907.49,44019.00 28886.29,43996.06 28883.59,43993.36 28873.98,43982.92 28865.22,43971.67 28857.43,43959.74 28850.64,43947.20 28844.92,43934.15 28840.29,43920.67 28836.79,43906.85 28834.44,43892.79 28833.27,43878.59 28833.27,43864.33 28834.44,43850.13 28836.79,43836.07 28840.29,43822.25 28844.92,43808.77 28850.64,43795.72 28857.43,43783.18 28865.22,43771.25 28873.98,43760.00 28883.59,43749.56 28936.68,43696.47 28957.55,43673.92 28976.59,43649.86 28993.71,43624.41 29008.82,43597.72 29021.82,43569.93 29032.66,43541.18 29221.95,42973.30 29230.83,42942.57 29237.21,42911.29 29241.06,42879.59 29242.34,42847.63 29242.34,42792.80 29241.46,42770.27 29238.81,42747.94 29234.43,42725.88 29228.32,42704.23 29220.54,42683.13 29211.12,42662.71 29200.13,42643.09 29187.64,42624.39 29173.72,42606.73 29158.41,42590.17 29003.49,42435.25">
        <lane id="-e56_0" index="0" allow="ship" speed="8.00" length="3840.03" width="11.79" shape="28341.37,45899.25 28955.36,44671.26 28967.89,44643.58 28978.19,44615.17 28986.26,44586.05 28992.06,44556.39 28995.56,44526.38 28996.73,44496.01 28996.73,44277.03 28995.52,44246.17 28991.91,44215.67 28985.92,44185.55 28977.58,44155.99 28966.95,44127.17 28954.09,44099.28 28939.08,44072.49 28922.02,44046.95 28903.01,44022.83 28882.04,44000.15 28879.33,43997.44 28869.47,43986.73 28860.42,43975.10 28852.36,43962.76 28845.34,43949.79 28839.42,43936.29 28834.63,43922.35 28831.02,43908.06 28828.59,43893.52 28827.37,43878.83 28827.37,43864.09 28828.59,43849.40 28831.02,43834.86 28834.63,43820.57 28839.42,43806.63 28845.34,43793.13 28852.36,43780.16 28860.42,43767.82 28869.47,43756.19 28879.33,43745.48 28932.43,43692.38 28953.07,43670.08 28971.83,43646.38 28988.69,43621.31 29003.58,43595.01 29016.38,43567.64 29027.10,43539.20 29216.32,42971.55 29225.11,42941.16 29231.39,42910.34 29235.17,42879.12 29236.45,42847.51 29236.45,42792.91 29235.58,42770.73 29232.99,42748.86 29228.69,42727.26 29222.71,42706.06 29215.09,42685.39 29205.87,42665.39 29195.10,42646.17 29182.87,42627.86 29169.23,42610.56 29154.16,42594.26 28999.32,42439.42"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="47.2"/>
    </edge>
    <edge id="-e57" from="n54" to="n53" priority="1" shape="14854.81,43871.46 14854.81,43631.74">
        <lane id="-e57_0" index="0" allow="ship" speed="8.00" length="109.19" width="30.21" shape="14839.70,43740.93 14839.70,43631.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="-e58" from="n54" to="n55" priority="1" shape="14861.02,43868.77 15340.45,43629.06">
        <lane id="-e58_0" index="0" allow="ship" speed="8.00" length="406.38" width="12.03" shape="14974.28,43805.42 15337.76,43623.68"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="-e59" from="n56" to="n54" priority="1" shape="14374.09,44342.05 14853.52,43862.62">
        <lane id="-e59_0" index="0" allow="ship" speed="8.00" length="311.38" width="50.00" shape="14565.60,44115.19 14785.78,43895.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="487.8"/>
    </edge>
    <edge id="-e6" from="n6" to="n5" priority="1" shape="9816.48,13663.36 10047.27,12970.97 10057.43,12943.76 10069.48,12917.35 10776.02,11504.28">
        <lane id="-e6_0" index="0" allow="ship" speed="8.00" length="1818.19" width="50.00" shape="9857.54,13461.12 10023.70,12962.64 10034.31,12934.19 10046.92,12906.56 10597.90,11804.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1399.8"/>
    </edge>
    <edge id="-e60" from="n57" to="n56" priority="1" shape="12219.90,46257.43 13103.69,45815.54 13131.88,45799.96 13158.48,45782.25 13183.53,45762.41 13206.86,45740.58 13228.48,45716.71 14373.33,44342.89">
        <lane id="-e60_0" index="0" allow="ship" speed="8.00" length="2285.71" width="50.00" shape="12524.81,46077.03 13092.05,45793.41 13118.89,45778.58 13143.77,45762.01 13167.20,45743.46 13189.02,45723.03 13209.60,45700.30 14170.22,44547.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="652.9"/>
    </edge>
    <edge id="-e61" from="n58" to="n56" priority="1" shape="19648.40,48914.86 15580.58,45325.61 15566.04,45313.39 14375.12,44360.65">
        <lane id="-e61_0" index="0" allow="ship" speed="8.00" length="6438.36" width="50.00" shape="19456.66,48779.01 15564.27,45344.56 15550.19,45332.72 14590.51,44564.98"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="208.8"/>
    </edge>
    <edge id="-e62" from="n59" to="n50" priority="1" shape="7905.37,46017.55 11021.67,44579.26">
        <lane id="-e62_0" index="0" allow="ship" speed="8.00" length="3019.67" width="50.00" shape="7947.81,45970.43 10689.55,44705.01"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="-e63" from="n57" to="n50" priority="1" shape="12215.32,46275.88 11016.74,44597.87">
        <lane id="-e63_0" index="0" allow="ship" speed="8.00" length="1356.97" width="50.00" shape="11989.56,46002.83 11200.84,44898.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="-e64" from="n60" to="n59" priority="1" shape="10059.21,53451.24 10355.58,53154.87 10377.27,53131.32 10396.81,53106.28 10414.23,53079.71 10429.41,53051.81 10442.26,53022.77 10452.68,52992.76 10460.62,52962.00 10466.00,52930.70 10468.81,52899.06 10469.01,52867.30 10466.62,52835.63 10461.63,52804.26 10454.10,52773.40 10443.98,52743.02 7898.92,46033.33">
        <lane id="-e64_0" index="0" allow="ship" speed="8.00" length="7502.61" width="50.00" shape="10359.29,53113.73 10376.47,53091.71 10392.76,53066.86 10406.96,53040.76 10418.98,53013.59 10428.73,52985.52 10436.15,52956.75 10441.19,52927.47 10443.82,52897.87 10444.01,52868.16 10441.77,52838.54 10437.10,52809.19 10430.05,52780.33 10420.42,52751.41 7896.22,46096.69"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="-e65" from="n61" to="n52" priority="1" shape="25169.25,52499.90 25821.80,52064.86 25847.29,52046.38 25871.21,52025.96 25893.45,52003.72 25913.86,51979.80 25932.35,51954.32 27259.05,49964.27 27276.44,49935.64 27291.35,49905.69 27303.70,49874.60 27313.39,49842.58 27320.37,49809.86 27324.57,49776.66 27325.98,49743.20 27325.98,48933.94 27324.98,48905.67 27321.97,48877.54 27114.56,47425.66 27111.19,47392.02 27110.67,47358.18 27113.00,47324.41 27118.16,47290.97 27126.12,47258.07 27136.82,47225.96 27150.19,47194.87 27166.13,47165.02 27184.53,47136.61 27205.25,47109.85 27228.13,47084.96 28285.31,46027.78">
        <lane id="-e65_0" index="0" allow="ship" speed="8.00" length="7292.81" width="6.34" shape="25443.64,52313.16 25819.99,52062.26 25845.32,52043.88 25869.06,52023.63 25891.12,52001.57 25911.37,51977.84 25929.74,51952.51 27256.37,49962.56 27273.66,49934.11 27288.45,49904.40 27300.70,49873.55 27310.32,49841.79 27317.24,49809.33 27321.41,49776.40 27322.81,49743.14 27322.81,48934.00 27321.81,48905.89 27318.82,48877.93 27111.41,47426.04 27108.02,47392.20 27107.50,47358.09 27109.84,47324.06 27115.05,47290.35 27123.07,47257.20 27133.86,47224.84 27147.33,47193.50 27163.40,47163.41 27181.94,47134.77 27202.82,47107.80 27225.84,47082.76 28182.64,46125.96"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="-e66" from="n62" to="n52" priority="1" shape="31164.41,49865.74 31041.82,49988.33 31018.67,50009.72 30993.88,50029.26 30967.64,50046.80 30940.10,50062.22 30911.44,50075.44 30881.83,50086.36 30851.45,50094.93 30820.49,50101.09 30789.15,50104.79 30757.65,50106.03 30609.51,50106.03 30578.01,50104.79 30546.67,50101.09 30515.71,50094.93 30485.34,50086.36 30455.72,50075.44 30427.06,50062.22 30399.52,50046.80 30373.28,50029.26 30348.49,50009.72 30325.34,49988.33 30287.48,49950.46 30271.98,49933.70 30257.82,49915.73 30245.11,49896.71 30233.93,49876.75 30224.36,49855.98 30216.44,49834.52 30210.23,49812.50 30205.77,49790.06 30203.08,49767.35 30202.18,49744.53 30202.18,49706.77 30200.87,49674.54 30196.97,49642.55 30190.49,49610.99 30181.48,49580.05 30169.98,49549.91 29513.55,48018.24 29500.56,47990.84 29485.54,47964.55 29468.56,47939.47 29449.72,47915.76 29429.11,47893.52 29361.03,47825.43 29339.63,47802.28 29320.09,47777.50 29302.55,47751.25 29287.13,47723.71 29273.92,47695.05 29262.99,47665.44 29254.42,47635.06 29248.27,47604.10 29244.56,47572.76 29243.32,47541.26 29243.32,46948.09 29241.90,46914.53 29237.67,46881.26 29230.66,46848.45 29220.90,46816.36 29208.48,46785.20 29193.48,46755.20 29176.00,46726.57 29156.18,46699.51 29134.15,46674.21 29110.07,46650.86 29084.07,46629.60 28285.24,46030.48">
        <lane id="-e66_0" index="0" allow="ship" speed="8.00" length="5483.52" width="7.88" shape="31167.19,49868.53 31044.55,49991.17 31021.23,50012.72 30996.20,50032.45 30969.70,50050.16 30941.89,50065.74 30912.95,50079.08 30883.05,50090.11 30852.37,50098.76 30821.11,50104.98 30789.46,50108.73 30757.73,50109.97 30609.44,50109.97 30577.70,50108.73 30546.05,50104.98 30514.79,50098.76 30484.12,50090.11 30454.21,50079.08 30425.27,50065.74 30397.46,50050.16 30370.96,50032.45 30345.93,50012.72 30322.61,49991.17 30284.64,49953.20 30268.98,49936.26 30254.63,49918.05 30241.75,49898.77 30230.42,49878.54 30220.71,49857.49 30212.69,49835.73 30206.39,49813.42 30201.87,49790.68 30199.15,49767.66 30198.24,49744.61 30198.24,49706.85 30196.94,49674.86 30193.08,49643.19 30186.66,49611.94 30177.74,49581.31 30166.33,49551.39 29509.96,48019.86 29497.06,47992.67 29482.19,47966.63 29465.38,47941.81 29446.73,47918.33 29426.28,47896.25 29358.18,47828.16 29336.63,47804.84 29316.90,47779.81 29299.19,47753.31 29283.62,47725.50 29270.27,47696.56 29259.24,47666.66 29250.59,47635.98 29244.37,47604.72 29240.63,47573.07 29239.38,47541.34 29239.38,46948.17 29237.97,46914.86 29233.79,46881.92 29226.84,46849.44 29217.18,46817.67 29204.88,46786.81 29190.03,46757.11 29172.73,46728.76 29153.10,46701.97 29131.29,46676.93 29107.45,46653.81 29081.64,46632.70 28399.99,46121.46"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="31.5"/>
    </edge>
    <edge id="-e67" from="n63" to="n57" priority="1" shape="12212.99,49145.20 12212.99,46268.61">
        <lane id="-e67_0" index="0" allow="ship" speed="8.00" length="2534.50" width="50.00" shape="12187.99,49141.74 12187.99,46607.24"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="-e68" from="n61" to="n58" priority="1" shape="25167.30,52506.87 24745.81,52296.13 24717.31,52280.42 24690.05,52262.39 24664.34,52242.24 24640.41,52220.16 23995.01,51574.76 23976.81,51555.32 23959.86,51534.65 23944.37,51512.99 23066.42,50196.07 23046.25,50168.47 23023.85,50142.82 22999.32,50119.20 22972.84,50097.79 22944.61,50078.75 22914.72,50062.15 22555.95,49882.77 22530.45,49871.13 22504.18,49861.32 19654.67,48911.48">
        <lane id="-e68_0" index="0" allow="ship" speed="8.00" length="6164.23" width="25.30" shape="24901.31,52388.02 24739.93,52307.33 24710.75,52291.25 24682.65,52272.66 24656.13,52251.88 24631.65,52229.29 23985.92,51583.56 23967.29,51563.67 23949.82,51542.35 23933.96,51520.18 23056.05,50203.31 23036.36,50176.38 23014.68,50151.55 22990.94,50128.69 22965.31,50107.97 22937.99,50089.54 22908.82,50073.34 22550.50,49894.18 22525.60,49882.82 22499.97,49873.25 20016.38,49045.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="101.2"/>
    </edge>
    <edge id="-e69" from="n64" to="n63" priority="1" shape="12692.50,53461.46 12213.07,49146.58">
        <lane id="-e69_0" index="0" allow="ship" speed="8.00" length="3968.14" width="50.00" shape="12626.81,53096.65 12188.60,49152.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="-e7" from="n8" to="n7" priority="1" shape="18696.89,15580.45 19732.91,15373.25 19763.17,15365.95 19792.69,15356.32 19821.35,15344.41 19848.99,15330.29 19875.44,15314.05 19900.54,15295.78 19924.12,15275.59 19946.04,15253.62 19966.18,15230.00 19984.45,15204.79 20304.69,14724.43 20321.98,14695.98 20336.78,14666.26 20349.03,14635.40 20358.65,14603.63 20365.57,14571.16 20369.74,14538.23 20371.14,14504.96 20371.14,14312.52 20369.92,14281.41 20366.27,14250.58 20360.21,14220.14 20351.79,14190.26 20341.05,14161.14 20328.05,14132.95 20312.88,14105.87 20295.64,14080.06 20276.42,14055.69 20255.29,14032.82 19977.77,13755.30 19962.16,13738.42 19947.86,13720.28 19935.04,13701.09 19923.75,13680.94 19914.09,13659.98 19906.10,13638.32 19899.83,13616.09 19895.33,13593.45 19892.61,13570.52 19891.71,13547.45 19892.61,13524.38 19895.33,13501.45 19899.83,13478.81 19906.10,13456.59 19914.09,13434.93 19923.75,13413.96 19935.04,13393.82 19947.86,13374.62 19962.16,13356.49 19977.77,13339.60 20495.13,12822.23 20518.40,12800.73 20543.35,12781.06 20569.77,12763.40 20597.50,12747.88 20626.35,12734.57 20656.16,12723.58 20686.75,12714.95 20717.91,12708.75 20749.47,12705.02 20781.12,12703.77 21240.16,12703.77 21270.77,12702.59 21301.10,12699.06 21331.08,12693.19 21360.51,12685.03 21389.22,12674.63 21417.13,12662.00 21754.04,12493.54 21783.63,12480.21 21814.27,12469.26 21845.70,12460.81 21877.61,12454.94 23491.46,12224.39">
        <lane id="-e7_0" index="0" allow="ship" speed="8.00" length="7063.22" width="18.70" shape="18989.23,15512.45 19730.90,15364.11 19760.63,15356.94 19789.44,15347.55 19817.42,15335.92 19844.41,15322.13 19870.24,15306.27 19894.74,15288.43 19917.76,15268.73 19939.17,15247.28 19958.82,15224.21 19976.77,15199.45 20296.80,14719.41 20313.79,14691.46 20328.23,14662.44 20340.20,14632.32 20349.59,14601.30 20356.34,14569.60 20360.42,14537.44 20361.79,14504.77 20361.79,14312.70 20360.59,14282.14 20357.03,14252.05 20351.12,14222.32 20342.89,14193.16 20332.40,14164.72 20319.71,14137.20 20304.90,14110.76 20288.07,14085.56 20269.31,14061.76 20248.55,14039.31 19971.03,13761.78 19955.04,13744.49 19940.29,13725.78 19927.06,13705.98 19915.42,13685.19 19905.44,13663.56 19897.20,13641.21 19890.73,13618.28 19886.08,13594.91 19883.28,13571.26 19882.35,13547.45 19883.28,13523.65 19886.08,13499.99 19890.73,13476.62 19897.20,13453.70 19905.44,13431.35 19915.42,13409.71 19927.06,13388.93 19940.29,13369.12 19955.04,13350.41 19971.03,13333.12 20488.65,12815.49 20512.32,12793.61 20537.85,12773.49 20564.88,12755.42 20593.25,12739.54 20622.77,12725.93 20653.27,12714.68 20684.56,12705.85 20716.45,12699.51 20748.73,12695.69 20780.94,12694.42 21239.98,12694.42 21270.05,12693.26 21299.66,12689.81 21328.93,12684.09 21357.66,12676.12 21385.69,12665.96 21413.11,12653.55 21750.03,12485.09 21780.13,12471.53 21811.48,12460.33 21843.64,12451.69 21876.10,12445.71 23490.13,12215.13"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="74.8"/>
    </edge>
    <edge id="-e70" from="n75" to="n60" priority="1" shape="7449.32,53648.98 10067.09,53447.62">
        <lane id="-e70_0" index="0" allow="ship" speed="8.00" length="2135.63" width="50.00" shape="7613.66,53611.27 9743.01,53447.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="-e71" from="n64" to="n60" priority="1" shape="12704.92,53472.58 10068.05,53472.58">
        <lane id="-e71_0" index="0" allow="ship" speed="8.00" length="1816.15" width="50.00" shape="12335.09,53497.58 10518.94,53497.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="817.9"/>
    </edge>
    <edge id="-e72" from="n66" to="n64" priority="1" shape="13172.02,57533.19 13399.65,56167.43 13403.29,56139.35 13404.87,56111.31 13404.42,56083.22 13401.93,56055.24 13397.39,56027.29 12956.18,53821.26 12948.40,53789.40 12938.06,53758.54 12925.17,53728.67 12909.82,53699.98 12892.11,53672.68 12872.17,53646.96 12849.97,53622.81 12696.08,53468.92">
        <lane id="-e72_0" index="0" allow="ship" speed="8.00" length="3502.73" width="50.00" shape="13207.99,57165.30 13374.91,56163.77 13378.38,56137.04 13379.86,56110.80 13379.43,56084.53 13377.11,56058.36 13372.78,56031.75 12931.77,53826.68 12924.37,53796.34 12914.69,53767.48 12902.63,53739.54 12896.12,53727.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="-e73" from="n76" to="n75" priority="1" shape="8695.33,56324.17 8943.26,56324.17 8973.90,56322.96 9004.12,56319.38 9033.96,56313.45 9063.24,56305.19 9091.79,56294.66 9119.42,56281.92 9145.97,56267.05 9171.26,56250.15 9195.16,56231.32 9217.68,56210.50 9941.88,55486.30 9962.70,55463.77 9981.54,55439.88 9998.44,55414.58 10013.31,55388.03 10026.04,55360.40 10036.58,55331.86 10044.83,55302.58 10050.77,55272.73 10054.35,55242.52 10055.55,55211.87 10055.55,54584.87 10054.35,54554.22 10050.77,54524.01 10044.83,54494.17 10036.58,54464.89 10026.04,54436.34 10013.31,54408.71 9998.44,54382.16 9981.54,54356.87 9962.70,54332.97 9941.88,54310.45 9910.31,54278.88 9888.09,54258.31 9864.53,54239.68 9839.60,54222.93 9813.44,54208.17 9786.22,54195.47 9758.10,54184.92 9729.25,54176.57 9699.28,54170.38 7447.58,53673.65">
        <lane id="-e73_0" index="0" allow="ship" speed="8.00" length="4969.89" width="50.00" shape="8876.99,56299.17 8942.77,56299.17 8971.94,56298.02 9000.21,56294.67 9028.12,56289.12 9055.51,56281.40 9082.21,56271.54 9108.06,56259.63 9132.89,56245.72 9156.56,56229.91 9178.91,56212.29 9200.35,56192.47 9923.86,55468.96 9943.68,55447.52 9961.30,55425.17 9977.11,55401.51 9991.01,55376.68 10002.93,55350.83 10012.78,55324.13 10020.51,55296.73 10026.06,55268.82 10029.40,55240.56 10030.55,55211.38 10030.55,54585.36 10029.40,54556.19 10026.06,54527.92 10020.51,54500.01 10012.78,54472.62 10002.93,54445.91 9991.01,54420.07 9977.11,54395.24 9961.30,54371.57 9943.68,54349.22 9923.86,54327.78 9892.97,54296.90 9871.82,54277.32 9849.78,54259.89 9826.46,54244.23 9801.99,54230.41 9776.53,54218.53 9750.23,54208.66 9723.24,54200.86 9694.06,54194.82 7618.19,53736.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e74" from="n68" to="n65" priority="1" shape="5270.32,55853.81 5632.53,55491.61 5653.65,55468.75 5672.86,55444.39 5690.10,55418.59 5705.26,55391.52 5718.25,55363.34 5728.99,55334.23 5737.41,55304.37 5743.47,55273.93 5747.11,55243.12 5748.34,55212.02 5748.34,54824.25 5749.58,54792.58 5753.32,54761.01 5759.52,54729.83 5768.15,54699.24 5779.15,54669.42 5792.46,54640.55 5807.99,54612.81 5825.65,54586.38 5845.33,54561.42 5866.84,54538.15 6201.23,54203.76 6220.62,54185.61 6241.21,54168.72 6262.81,54153.28 6949.07,53695.77">
        <lane id="-e74_0" index="0" allow="ship" speed="8.00" length="2656.15" width="19.34" shape="5263.48,55846.98 5625.56,55484.90 5646.29,55462.47 5665.03,55438.70 5681.85,55413.53 5696.64,55387.12 5709.31,55359.64 5719.79,55331.24 5728.00,55302.11 5733.91,55272.42 5737.47,55242.36 5738.67,55211.83 5738.67,54824.06 5739.93,54791.82 5743.76,54759.50 5750.11,54727.57 5758.94,54696.25 5770.21,54665.71 5783.83,54636.16 5799.74,54607.76 5817.82,54580.70 5837.97,54555.13 5859.87,54531.44 6194.51,54196.81 6214.24,54178.33 6235.33,54161.04 6257.31,54145.32 6734.57,53827.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="-e75" from="n66" to="n76" priority="1" shape="13181.13,57547.32 8692.10,56348.74">
        <lane id="-e75_0" index="0" allow="ship" speed="8.00" length="4083.99" width="50.00" shape="12818.37,57476.34 8872.60,56422.81"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e76" from="n69" to="n66" priority="1" shape="13891.32,60654.35 13172.17,57538.05">
        <lane id="-e76_0" index="0" allow="ship" speed="8.00" length="2525.97" width="50.00" shape="13791.71,60333.91 13223.72,57872.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="-e77" from="n70" to="n69" priority="1" shape="11976.94,62560.43 13894.66,60642.70">
        <lane id="-e77_0" index="0" allow="ship" speed="8.00" length="2331.00" width="50.00" shape="11959.26,62542.75 13607.52,60894.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="818.8"/>
    </edge>
    <edge id="-e78" from="n71" to="n69" priority="1" shape="16048.81,65448.89 15583.26,63586.67 15575.61,63560.11 15566.18,63534.37 15554.95,63509.35 15541.88,63485.00 13892.70,60657.84">
        <lane id="-e78_0" index="0" allow="ship" speed="8.00" length="4914.50" width="50.00" shape="16024.56,65454.95 15559.11,63593.17 15551.83,63567.88 15543.01,63543.80 15532.51,63520.40 15520.06,63497.22 14063.12,60999.60"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="484.6"/>
    </edge>
    <edge id="-e79" from="n72" to="n17" priority="1" shape="17409.37,23502.05 17502.21,23734.17">
        <lane id="-e79_0" index="0" allow="ship" speed="8.00" length="86.80" width="12.85" shape="17446.27,23577.00 17478.51,23657.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="-e8" from="n10" to="n9" priority="1" shape="4785.47,13676.15 4545.76,13436.43">
        <lane id="-e8_0" index="0" allow="ship" speed="8.00" length="200.12" width="50.00" shape="4669.58,13595.62 4528.08,13454.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="665.3"/>
    </edge>
    <edge id="-e80" from="n73" to="n21" priority="1" shape="6410.96,25467.02 6484.63,25890.66">
        <lane id="-e80_0" index="0" allow="ship" speed="8.00" length="255.23" width="50.00" shape="6459.97,25602.95 6503.70,25854.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="-e81" from="n74" to="n26" priority="1" shape="15313.58,33904.22 15825.73,34518.80">
        <lane id="-e81_0" index="0" allow="ship" speed="8.00" length="563.25" width="23.47" shape="15401.95,33991.94 15762.54,34424.64"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="-e82" from="n75" to="n65" priority="1" shape="7451.23,53673.91 6952.71,53712.26">
        <lane id="-e82_0" index="0" allow="ship" speed="8.00" length="229.67" width="50.00" shape="7288.01,53711.54 7059.02,53729.15"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="-e83" from="n76" to="n67" priority="1" shape="8695.33,56349.17 8150.33,56349.17">
        <lane id="-e83_0" index="0" allow="ship" speed="8.00" length="364.15" width="50.00" shape="8514.47,56374.17 8150.33,56374.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="-e9" from="n6" to="n10" priority="1" shape="9828.33,13679.81 4794.31,13679.81">
        <lane id="-e9_0" index="0" allow="ship" speed="8.00" length="4612.99" width="50.00" shape="9606.03,13704.81 4993.05,13704.81"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="e0" from="n0" to="n1" priority="1" shape="16312.64,7.05 15114.07,4082.22">
        <lane id="e0_0" index="0" allow="ship" speed="8.00" length="3889.34" width="50.00" shape="16336.63,14.11 15239.19,3745.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1560.7"/>
    </edge>
    <edge id="e1" from="n2" to="n3" priority="1" shape="10797.82,3126.41 7798.67,7971.20 7779.19,7999.88 7757.19,8027.01 7732.97,8052.18 7706.71,8075.22 7678.59,8095.95 7648.82,8114.22 7617.61,8129.92 7585.18,8142.91 7551.78,8153.12 7517.62,8160.46 7482.97,8164.89 7448.34,8166.35 6951.75,8166.35">
        <lane id="e1_0" index="0" allow="ship" speed="8.00" length="6427.92" width="50.00" shape="10795.72,3177.31 7819.65,7984.81 7799.27,8014.80 7775.94,8043.58 7750.25,8070.28 7722.39,8094.71 7692.57,8116.70 7661.00,8136.08 7627.89,8152.73 7593.50,8166.51 7558.07,8177.34 7521.84,8185.12 7485.09,8189.82 7448.87,8191.35 7118.09,8191.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="1" shape="4806.21,13663.48 6963.65,20375.52">
        <lane id="e10_0" index="0" allow="ship" speed="8.00" length="6465.77" width="50.00" shape="4890.83,13845.04 6869.41,20000.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>
    <edge id="e11" from="n6" to="n12" priority="1" shape="9840.83,13667.31 9840.83,14146.74">
        <lane id="e11_0" index="0" allow="ship" speed="8.00" length="63.88" width="50.00" shape="9865.83,13889.61 9865.83,13953.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1267.9"/>
    </edge>
    <edge id="e12" from="n12" to="n13" priority="1" shape="9835.27,14136.34 12608.71,15985.30 12637.14,16006.07 12663.88,16029.39 12688.52,16054.92 12710.88,16082.47 12730.79,16111.85 12748.09,16142.82 12762.57,16174.92 13195.96,17258.40">
        <lane id="e12_0" index="0" allow="ship" speed="8.00" length="4209.75" width="50.00" shape="10024.73,14232.60 12623.02,15964.80 12652.76,15986.52 12681.12,16011.26 12707.26,16038.33 12730.97,16067.56 12752.09,16098.71 12770.44,16131.57 12785.58,16165.14 13092.04,16931.28"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="842.5"/>
    </edge>
    <edge id="e13" from="n12" to="n14" priority="1" shape="9837.17,14155.58 9655.69,14337.06 9634.26,14360.31 9614.92,14385.01 9597.66,14411.20 9582.56,14438.70 9569.64,14467.56 9120.79,15589.68">
        <lane id="e13_0" index="0" allow="ship" speed="8.00" length="1391.83" width="50.00" shape="9705.63,14322.48 9673.73,14354.38 9653.32,14376.51 9635.24,14399.62 9619.08,14424.12 9604.97,14449.84 9592.66,14477.32 9147.56,15590.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="822.6"/>
    </edge>
    <edge id="e14" from="n14" to="n15" priority="1" shape="9121.65,15585.99 8886.18,18647.06 8885.05,18673.81 8885.74,18700.35 8888.25,18726.79 8892.59,18753.20 9121.45,19897.46">
        <lane id="e14_0" index="0" allow="ship" speed="8.00" length="3966.07" width="50.00" shape="9145.84,15597.45 8911.14,18648.55 8910.06,18674.01 8910.71,18698.84 8913.05,18723.57 8917.19,18748.72 9075.13,19538.39"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="568.7"/>
    </edge>
    <edge id="e15" from="n8" to="n16" priority="1" shape="18697.81,15597.53 18598.05,15597.53 18572.32,15598.54 18547.00,15601.54 18521.99,15606.52 18497.44,15613.44 18473.51,15622.27 18450.35,15632.94 18428.10,15645.40 18406.90,15659.57 18386.87,15675.36 18367.96,15692.84 17268.35,16792.45">
        <lane id="e15_0" index="0" allow="ship" speed="8.00" length="1264.99" width="50.00" shape="18413.18,15686.45 18403.12,15694.39 18385.29,15710.86 17517.04,16579.12"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1299.0"/>
    </edge>
    <edge id="e16" from="n16" to="n13" priority="1" shape="17265.10,16794.79 16390.49,17232.10 16361.67,17245.14 16331.71,17256.00 16301.00,17264.52 16269.73,17270.63 16238.07,17274.32 16206.47,17275.54 13184.35,17275.54">
        <lane id="e16_0" index="0" allow="ship" speed="8.00" length="3441.10" width="50.00" shape="16919.68,16995.46 16401.23,17254.68 16371.10,17268.32 16339.32,17279.83 16306.75,17288.87 16273.58,17295.35 16240.00,17299.26 16206.95,17300.54 13546.85,17300.54"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1241.8"/>
    </edge>
    <edge id="e17" from="n16" to="n72" priority="1" shape="17272.01,16783.34 17418.88,23502.97">
        <lane id="e17_0" index="0" allow="ship" speed="8.00" length="6026.75" width="50.00" shape="17305.72,17181.40 17437.41,23206.70"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="1778.2"/>
    </edge>
    <edge id="e18" from="n13" to="n18" priority="1" shape="13196.85,17263.04 13196.85,17576.54 13198.06,17607.19 13201.63,17637.40 13207.57,17667.25 13215.83,17696.53 13226.36,17725.07 13239.10,17752.70 13253.96,17779.25 13270.87,17804.55 13289.70,17828.44 13310.52,17850.96 13398.27,17938.71 13420.91,17963.29 13441.64,17989.83 13459.99,18017.76 14153.93,19174.33">
        <lane id="e18_0" index="0" allow="ship" speed="8.00" length="1515.68" width="50.00" shape="13225.38,17625.38 13226.34,17633.49 13231.90,17661.40 13239.62,17688.80 13249.47,17715.50 13261.39,17741.35 13275.29,17766.18 13291.11,17789.84 13308.73,17812.19 13328.55,17833.63 13416.31,17921.39 13439.99,17947.10 13461.97,17975.25 13481.16,18004.46 14021.05,18904.27"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="882.6"/>
    </edge>
    <edge id="e19" from="n18" to="n72" priority="1" shape="14145.89,19178.98 14625.32,19898.13 15091.32,20597.14 15105.22,20616.68 15120.27,20635.34 16532.77,22283.26 16553.55,22305.70 16697.56,22449.71 16714.10,22465.01 16731.75,22478.92 16750.43,22491.40 16770.03,22502.38 16790.44,22511.78 16811.52,22519.56 16833.14,22525.66 16855.18,22530.04 16877.49,22532.68 16900.07,22533.57 16915.25,22534.22 16930.44,22536.17 16945.42,22539.40 16960.07,22543.89 16974.28,22549.61 16987.96,22556.51 17000.99,22564.56 17013.30,22573.68 17024.80,22583.81 17035.38,22594.88 17045.00,22606.81 17053.56,22619.52 17061.01,22632.90 17067.27,22646.81 17409.37,23502.05">
        <lane id="e19_0" index="0" allow="ship" speed="8.00" length="4914.51" width="12.85" shape="14317.61,19424.99 14630.66,19894.57 15096.62,20593.49 15110.34,20612.80 15125.21,20631.24 16537.57,22278.99 16558.18,22301.24 16702.01,22445.08 16718.28,22460.12 16735.53,22473.72 16753.79,22485.92 16772.95,22496.65 16792.90,22505.84 16813.50,22513.45 16834.64,22519.41 16856.18,22523.69 16878.00,22526.27 16900.33,22527.15 16915.79,22527.81 16931.53,22529.83 16947.04,22533.17 16962.21,22537.83 16976.93,22543.75 16991.10,22550.90 17004.60,22559.23 17017.35,22568.68 17029.25,22579.17 17040.22,22590.64 17050.17,22603.00 17059.04,22616.15 17066.76,22630.02 17073.19,22644.30 17302.35,23217.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="e2" from="n2" to="n1" priority="1" shape="10789.91,3107.63 15104.79,4066.49">
        <lane id="e2_0" index="0" allow="ship" speed="8.00" length="4009.89" width="50.00" shape="10838.67,3092.85 14753.07,3962.72"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="940.0"/>
    </edge>
    <edge id="e20" from="n15" to="n11" priority="1" shape="9111.90,19912.11 6954.46,20391.55">
        <lane id="e20_0" index="0" allow="ship" speed="8.00" length="1491.90" width="50.00" shape="8764.74,20014.87 7308.36,20338.51"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="3542.8"/>
    </edge>
    <edge id="e21" from="n15" to="n19" priority="1" shape="9117.42,19897.17 9354.41,20608.16 9359.60,20624.94 10316.10,23972.69">
        <lane id="e21_0" index="0" allow="ship" speed="8.00" length="3591.60" width="34.69" shape="9247.19,20231.64 9370.93,20602.85 9376.23,20620.00 10250.49,23679.92"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="138.8"/>
    </edge>
    <edge id="e22" from="n20" to="n11" priority="1" shape="5513.46,20366.84 6951.75,20366.84">
        <lane id="e22_0" index="0" allow="ship" speed="8.00" length="978.25" width="50.00" shape="5587.76,20341.84 6566.01,20341.84"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="e23" from="n20" to="n73" priority="1" shape="5525.77,20377.20 6410.96,25467.02">
        <lane id="e23_0" index="0" allow="ship" speed="8.00" length="4951.00" width="50.00" shape="5563.13,20446.13 6411.44,25323.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="e24" from="n11" to="n73" priority="1" shape="6964.18,20380.69 6411.07,25470.51">
        <lane id="e24_0" index="0" allow="ship" speed="8.00" length="4594.14" width="50.00" shape="6949.09,20750.89 6452.77,25318.14"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="2814.6"/>
    </edge>
    <edge id="e25" from="n22" to="n23" priority="1" shape="38354.48,20871.27 38179.92,20871.27 38148.54,20872.54 38117.60,20876.29 38087.07,20882.51 38056.90,20891.24 36770.23,21320.13 36741.99,21330.77 36714.88,21343.46 36688.83,21358.20 36663.99,21374.91 36640.51,21393.49 36618.37,21413.98 35521.73,22510.62 35500.12,22534.07 35480.65,22559.01 35463.14,22585.66 34807.26,23678.79 34791.00,23703.79 34772.81,23727.73 34752.93,23750.27 34731.46,23771.31 34708.70,23790.58 31472.00,26333.70 31446.31,26352.32 31419.04,26369.03 31390.57,26383.57 31361.05,26395.86 31330.90,26405.75 29828.07,26835.13 29796.75,26845.53 29766.66,26858.43 29737.76,26873.83 29710.27,26891.61 29684.38,26911.65 29660.08,26933.98 29493.84,27100.22">
        <lane id="e25_0" index="0" allow="ship" speed="8.00" length="10788.31" width="50.00" shape="38354.48,20896.27 38180.43,20896.27 38150.55,20897.48 38121.61,20900.98 38093.05,20906.81 38064.32,20915.11 36778.60,21343.69 36751.71,21353.82 36726.35,21365.69 36701.98,21379.48 36678.74,21395.11 36656.79,21412.49 36635.70,21432.00 35539.77,22527.94 35519.20,22550.26 35500.99,22573.59 35484.32,22598.96 34828.47,23692.04 34811.45,23718.19 34792.17,23743.58 34771.08,23767.49 34748.31,23789.80 34724.50,23809.96 31487.07,26353.65 31460.20,26373.13 31431.28,26390.85 31401.07,26406.27 31369.76,26419.31 31338.23,26429.66 29835.45,26859.03 29805.63,26868.93 29788.37,26876.33"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="262.8"/>
    </edge>
    <edge id="e26" from="n17" to="n24" priority="1" shape="17511.73,23735.36 17511.73,23975.08">
        <lane id="e26_0" index="0" allow="ship" speed="8.00" length="139.31" width="50.00" shape="17536.73,23815.26 17536.73,23954.57"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="810.4"/>
    </edge>
    <edge id="e27" from="n19" to="n25" priority="1" shape="10320.14,23973.31 10795.58,27301.40 10798.67,27330.28 10799.70,27359.30 10799.70,27810.52">
        <lane id="e27_0" index="0" allow="ship" speed="8.00" length="3273.00" width="50.00" shape="10387.25,24266.30 10820.39,27298.31 10823.62,27328.50 10824.70,27358.85 10824.70,27508.32"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="682.2"/>
    </edge>
    <edge id="e28" from="n24" to="n74" priority="1" shape="17504.48,23977.70 17054.02,24878.61 17038.32,24907.09 17020.32,24934.31 17000.19,24960.00 16978.13,24983.90 13590.76,28371.27 13567.54,28396.60 13546.69,28423.75 13528.26,28452.61 13512.42,28482.96 13499.26,28514.57 13488.90,28547.20 13481.41,28580.60 13476.84,28614.53 13475.24,28648.73 13476.61,28682.94 13480.95,28716.90 13488.24,28750.48 14605.67,32996.69 14614.02,33024.29 14624.31,33051.10 14636.54,33077.10 14650.63,33102.14 14666.50,33126.08 14684.14,33148.89 15313.58,33904.22">
        <lane id="e28_0" index="0" allow="ship" speed="8.00" length="11568.87" width="23.47" shape="17426.59,24159.71 17064.42,24884.07 17048.37,24913.17 17029.85,24941.18 17009.13,24967.61 16986.60,24992.03 13599.24,28379.39 13576.54,28404.16 13556.30,28430.50 13538.43,28458.50 13523.05,28487.94 13510.29,28518.60 13500.24,28550.26 13492.97,28582.67 13488.54,28615.59 13486.99,28648.77 13488.32,28681.96 13492.53,28714.91 13499.66,28747.74 14616.96,32993.50 14625.12,33020.48 14635.12,33046.50 14646.98,33071.72 14660.64,33096.01 14676.04,33119.24 14693.29,33141.54 15255.00,33815.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="e29" from="n24" to="n27" priority="1" shape="17511.09,23971.12 17730.36,24628.93 17739.50,24660.55 17746.13,24693.06 17750.12,24725.99 17751.45,24758.88 17751.45,24813.83 17752.31,24835.80 17754.86,24857.39 17759.10,24878.71 17765.01,24899.63 17772.53,24920.03 17781.63,24939.77 17792.25,24958.73 17804.33,24976.81 17817.79,24993.88 17832.71,25010.02 19358.85,26536.17 19381.00,26556.66 19404.47,26575.24 19429.31,26591.95 19455.36,26606.69 19482.48,26619.38 19510.72,26630.02 20769.85,27049.73 20799.44,27060.89 20828.31,27074.39 20856.04,27090.09 20882.48,27107.88 20907.47,27127.65 20930.68,27149.14 21822.95,28041.40">
        <lane id="e29_0" index="0" allow="ship" speed="8.00" length="5792.26" width="50.00" shape="17592.96,24137.67 17754.23,24621.50 17763.80,24654.57 17770.83,24689.05 17775.06,24723.98 17776.45,24758.38 17776.45,24813.34 17777.25,24833.84 17779.58,24853.47 17783.43,24872.87 17788.80,24891.90 17795.64,24910.45 17803.92,24928.41 17813.58,24945.66 17824.57,24962.10 17836.81,24977.63 17850.74,24992.69 19376.19,26518.15 19397.27,26537.66 19419.23,26555.04 19442.46,26570.67 19466.84,26584.46 19492.20,26596.33 19519.08,26606.46 20778.21,27026.17 20809.16,27037.83 20839.78,27052.16 20869.20,27068.81 20897.24,27087.67 20923.75,27108.65 20948.02,27131.12 21678.80,27861.89"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="577.6"/>
    </edge>
    <edge id="e3" from="n1" to="n4" priority="1" shape="15114.12,4082.04 13915.54,8396.91">
        <lane id="e3_0" index="0" allow="ship" speed="8.00" length="4095.96" width="50.00" shape="15040.29,4441.24 13944.03,8387.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="e30" from="n28" to="n29" priority="1" shape="29496.18,23980.67 28537.32,25898.39">
        <lane id="e30_0" index="0" allow="ship" speed="8.00" length="1804.09" width="50.00" shape="29518.55,23991.85 28711.73,25605.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="648.5"/>
    </edge>
    <edge id="e31" from="n21" to="n30" priority="1" shape="6481.16,25901.64 4563.43,27819.36">
        <lane id="e31_0" index="0" allow="ship" speed="8.00" length="2368.94" width="50.00" shape="6475.89,25942.26 4800.80,27617.35"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1048.3"/>
    </edge>
    <edge id="e32" from="n29" to="n31" priority="1" shape="28532.90,25903.31 25176.88,28060.75">
        <lane id="e32_0" index="0" allow="ship" speed="8.00" length="3310.30" width="50.00" shape="28246.67,26117.04 25462.11,27907.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1577.4"/>
    </edge>
    <edge id="e33" from="n29" to="n23" priority="1" shape="28535.90,25884.99 29494.77,27083.57">
        <lane id="e33_0" index="0" allow="ship" speed="8.00" length="808.75" width="50.00" shape="28778.03,26147.64 29283.26,26779.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="2290.3"/>
    </edge>
    <edge id="e34" from="n23" to="n32" priority="1" shape="29486.01,27090.37 30831.73,28436.09 30853.25,28459.38 30872.88,28484.33 30890.48,28510.74 30905.93,28538.47 30919.15,28567.33 30930.04,28597.14 30938.55,28627.72 30944.61,28658.85 31384.22,31516.30 31390.24,31547.27 31398.69,31577.63 31409.51,31607.23 31422.63,31635.89 31437.98,31663.41 31455.45,31689.64 31474.94,31714.41 31496.35,31737.58 32122.88,32364.11">
        <lane id="e34_0" index="0" allow="ship" speed="8.00" length="5823.82" width="5.68" shape="29744.34,27344.69 30833.78,28434.12 30855.41,28457.54 30875.18,28482.66 30892.90,28509.26 30908.47,28537.18 30921.78,28566.25 30932.75,28596.27 30941.32,28627.07 30947.41,28658.36 31387.01,31515.81 31393.01,31546.61 31401.39,31576.76 31412.13,31606.15 31425.16,31634.60 31440.40,31661.93 31457.75,31687.98 31477.10,31712.57 31498.39,31735.61 32124.89,32362.10"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="22.7"/>
    </edge>
    <edge id="e35" from="n33" to="n30" priority="1" shape="4075.16,27798.02 4554.59,27798.02">
        <lane id="e35_0" index="0" allow="ship" speed="8.00" length="293.74" width="50.00" shape="4075.16,27773.02 4368.91,27773.02"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="747.3"/>
    </edge>
    <edge id="e36" from="n30" to="n25" priority="1" shape="4554.59,27798.02 10787.20,27798.02">
        <lane id="e36_0" index="0" allow="ship" speed="8.00" length="5619.71" width="50.00" shape="4865.28,27773.02 10485.00,27773.02"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1257.9"/>
    </edge>
    <edge id="e37" from="n25" to="n34" priority="1" shape="10799.70,27810.52 10799.70,28529.67">
        <lane id="e37_0" index="0" allow="ship" speed="8.00" length="114.75" width="50.00" shape="10824.70,28112.72 10824.70,28227.47"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="656.6"/>
    </edge>
    <edge id="e38" from="n27" to="n31" priority="1" shape="21814.11,28045.89 25170.13,28045.89">
        <lane id="e38_0" index="0" allow="ship" speed="8.00" length="2682.91" width="17.40" shape="22141.35,28037.19 24824.25,28037.19"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="69.6"/>
    </edge>
    <edge id="e39" from="n31" to="n35" priority="1" shape="25179.68,28049.11 25639.05,31953.73 25641.57,31986.69 25641.42,32019.93 25638.57,32053.06 25633.04,32085.84 25624.87,32118.07 25614.12,32149.53 25600.85,32180.01 25585.15,32209.32 25567.12,32237.25 25547.01,32263.48 24529.82,33484.11 24519.91,33497.08 24511.25,33510.67 24503.76,33524.95 24497.51,33539.81 24492.53,33555.14 24488.88,33570.85 24486.56,33586.80 24485.60,33602.89 24486.01,33619.01 24487.78,33635.03 24490.90,33650.85 24495.40,33666.54 24939.54,34998.95">
        <lane id="e39_0" index="0" allow="ship" speed="8.00" length="7100.85" width="38.48" shape="25239.22,28390.56 25658.20,31951.87 25660.82,31985.99 25660.65,32020.80 25657.67,32055.48 25651.88,32089.81 25643.33,32123.55 25632.07,32156.49 25618.18,32188.41 25601.74,32219.09 25582.87,32248.34 25562.04,32275.50 24544.87,33496.11 24535.70,33508.11 24527.91,33520.33 24521.18,33533.16 24515.56,33546.52 24511.09,33560.30 24507.80,33574.42 24505.72,33588.76 24504.86,33603.22 24505.22,33617.71 24506.81,33632.11 24509.62,33646.33 24513.78,33660.84 24957.79,34992.86"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="153.9"/>
    </edge>
    <edge id="e4" from="n3" to="n5" priority="1" shape="6959.98,8144.45 10795.43,11500.46">
        <lane id="e4_0" index="0" allow="ship" speed="8.00" length="4571.61" width="50.00" shape="7101.63,8235.17 10542.11,11245.59"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="729.2"/>
    </edge>
    <edge id="e40" from="n34" to="n36" priority="1" shape="10787.20,28517.17 12704.92,28517.17">
        <lane id="e40_0" index="0" allow="ship" speed="8.00" length="1615.52" width="50.00" shape="11089.40,28492.17 12704.92,28492.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="583.1"/>
    </edge>
    <edge id="e41" from="n34" to="n37" priority="1" shape="10799.19,28533.20 9600.61,32608.36">
        <lane id="e41_0" index="0" allow="ship" speed="8.00" length="3954.29" width="50.00" shape="10742.34,28815.08 9626.58,32608.68"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="424.2"/>
    </edge>
    <edge id="e42" from="n37" to="n38" priority="1" shape="9601.09,32605.61 9361.38,36441.06">
        <lane id="e42_0" index="0" allow="ship" speed="8.00" length="3609.59" width="50.00" shape="9625.61,32614.18 9400.45,36216.73"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1053.4"/>
    </edge>
    <edge id="e43" from="n74" to="n39" priority="1" shape="15313.37,33910.75 15224.79,34048.13 15203.94,34048.96 15186.07,34051.12 15168.42,34054.69 15151.12,34059.67 15134.27,34066.01 15117.98,34073.68 15102.36,34082.63 15087.50,34092.79 15073.50,34104.11 15060.45,34116.52 15048.44,34129.93 15037.47,34144.33 13428.25,36443.21">
        <lane id="e43_0" index="0" allow="ship" speed="8.00" length="2891.12" width="20.44" shape="15253.28,34022.80 15230.50,34058.13 15204.76,34059.16 15187.70,34061.21 15170.86,34064.63 15154.34,34069.38 15138.26,34075.43 15122.71,34082.75 15107.79,34091.29 15093.61,34101.00 15080.25,34111.80 15067.79,34123.64 15056.32,34136.44 15045.73,34150.36 13535.24,36308.20"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="81.8"/>
    </edge>
    <edge id="e44" from="n26" to="n40" priority="1" shape="15830.06,34513.72 16069.78,34753.43">
        <lane id="e44_0" index="0" allow="ship" speed="8.00" length="162.58" width="50.00" shape="15927.50,34575.80 16042.46,34690.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="534.4"/>
    </edge>
    <edge id="e45" from="n40" to="n41" priority="1" shape="16060.94,34760.41 16540.37,34760.41">
        <lane id="e45_0" index="0" allow="ship" speed="8.00" length="287.33" width="7.43" shape="16253.04,34756.70 16540.37,34756.70"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="29.7"/>
    </edge>
    <edge id="e46" from="n38" to="n39" priority="1" shape="9348.90,36427.78 13424.07,36427.78">
        <lane id="e46_0" index="0" allow="ship" speed="8.00" length="3748.40" width="50.00" shape="9575.23,36402.78 13323.63,36402.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1943.6"/>
    </edge>
    <edge id="e47" from="n38" to="n42" priority="1" shape="9361.40,36440.28 9361.40,36919.71">
        <lane id="e47_0" index="0" allow="ship" speed="8.00" length="34.83" width="50.00" shape="9386.40,36662.58 9386.40,36697.41"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1147.4"/>
    </edge>
    <edge id="e48" from="n39" to="n43" priority="1" shape="13432.91,36431.44 13672.62,36671.16">
        <lane id="e48_0" index="0" allow="ship" speed="8.00" length="200.95" width="50.00" shape="13541.03,36504.21 13683.13,36646.31"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1319.4"/>
    </edge>
    <edge id="e49" from="n43" to="n44" priority="1" shape="13669.37,36668.82 14628.23,37148.25">
        <lane id="e49_0" index="0" allow="ship" speed="8.00" length="1061.90" width="50.00" shape="13689.62,36650.99 14639.41,37125.89"/>
        <param key="structure" value="fairway_or_track"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="306.3"/>
    </edge>
    <edge id="e5" from="n4" to="n5" priority="1" shape="13912.34,8402.41 10796.04,11518.71">
        <lane id="e5_0" index="0" allow="ship" speed="8.00" length="4032.20" width="50.00" shape="13918.39,8431.71 11067.19,11282.91"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="949.6"/>
    </edge>
    <edge id="e50" from="n45" to="n46" priority="1" shape="0.00,36914.80 239.72,36914.80">
        <lane id="e50_0" index="0" allow="ship" speed="8.00" length="229.54" width="19.66" shape="-0.00,36904.97 229.54,36904.97"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e51" from="n46" to="n47" priority="1" shape="243.19,36916.23 482.91,37155.95">
        <lane id="e51_0" index="0" allow="ship" speed="8.00" length="216.51" width="19.66" shape="257.34,36916.48 410.44,37069.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="78.7"/>
    </edge>
    <edge id="e52" from="n48" to="n42" priority="1" shape="6472.32,36907.21 9348.90,36907.21">
        <lane id="e52_0" index="0" allow="ship" speed="8.00" length="2644.14" width="50.00" shape="6482.46,36882.21 9126.60,36882.21"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="537.1"/>
    </edge>
    <edge id="e53" from="n48" to="n47" priority="1" shape="6476.27,36931.57 2354.38,38305.53 2320.68,38315.18 2286.03,38321.97 2250.91,38325.76 2215.61,38326.54 2180.36,38324.30 2145.44,38319.04 2111.10,38310.83 2077.58,38299.70 2045.14,38285.75 2014.01,38269.07 1984.64,38249.94 472.17,37169.60">
        <lane id="e53_0" index="0" allow="ship" speed="8.00" length="6492.58" width="50.00" shape="6474.55,36958.49 2361.77,38329.42 2326.54,38339.51 2289.78,38346.71 2252.54,38350.73 2215.09,38351.56 2177.71,38349.18 2140.66,38343.61 2104.24,38334.89 2068.69,38323.09 2034.28,38308.29 2001.26,38290.60 1970.55,38270.59 549.03,37255.23"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="535.0"/>
    </edge>
    <edge id="e54" from="n42" to="n49" priority="1" shape="9360.76,36915.76 9585.39,37589.65 9594.45,37620.92 9601.05,37653.05 9605.04,37685.36 9834.37,40437.40 9837.97,40466.90 9843.75,40495.81 9851.71,40524.20 9861.80,40551.90 9874.07,40578.97 10079.23,40989.28">
        <lane id="e54_0" index="0" allow="ship" speed="8.00" length="3959.70" width="50.00" shape="9449.26,37102.19 9609.27,37582.22 9618.74,37614.92 9625.74,37649.00 9629.91,37682.78 9859.25,40434.85 9862.67,40462.94 9868.07,40489.98 9875.52,40516.53 9884.96,40542.44 9896.65,40568.21 10097.85,40970.62"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1071.8"/>
    </edge>
    <edge id="e55" from="n49" to="n50" priority="1" shape="10080.31,40992.42 10316.30,42172.40 10320.33,42190.32 10325.19,42208.03 11038.89,44587.01">
        <lane id="e55_0" index="0" allow="ship" speed="8.00" length="3358.83" width="50.00" shape="10106.46,40995.73 10340.76,42167.20 10344.59,42184.27 10349.22,42201.13 10961.04,44240.51"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="e56" from="n51" to="n52" priority="1" shape="29007.66,42431.08 29162.66,42586.09 29178.20,42602.90 29192.41,42620.92 29205.16,42640.01 29216.38,42660.03 29225.99,42680.88 29233.93,42702.41 29240.16,42724.50 29244.64,42747.01 29247.34,42769.81 29248.24,42792.68 29248.24,42847.75 29246.94,42880.06 29243.04,42912.23 29236.56,42943.98 29227.58,42975.05 29038.21,43543.15 29027.25,43572.23 29014.06,43600.42 28998.73,43627.51 28981.35,43653.34 28962.03,43677.75 28940.93,43700.56 28887.84,43753.64 28878.48,43763.82 28870.02,43774.68 28862.49,43786.20 28855.94,43798.31 28850.41,43810.92 28845.94,43823.94 28842.56,43837.28 28840.30,43850.86 28839.16,43864.58 28839.16,43878.34 28840.30,43892.06 28842.56,43905.64 28845.94,43918.98 28850.41,43932.00 28855.94,43944.61 28862.49,43956.72 28870.02,43968.24 28878.48,43979.10 28887.84,43989.28 28890.54,43991.98 28911.98,44015.17 28931.57,44040.01 28949.14,44066.32 28964.60,44093.93 28977.85,44122.66 28988.80,44152.34 28997.39,44182.79 29003.56,44213.83 29007.28,44245.25 29008.52,44276.80 29008.52,44496.24 29007.32,44527.29 29003.72,44558.21 28997.74,44588.76 28989.43,44618.76 28978.82,44648.02 28966.01,44676.33 28289.06,46030.22">
        <lane id="e56_0" index="0" allow="ship" speed="8.00" length="3862.13" width="11.79" shape="29011.83,42426.91 29166.91,42582.00 29182.69,42599.07 29197.18,42617.46 29210.19,42636.93 29221.63,42657.36 29231.44,42678.62 29239.54,42700.59 29245.90,42723.12 29250.47,42746.09 29253.22,42769.34 29254.13,42792.57 29254.13,42847.86 29252.82,42880.54 29248.86,42913.18 29242.29,42945.39 29233.21,42976.81 29043.77,43545.12 29032.69,43574.52 29019.30,43603.13 29003.75,43630.62 28986.12,43656.82 28966.52,43681.59 28945.18,43704.65 28892.10,43757.73 28882.98,43767.63 28874.82,43778.11 28867.56,43789.22 28861.24,43800.90 28855.91,43813.06 28851.60,43825.62 28848.34,43838.49 28846.15,43851.59 28845.06,43864.82 28845.06,43878.10 28846.15,43891.33 28848.34,43904.43 28851.60,43917.30 28855.91,43929.86 28861.24,43942.02 28867.56,43953.70 28874.82,43964.81 28882.98,43975.29 28892.10,43985.19 28894.79,43987.89 28916.46,44011.33 28936.34,44036.55 28954.17,44063.24 28969.86,44091.25 28983.30,44120.40 28994.41,44150.52 29003.13,44181.42 29009.39,44212.90 29013.16,44244.78 29014.42,44276.69 29014.42,44496.35 29013.20,44527.74 29009.55,44559.12 29003.48,44590.11 28995.05,44620.55 28984.28,44650.25 28971.33,44678.87 28357.18,45907.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="47.2"/>
    </edge>
    <edge id="e57" from="n53" to="n54" priority="1" shape="14869.91,43631.74 14869.91,43871.46">
        <lane id="e57_0" index="0" allow="ship" speed="8.00" length="109.19" width="30.21" shape="14885.02,43631.74 14885.02,43740.93"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="120.8"/>
    </edge>
    <edge id="e58" from="n55" to="n54" priority="1" shape="15343.14,43634.43 14863.70,43874.15">
        <lane id="e58_0" index="0" allow="ship" speed="8.00" length="406.38" width="12.03" shape="15345.83,43639.81 14982.35,43821.55"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="48.1"/>
    </edge>
    <edge id="e59" from="n54" to="n56" priority="1" shape="14871.20,43880.30 14391.77,44359.73">
        <lane id="e59_0" index="0" allow="ship" speed="8.00" length="311.38" width="50.00" shape="14838.81,43948.04 14618.63,44168.22"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="487.8"/>
    </edge>
    <edge id="e6" from="n5" to="n6" priority="1" shape="10798.38,11515.46 10092.04,12928.13 10080.54,12953.34 10070.85,12979.29 9840.19,13671.26">
        <lane id="e6_0" index="0" allow="ship" speed="8.00" length="1807.54" width="50.00" shape="10664.98,11838.16 10114.60,12938.91 10103.65,12962.91 10094.43,12987.62 9928.69,13484.83"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="1399.8"/>
    </edge>
    <edge id="e60" from="n56" to="n57" priority="1" shape="14392.53,44358.89 13247.35,45733.11 13224.69,45758.13 13199.86,45781.37 13173.19,45802.49 13144.88,45821.34 13115.33,45837.67 12231.08,46279.80">
        <lane id="e60_0" index="0" allow="ship" speed="8.00" length="2316.66" width="50.00" shape="14227.84,44595.58 13266.23,45749.51 13242.53,45775.67 13216.19,45800.33 13187.91,45822.73 13157.88,45842.72 13126.98,45859.80 12558.36,46144.11"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="652.9"/>
    </edge>
    <edge id="e61" from="n56" to="n58" priority="1" shape="14390.74,44341.13 15581.90,45294.06 15596.90,45306.66 19664.94,48896.11">
        <lane id="e61_0" index="0" allow="ship" speed="8.00" length="6441.98" width="50.00" shape="14637.36,44506.41 15597.75,45274.72 15613.21,45287.72 19506.28,48722.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="208.8"/>
    </edge>
    <edge id="e62" from="n50" to="n59" priority="1" shape="11032.15,44601.96 7915.85,46040.25">
        <lane id="e62_0" index="0" allow="ship" speed="8.00" length="3019.67" width="50.00" shape="10720.98,44773.11 7979.24,46038.53"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="e63" from="n50" to="n57" priority="1" shape="11037.08,44583.34 12235.66,46261.35">
        <lane id="e63_0" index="0" allow="ship" speed="8.00" length="1356.97" width="50.00" shape="11261.87,44855.03 12050.59,45959.24"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="904.0"/>
    </edge>
    <edge id="e64" from="n59" to="n60" priority="1" shape="7922.30,46024.47 10467.53,52734.63 10478.14,52766.47 10486.16,52799.32 10491.47,52832.72 10494.02,52866.43 10493.80,52900.25 10490.82,52933.93 10485.08,52967.26 10476.64,53000.00 10465.54,53031.94 10451.86,53062.86 10435.70,53092.57 10417.15,53120.84 10396.36,53147.51 10373.62,53172.19 10076.89,53468.92">
        <lane id="e64_0" index="0" allow="ship" speed="8.00" length="7588.75" width="50.00" shape="7966.34,46070.09 10491.09,52726.25 10502.18,52759.54 10510.69,52794.38 10516.32,52829.81 10519.03,52865.57 10518.80,52901.43 10515.63,52937.16 10509.55,52972.51 10500.59,53007.24 10488.82,53041.11 10474.31,53073.91 10457.16,53105.42 10437.50,53135.41 10415.44,53163.69 10412.48,53166.90"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="751.7"/>
    </edge>
    <edge id="e65" from="n52" to="n61" priority="1" shape="28287.55,46030.02 27230.42,47087.15 27207.67,47111.90 27187.11,47138.45 27168.86,47166.63 27153.05,47196.25 27139.79,47227.09 27129.17,47258.95 27121.27,47291.58 27116.15,47324.76 27113.84,47358.26 27114.36,47391.83 27117.71,47425.28 27325.12,48877.15 27328.14,48905.44 27329.15,48933.88 27329.15,49743.27 27327.74,49776.93 27323.50,49810.39 27316.47,49843.37 27306.70,49875.65 27294.25,49906.99 27279.22,49937.18 27261.72,49965.97 25934.95,51956.13 25916.36,51981.76 25895.78,52005.88 25873.36,52028.29 25849.25,52048.87 25823.61,52067.46 25171.01,52502.54">
        <lane id="e65_0" index="0" allow="ship" speed="8.00" length="7294.69" width="6.34" shape="28189.37,46132.68 27232.70,47089.35 27210.10,47113.95 27189.70,47140.28 27171.60,47168.24 27155.91,47197.62 27142.76,47228.22 27132.22,47259.82 27124.39,47292.20 27119.31,47325.12 27117.01,47358.35 27117.53,47391.65 27120.86,47424.89 27328.26,48876.75 27331.31,48905.22 27332.32,48933.83 27332.32,49743.34 27330.90,49777.20 27326.63,49810.92 27319.54,49844.16 27309.69,49876.69 27297.15,49908.28 27282.00,49938.71 27264.40,49967.67 25937.55,51957.94 25918.85,51983.73 25898.11,52008.03 25875.52,52030.62 25851.21,52051.36 25825.42,52070.07 25448.92,52321.07"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="25.4"/>
    </edge>
    <edge id="e66" from="n52" to="n62" priority="1" shape="28287.61,46027.32 29086.50,46626.49 29112.69,46647.92 29137.01,46671.50 29159.26,46697.04 29179.28,46724.37 29196.93,46753.29 29212.08,46783.59 29224.62,46815.06 29234.47,46847.47 29241.56,46880.59 29245.83,46914.20 29247.26,46948.00 29247.26,47541.18 29248.49,47572.45 29252.16,47603.49 29258.26,47634.14 29266.74,47664.22 29277.56,47693.54 29290.64,47721.92 29305.91,47749.19 29323.28,47775.18 29342.63,47799.72 29363.87,47822.70 29431.95,47890.79 29452.71,47913.19 29471.74,47937.14 29488.88,47962.46 29504.05,47989.02 29517.14,48016.62 30173.64,49548.43 30185.22,49578.80 30194.32,49610.04 30200.86,49641.92 30204.80,49674.22 30206.12,49706.69 30206.12,49744.45 30207.01,49767.04 30209.66,49789.45 30214.06,49811.58 30220.19,49833.30 30228.00,49854.47 30237.45,49874.96 30248.47,49894.65 30261.01,49913.41 30274.98,49931.13 30290.32,49947.73 30328.07,49985.48 30351.05,50006.73 30375.60,50026.07 30401.58,50043.44 30428.85,50058.71 30457.23,50071.79 30486.55,50082.61 30516.63,50091.09 30547.29,50097.19 30578.32,50100.86 30609.59,50102.09 30757.57,50102.09 30788.84,50100.86 30819.88,50097.19 30850.53,50091.09 30880.61,50082.61 30909.93,50071.79 30938.31,50058.71 30965.58,50043.44 30991.57,50026.07 31016.11,50006.73 31039.09,49985.48 31161.62,49862.95">
        <lane id="e66_0" index="0" allow="ship" speed="8.00" length="5466.62" width="7.88" shape="28407.08,46112.00 29088.93,46623.39 29115.32,46644.97 29139.88,46668.79 29162.34,46694.58 29182.56,46722.18 29200.38,46751.38 29215.68,46781.97 29228.34,46813.75 29238.29,46846.48 29245.45,46879.93 29249.76,46913.87 29251.20,46947.92 29251.20,47541.11 29252.42,47572.14 29256.06,47602.87 29262.09,47633.22 29270.49,47663.00 29281.20,47692.03 29294.16,47720.13 29309.28,47747.13 29326.47,47772.86 29345.62,47797.16 29366.71,47819.97 29434.79,47888.05 29455.71,47910.62 29474.91,47934.81 29492.23,47960.38 29507.55,47987.20 29520.74,48015.00 30177.29,49546.95 30188.96,49577.54 30198.15,49609.09 30204.75,49641.28 30208.74,49673.90 30210.06,49706.62 30210.06,49744.37 30210.94,49766.73 30213.55,49788.83 30217.90,49810.66 30223.94,49832.08 30231.64,49852.96 30240.96,49873.17 30251.83,49892.59 30264.20,49911.10 30277.98,49928.57 30293.16,49945.00 30330.81,49982.64 30353.61,50003.73 30377.91,50022.88 30403.64,50040.08 30430.64,50055.20 30458.74,50068.15 30487.77,50078.86 30517.55,50087.26 30547.90,50093.30 30578.63,50096.93 30609.67,50098.15 30757.50,50098.15 30788.53,50096.93 30819.26,50093.30 30849.61,50087.26 30879.39,50078.86 30908.42,50068.15 30936.52,50055.20 30963.52,50040.08 30989.25,50022.88 31013.55,50003.73 31036.36,49982.64 31158.83,49860.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="31.5"/>
    </edge>
    <edge id="e67" from="n57" to="n63" priority="1" shape="12237.99,46268.61 12237.99,49145.20">
        <lane id="e67_0" index="0" allow="ship" speed="8.00" length="2534.50" width="50.00" shape="12262.99,46607.24 12262.99,49141.74"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="e68" from="n58" to="n61" priority="1" shape="19658.67,48899.49 22508.39,49849.39 22535.29,49859.43 22561.41,49871.35 22920.63,50050.96 22951.23,50067.96 22980.37,50087.61 23007.70,50109.71 23033.02,50134.09 23056.13,50160.56 23076.80,50188.83 23954.78,51505.81 23969.91,51526.95 23986.33,51546.98 24004.10,51565.96 24649.18,52211.04 24672.54,52232.59 24697.45,52252.12 24723.86,52269.59 24751.69,52284.93 25172.95,52495.56">
        <lane id="e68_0" index="0" allow="ship" speed="8.00" length="6169.62" width="25.30" shape="20028.38,49009.39 22512.61,49837.46 22540.13,49847.74 22566.87,49859.94 22926.53,50039.77 22957.85,50057.16 22987.90,50077.43 23016.08,50100.22 23042.19,50125.36 23066.02,50152.66 23087.17,50181.58 23965.19,51498.62 23979.96,51519.26 23995.85,51538.64 24013.19,51557.17 24657.94,52201.92 24680.74,52222.95 24704.86,52241.85 24730.41,52258.75 24757.58,52273.73 24918.28,52354.08"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="101.2"/>
    </edge>
    <edge id="e69" from="n63" to="n64" priority="1" shape="12237.91,49143.82 12717.34,53458.70">
        <lane id="e69_0" index="0" allow="ship" speed="8.00" length="3968.14" width="50.00" shape="12263.14,49144.50 12701.35,53088.37"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="681.8"/>
    </edge>
    <edge id="e7" from="n7" to="n8" priority="1" shape="23492.78,12233.64 21879.12,12464.17 21847.76,12469.94 21817.06,12478.19 21787.13,12488.88 21758.06,12501.98 21421.15,12670.44 21392.75,12683.29 21363.35,12693.95 21333.23,12702.30 21302.54,12708.30 21271.49,12711.92 21240.34,12713.12 20781.31,12713.12 20750.20,12714.34 20719.37,12717.99 20688.93,12724.05 20659.06,12732.47 20629.93,12743.22 20601.74,12756.21 20574.66,12771.38 20548.85,12788.63 20524.48,12807.84 20501.61,12828.98 19984.51,13346.08 19969.27,13362.56 19955.43,13380.12 19943.01,13398.70 19932.09,13418.21 19922.73,13438.51 19915.00,13459.48 19908.93,13480.99 19904.57,13502.92 19901.94,13525.12 19901.06,13547.45 19901.94,13569.79 19904.57,13591.99 19908.93,13613.91 19915.00,13635.42 19922.73,13656.40 19932.09,13676.70 19943.01,13696.20 19955.43,13714.78 19969.27,13732.34 19984.51,13748.82 20262.03,14026.34 20283.54,14049.61 20303.21,14074.56 20320.86,14100.98 20336.39,14128.71 20349.69,14157.56 20360.69,14187.37 20369.31,14217.96 20375.51,14249.12 20379.25,14280.68 20380.49,14312.33 20380.49,14505.16 20379.07,14539.01 20374.80,14572.73 20367.71,14605.96 20357.87,14638.49 20345.32,14670.07 20330.18,14700.49 20312.58,14729.45 19992.13,15210.13 19973.53,15235.78 19952.92,15259.96 19930.48,15282.46 19906.34,15303.12 19880.65,15321.82 19853.57,15338.45 19825.28,15352.91 19795.93,15365.10 19765.72,15374.95 19734.92,15382.38 18698.72,15589.62">
        <lane id="e7_0" index="0" allow="ship" speed="8.00" length="7061.66" width="18.70" shape="23494.10,12242.90 21880.63,12473.40 21849.83,12479.07 21819.85,12487.12 21790.62,12497.56 21762.07,12510.43 21425.17,12678.88 21396.27,12691.96 21366.20,12702.86 21335.38,12711.41 21303.98,12717.55 21272.21,12721.25 21240.52,12722.47 20781.49,12722.47 20750.93,12723.67 20720.84,12727.24 20691.12,12733.15 20661.95,12741.37 20633.51,12751.86 20605.99,12764.55 20579.55,12779.36 20554.35,12796.20 20530.55,12814.96 20508.10,12835.72 19991.25,13352.56 19976.39,13368.64 19963.00,13385.62 19950.99,13403.59 19940.43,13422.46 19931.38,13442.09 19923.90,13462.37 19918.03,13483.18 19913.81,13504.38 19911.27,13525.85 19910.42,13547.45 19911.27,13569.05 19913.81,13590.52 19918.03,13611.73 19923.90,13632.53 19931.38,13652.81 19940.43,13672.45 19950.99,13691.31 19963.00,13709.28 19976.39,13726.26 19991.25,13742.34 20268.77,14019.86 20290.65,14043.53 20310.78,14069.06 20328.84,14096.09 20344.72,14124.46 20358.33,14153.98 20369.59,14184.48 20378.41,14215.77 20384.75,14247.66 20388.58,14279.94 20389.84,14312.15 20389.84,14505.36 20388.39,14539.80 20384.02,14574.29 20376.78,14608.30 20366.70,14641.58 20353.87,14673.89 20338.37,14705.01 20320.47,14734.48 19999.81,15215.47 19980.89,15241.57 19959.80,15266.31 19936.84,15289.32 19912.14,15310.46 19885.86,15329.60 19858.15,15346.61 19829.20,15361.40 19799.18,15373.87 19768.27,15383.95 19736.94,15391.51 18994.73,15539.95"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="74.8"/>
    </edge>
    <edge id="e70" from="n60" to="n75" priority="1" shape="10069.01,53472.54 7451.23,53673.91">
        <lane id="e70_0" index="0" allow="ship" speed="8.00" length="2138.69" width="50.00" shape="9748.76,53522.25 7616.36,53686.28"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="e71" from="n60" to="n64" priority="1" shape="10068.05,53447.58 12704.92,53447.58">
        <lane id="e71_0" index="0" allow="ship" speed="8.00" length="1816.15" width="50.00" shape="10518.94,53422.58 12335.09,53422.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="10.90"/>
        <param key="water_width_m" value="817.9"/>
    </edge>
    <edge id="e72" from="n64" to="n66" priority="1" shape="12713.76,53451.24 12868.02,53605.50 12891.29,53630.81 12912.51,53658.19 12931.36,53687.25 12947.71,53717.80 12961.43,53749.60 12972.44,53782.45 12980.59,53815.84 13421.99,56022.83 13426.75,56052.12 13429.40,56081.91 13429.88,56111.81 13428.20,56141.67 13424.38,56171.10 13196.68,57537.30">
        <lane id="e72_0" index="0" allow="ship" speed="8.00" length="3574.12" width="50.00" shape="12951.64,53672.57 12952.91,53674.53 12970.25,53706.93 12984.80,53740.66 12996.48,53775.50 13005.00,53810.43 13446.59,56018.37 13451.57,56049.01 13454.38,56080.60 13454.89,56112.31 13453.11,56143.98 13449.12,56174.76 13281.97,57177.63"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="e73" from="n75" to="n76" priority="1" shape="7452.97,53649.24 9704.50,54145.93 9735.26,54152.29 9765.98,54161.17 9795.91,54172.40 9824.89,54185.92 9852.73,54201.64 9879.27,54219.47 9904.35,54239.31 9927.64,54260.86 9959.91,54293.12 9981.72,54316.72 10001.78,54342.16 10019.77,54369.09 10035.60,54397.35 10049.16,54426.77 10060.37,54457.15 10069.16,54488.33 10075.48,54520.10 10079.29,54552.26 10080.55,54584.38 10080.55,55212.36 10079.29,55244.48 10075.48,55276.65 10069.16,55308.42 10060.37,55339.59 10049.16,55369.98 10035.60,55399.39 10019.77,55427.65 10001.78,55454.58 9981.72,55480.02 9959.91,55503.63 9235.01,56228.52 9211.41,56250.34 9185.97,56270.39 9159.04,56288.39 9130.78,56304.21 9101.36,56317.77 9070.98,56328.99 9039.80,56337.78 9008.03,56344.10 8975.87,56347.90 8943.75,56349.17 8695.33,56349.17">
        <lane id="e73_0" index="0" allow="ship" speed="8.00" length="5211.39" width="50.00" shape="7615.40,53659.47 9709.73,54121.48 9741.27,54128.00 9773.85,54137.42 9805.60,54149.34 9836.34,54163.67 9865.87,54180.35 9894.02,54199.26 9920.62,54220.30 9944.98,54242.84 9977.93,54275.79 10000.75,54300.47 10022.02,54327.45 10041.10,54356.02 10057.89,54385.99 10072.27,54417.19 10084.17,54449.42 10093.49,54482.49 10100.19,54516.18 10104.23,54550.30 10105.55,54583.89 10105.55,55212.85 10104.23,55246.45 10100.19,55280.56 10093.49,55314.26 10084.16,55347.32 10072.27,55379.55 10057.89,55410.75 10041.10,55440.73 10022.02,55469.29 10000.75,55496.27 9977.93,55520.96 9252.34,56246.54 9227.66,56269.36 9200.68,56290.63 9172.11,56309.72 9142.14,56326.51 9110.94,56340.89 9078.71,56352.78 9045.64,56362.11 9011.95,56368.81 8977.83,56372.85 8944.24,56374.17 8874.33,56374.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e74" from="n65" to="n68" priority="1" shape="6954.43,53703.82 6268.31,54161.23 6247.10,54176.41 6226.99,54192.89 6207.96,54210.71 5873.82,54544.85 5852.69,54567.71 5833.48,54592.07 5816.24,54617.87 5801.08,54644.94 5788.09,54673.12 5777.35,54702.23 5768.93,54732.09 5762.88,54762.53 5759.23,54793.34 5758.01,54824.44 5758.01,55212.21 5756.76,55243.88 5753.03,55275.45 5746.83,55306.63 5738.20,55337.22 5727.19,55367.04 5713.89,55395.91 5698.35,55423.65 5680.69,55450.08 5661.01,55475.04 5639.50,55498.31 5277.16,55860.65">
        <lane id="e74_0" index="0" allow="ship" speed="8.00" length="2650.42" width="19.34" shape="6750.66,53851.29 6273.80,54169.19 6252.98,54184.09 6233.37,54200.16 6214.68,54217.66 5880.79,54551.56 5860.05,54573.99 5841.31,54597.76 5824.49,54622.93 5809.70,54649.34 5797.03,54676.82 5786.56,54705.22 5778.34,54734.35 5772.43,54764.04 5768.88,54794.10 5767.68,54824.63 5767.68,55212.40 5766.41,55244.64 5762.59,55276.96 5756.24,55308.88 5747.40,55340.21 5736.14,55370.75 5722.51,55400.30 5706.61,55428.70 5688.52,55455.76 5668.37,55481.33 5646.47,55505.02 5284.00,55867.49"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="77.4"/>
    </edge>
    <edge id="e75" from="n76" to="n66" priority="1" shape="8698.55,56324.59 13187.58,57523.17">
        <lane id="e75_0" index="0" allow="ship" speed="8.00" length="4101.19" width="50.00" shape="8875.33,56345.91 12837.72,57403.88"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e76" from="n66" to="n69" priority="1" shape="13196.53,57532.43 13915.68,60648.73">
        <lane id="e76_0" index="0" allow="ship" speed="8.00" length="2525.97" width="50.00" shape="13296.80,57855.76 13864.79,60317.04"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="610.4"/>
    </edge>
    <edge id="e77" from="n69" to="n70" priority="1" shape="13912.34,60660.38 11994.61,62578.11">
        <lane id="e77_0" index="0" allow="ship" speed="8.00" length="2331.00" width="50.00" shape="13660.55,60947.52 12012.29,62595.78"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="818.8"/>
    </edge>
    <edge id="e78" from="n69" to="n71" priority="1" shape="13914.30,60645.25 15563.69,63472.79 15577.40,63498.31 15589.35,63524.94 15599.39,63552.35 15607.40,63580.18 16073.06,65442.82">
        <lane id="e78_0" index="0" allow="ship" speed="8.00" length="4935.74" width="50.00" shape="14127.90,60961.81 15585.51,63460.57 15599.84,63487.26 15612.52,63515.51 15623.17,63544.58 15631.55,63573.69 16097.32,65436.76"/>
        <param key="bridge" value="William P Lane Junior Memorial Bridge (South Span)"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="18.20"/>
        <param key="water_width_m" value="484.6"/>
    </edge>
    <edge id="e79" from="n17" to="n72" priority="1" shape="17496.25,23736.55 17403.40,23504.43">
        <lane id="e79_0" index="0" allow="ship" speed="8.00" length="86.80" width="12.85" shape="17460.61,23664.75 17428.37,23584.16"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="51.4"/>
    </edge>
    <edge id="e8" from="n9" to="n10" priority="1" shape="4563.43,13418.76 4803.15,13658.47">
        <lane id="e8_0" index="0" allow="ship" speed="8.00" length="200.12" width="50.00" shape="4581.11,13401.08 4722.62,13542.58"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="665.3"/>
    </edge>
    <edge id="e80" from="n21" to="n73" priority="1" shape="6460.00,25894.94 6386.33,25471.30">
        <lane id="e80_0" index="0" allow="ship" speed="8.00" length="255.23" width="50.00" shape="6429.81,25867.26 6386.08,25615.80"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="705.8"/>
    </edge>
    <edge id="e81" from="n26" to="n74" priority="1" shape="15816.71,34526.31 15304.57,33911.74">
        <lane id="e81_0" index="0" allow="ship" speed="8.00" length="563.25" width="23.47" shape="15735.49,34447.17 15374.91,34014.48"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="93.9"/>
    </edge>
    <edge id="e82" from="n65" to="n75" priority="1" shape="6950.79,53687.33 7449.32,53648.98">
        <lane id="e82_0" index="0" allow="ship" speed="8.00" length="229.67" width="50.00" shape="7053.27,53654.37 7282.26,53636.76"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="5.40"/>
        <param key="water_width_m" value="1680.9"/>
    </edge>
    <edge id="e83" from="n67" to="n76" priority="1" shape="8150.33,56324.17 8695.33,56324.17">
        <lane id="e83_0" index="0" allow="ship" speed="8.00" length="364.15" width="50.00" shape="8150.33,56299.17 8514.47,56299.17"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="3.60"/>
        <param key="water_width_m" value="292.3"/>
    </edge>
    <edge id="e9" from="n10" to="n6" priority="1" shape="4794.31,13654.81 9828.33,13654.81">
        <lane id="e9_0" index="0" allow="ship" speed="8.00" length="4612.99" width="50.00" shape="4993.05,13629.81 9606.03,13629.81"/>
        <param key="structure" value="open_water"/>
        <param key="vw.least_depth_m" value="9.10"/>
        <param key="water_width_m" value="1266.8"/>
    </edge>

    <junction id="n0" type="unregulated" x="16300.65" y="3.53" incLanes="-e0_0" intLanes=":n0_0_0" shape="16312.64,7.05 16240.69,-14.11 16288.66,0.00" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n1" type="unregulated" x="15102.08" y="4078.69" incLanes="e0_0 e2_0 -e3_0" intLanes=":n1_0_0 :n1_1_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0" shape="15263.17,3752.47 15143.25,3717.19 14758.49,3938.31 14731.37,4060.34 14943.94,4414.47 15064.38,4447.93" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n10" type="unregulated" x="4794.31" y="13667.31" incLanes="-e10_0 -e9_0 e8_0" intLanes=":n10_0_0 :n10_1_0 :n10_2_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_7_0 :n10_8_0" shape="4795.62,13875.64 4914.63,13837.39 4993.05,13729.81 4993.05,13604.81 4740.29,13524.91 4651.91,13613.29 4680.74,13658.40 4727.53,13742.17 4772.43,13827.09" radius="113.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n11" type="unregulated" x="6951.75" y="20379.34" incLanes="e20_0 e10_0 e22_0 -e24_0" intLanes=":n11_0_0 :n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_8_0 :n11_9_0 :n11_10_0 :n11_11_0 :n11_12_0 :n11_13_0 :n11_14_0 :n11_15_0" shape="7313.79,20362.91 7286.67,20240.89 6893.21,19992.98 6774.21,20031.23 6566.01,20316.84 6566.01,20441.84 6849.68,20740.09 6973.95,20753.59" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n12" type="unregulated" x="9828.33" y="14146.74" incLanes="-e12_0 e11_0 -e13_0" intLanes=":n12_0_0 :n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_8_0" shape="9969.26,14315.81 10038.60,14211.80 9890.83,13953.49 9765.83,13953.49 9634.91,14251.77 9723.30,14340.16" radius="159.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n13" type="unregulated" x="13184.35" y="17263.04" incLanes="-e18_0 e16_0 e12_0" intLanes=":n13_0_0 :n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_8_0" shape="13124.69,17625.43 13250.56,17625.37 13546.85,17325.54 13546.85,17200.54 13115.25,16922.00 12999.19,16968.42 13022.30,17077.38 13064.32,17296.32 13105.15,17515.56" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n14" type="unregulated" x="9109.19" y="15585.03" incLanes="e13_0 -e14_0" intLanes=":n14_0_0 :n14_1_0 :n14_2_0 :n14_3_0" shape="9170.77,15599.36 9054.71,15552.94 9050.61,15563.45 9048.34,15570.87 9047.10,15578.54 9046.14,15589.78" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n15" type="unregulated" x="9109.19" y="19899.91" incLanes="-e21_0 e14_0 -e20_0" intLanes=":n15_0_0 :n15_1_0 :n15_2_0 :n15_3_0 :n15_4_0 :n15_5_0 :n15_6_0 :n15_7_0 :n15_8_0" shape="9181.37,20253.58 9263.64,20226.16 9235.37,20111.37 9180.52,19880.12 9126.22,19648.72 9099.64,19533.48 8977.07,19558.00 8743.05,19917.25 8770.16,20039.28" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n16" type="unregulated" x="17259.51" y="16783.61" incLanes="-e17_0 e15_0 -e16_0" intLanes=":n16_0_0 :n16_1_0 :n16_2_0 :n16_3_0 :n16_4_0 :n16_5_0 :n16_6_0 :n16_7_0 :n16_8_0" shape="17205.74,17183.58 17330.71,17180.85 17534.71,16596.80 17446.33,16508.41 17352.74,16576.42 17162.40,16709.65 16971.18,16841.66 16874.96,16906.01 16930.86,17017.82" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n17" type="unregulated" x="17499.23" y="23735.36" incLanes="-e26_0 -e79_0" intLanes=":n17_0_0 :n17_1_0 :n17_2_0 :n17_3_0" shape="17436.73,23815.26 17561.73,23815.26 17550.96,23782.97 17526.58,23734.56 17500.46,23686.49 17484.47,23655.21 17454.64,23667.14 17455.76,23696.56 17449.17,23740.53 17440.83,23784.83" radius="79.90">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n18" type="unregulated" x="14143.21" y="19180.77" incLanes="-e19_0 e18_0" intLanes=":n18_0_0 :n18_1_0 :n18_2_0 :n18_3_0" shape="14296.23,19439.24 14322.96,19421.42 14275.09,19332.85 14182.35,19156.66 14089.79,18980.34 14042.49,18891.41 13935.30,18955.72 13995.17,19037.39 14115.39,19197.72 14235.79,19357.93" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n19" type="unregulated" x="10307.77" y="23975.08" incLanes="-e27_0 e21_0" intLanes=":n19_0_0 :n19_1_0 :n19_2_0 :n19_3_0" shape="10288.25,24280.44 10412.00,24262.76 10388.84,24163.89 10340.83,23968.69 10292.20,23773.63 10267.17,23675.15 10183.78,23698.98 10202.51,23796.49 10237.27,23989.44 10271.41,24182.53" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n2" type="unregulated" x="10787.20" y="3119.83" incLanes="-e2_0 -e1_0" intLanes=":n2_0_0 :n2_1_0 :n2_2_0 :n2_3_0" shape="10816.97,3190.47 10844.09,3068.45 10803.25,3064.74 10767.40,3072.87 10736.55,3092.85 10710.69,3124.68" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n20" type="unregulated" x="5513.46" y="20379.34" incLanes="-e23_0 -e22_0" intLanes=":n20_0_0 :n20_1_0 :n20_2_0 :n20_3_0" shape="5464.61,20463.26 5587.76,20441.84 5587.76,20316.84" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n21" type="unregulated" x="6472.32" y="25892.80" incLanes="-e80_0 -e31_0" intLanes=":n21_0_0 :n21_1_0 :n21_2_0 :n21_3_0" shape="6528.34,25850.13 6405.18,25871.55 6493.57,25959.93 6512.95,25935.87 6525.20,25909.54 6530.33,25880.96" radius="143.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n22" type="unregulated" x="38354.48" y="20858.77" incLanes="-e25_0" intLanes=":n22_0_0" shape="38354.48,20871.27 38354.48,20796.27 38354.48,20846.27" radius="145.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n23" type="unregulated" x="29485.00" y="27091.38" incLanes="-e34_0 e25_0 e33_0" intLanes=":n23_0_0 :n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_8_0" shape="29736.31,27352.72 29746.35,27342.68 29807.08,26895.51 29714.90,26801.03 29302.78,26763.54 29205.17,26841.63 29292.26,26927.24 29469.97,27097.87 29648.06,27268.15" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n24" type="unregulated" x="17499.23" y="23975.08" incLanes="-e29_0 e26_0 -e28_0" intLanes=":n24_0_0 :n24_1_0 :n24_2_0 :n24_3_0 :n24_4_0 :n24_5_0 :n24_6_0 :n24_7_0 :n24_8_0" shape="17498.09,24169.29 17616.67,24129.77 17604.75,24095.90 17586.24,24042.65 17569.20,23989.16 17561.73,23954.57 17436.73,23954.57 17430.16,23990.75 17414.86,24047.63 17397.47,24104.03 17384.61,24138.72 17437.09,24164.96 17451.52,24148.28 17469.26,24143.64 17486.16,24150.75" radius="79.90">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n25" type="unregulated" x="10787.20" y="27810.52" incLanes="-e37_0 e27_0 e36_0" intLanes=":n25_0_0 :n25_1_0 :n25_2_0 :n25_3_0 :n25_4_0 :n25_5_0 :n25_6_0 :n25_7_0 :n25_8_0" shape="10724.70,28112.72 10849.70,28112.72 10849.70,27508.32 10724.70,27508.32 10485.00,27748.02 10485.00,27873.02" radius="239.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n26" type="unregulated" x="15821.22" y="34522.56" incLanes="-e44_0 -e81_0" intLanes=":n26_0_0 :n26_1_0 :n26_2_0 :n26_3_0" shape="15856.79,34646.51 15945.17,34558.12 15912.84,34531.33 15857.73,34488.19 15802.95,34444.77 15771.55,34417.12 15726.47,34454.69 15751.10,34490.28 15791.00,34551.17 15831.22,34611.78" radius="113.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n27" type="unregulated" x="21814.11" y="28050.24" incLanes="-e38_0 e29_0" intLanes=":n27_0_0 :n27_1_0 :n27_2_0 :n27_3_0" shape="22141.35,28071.99 22141.35,28028.49 21696.47,27844.22 21608.09,27932.60" radius="260.60">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n28" type="unregulated" x="29485.00" y="23975.08" incLanes="-e30_0" intLanes=":n28_0_0" shape="29496.18,23980.67 29429.10,23947.12 29473.82,23969.49" radius="162.10">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n29" type="unregulated" x="28526.14" y="25892.80" incLanes="-e33_0 e30_0 -e32_0" intLanes=":n29_0_0 :n29_1_0 :n29_2_0 :n29_3_0 :n29_4_0 :n29_5_0 :n29_6_0 :n29_7_0 :n29_8_0" shape="28699.95,26210.10 28797.56,26132.02 28734.09,25616.65 28622.29,25560.75 28553.39,25642.06 28411.13,25800.15 28267.03,25956.59 28192.59,26032.92 28260.19,26138.07" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n3" type="unregulated" x="6951.75" y="8153.85" incLanes="-e4_0 e1_0" intLanes=":n3_0_0 :n3_1_0 :n3_2_0 :n3_3_0" shape="7035.78,8310.43 7118.09,8216.35 7118.09,8091.35" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n30" type="unregulated" x="4554.59" y="27810.52" incLanes="-e36_0 e31_0 e35_0" intLanes=":n30_0_0 :n30_1_0 :n30_2_0 :n30_3_0 :n30_4_0 :n30_5_0 :n30_6_0 :n30_7_0 :n30_8_0" shape="4865.28,27873.02 4865.28,27748.02 4818.48,27635.03 4730.09,27546.64 4368.91,27748.02 4368.91,27873.02" radius="159.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n31" type="unregulated" x="25170.13" y="28050.24" incLanes="-e39_0 e32_0 e38_0" intLanes=":n31_0_0 :n31_1_0 :n31_2_0 :n31_3_0 :n31_4_0 :n31_5_0 :n31_6_0 :n31_7_0 :n31_8_0" shape="25162.79,28399.55 25258.33,28388.31 25475.63,27928.14 25408.04,27822.99 25311.46,27860.81 25117.63,27930.81 24923.06,27998.28 24824.25,28028.49 24824.25,28071.99" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n32" type="unregulated" x="32121.87" y="32365.12" incLanes="e34_0" intLanes=":n32_0_0" shape="32120.87,32366.12 32126.90,32360.10 32122.88,32364.11" radius="155.80">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n33" type="unregulated" x="4075.16" y="27810.52" incLanes="-e35_0" intLanes=":n33_0_0" shape="4075.16,27798.02 4075.16,27873.02 4075.16,27823.02" radius="159.80">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n34" type="unregulated" x="10787.20" y="28529.67" incLanes="-e40_0 e37_0 -e41_0" intLanes=":n34_0_0 :n34_1_0 :n34_2_0 :n34_3_0 :n34_4_0 :n34_5_0 :n34_6_0 :n34_7_0 :n34_8_0" shape="11089.40,28592.17 11089.40,28467.17 10849.70,28227.47 10724.70,28227.47 10713.46,28322.05 10688.20,28507.54 10661.61,28692.85 10646.41,28786.86 10766.33,28822.13" radius="239.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n35" type="unregulated" x="24930.41" y="35001.99" incLanes="e39_0" intLanes=":n35_0_0" shape="24921.28,35005.03 24976.04,34986.78 24939.54,34998.95" radius="227.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n36" type="unregulated" x="12704.92" y="28529.67" incLanes="e40_0" intLanes=":n36_0_0" shape="12704.92,28542.17 12704.92,28467.17 12704.92,28517.17" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n37" type="unregulated" x="9588.62" y="32604.83" incLanes="e41_0 -e42_0" intLanes=":n37_0_0 :n37_1_0 :n37_2_0 :n37_3_0" shape="9650.56,32615.74 9530.64,32580.46 9528.35,32588.45 9527.07,32594.00 9526.37,32599.65 9525.80,32607.94" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n38" type="unregulated" x="9348.90" y="36440.28" incLanes="-e47_0 -e46_0 e42_0" intLanes=":n38_0_0 :n38_1_0 :n38_2_0 :n38_3_0 :n38_4_0 :n38_5_0 :n38_6_0 :n38_7_0 :n38_8_0" shape="9286.40,36662.58 9411.40,36662.58 9575.23,36502.78 9575.23,36377.78 9425.40,36218.29 9300.64,36210.49" radius="159.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n39" type="unregulated" x="13424.07" y="36440.28" incLanes="-e48_0 e43_0 e46_0" intLanes=":n39_0_0 :n39_1_0 :n39_2_0 :n39_3_0 :n39_4_0 :n39_5_0 :n39_6_0 :n39_7_0 :n39_8_0" shape="13470.32,36574.92 13558.71,36486.54 13543.61,36314.06 13501.75,36284.76 13323.63,36377.78 13323.63,36502.78 13354.61,36511.57 13399.72,36532.22 13443.46,36556.19" radius="113.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n4" type="unregulated" x="13903.50" y="8393.57" incLanes="e3_0 -e5_0" intLanes=":n4_0_0 :n4_1_0 :n4_2_0 :n4_3_0" shape="13968.12,8394.46 13847.68,8361.00 13936.07,8449.39 13947.59,8436.73 13956.21,8424.33 13962.77,8410.72" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n40" type="unregulated" x="16060.94" y="34762.27" incLanes="-e45_0 e44_0" intLanes=":n40_0_0 :n40_1_0 :n40_2_0 :n40_3_0" shape="16253.04,34771.56 16253.04,34752.98 16214.84,34742.98 16153.84,34719.66 16094.22,34693.02 16060.13,34673.08 15971.75,34761.47 16019.64,34770.50 16109.65,34773.14 16201.02,34772.47" radius="113.00">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n41" type="unregulated" x="16540.37" y="34762.27" incLanes="e45_0" intLanes=":n41_0_0" shape="16540.37,34764.13 16540.37,34752.98 16540.37,34760.41" radius="7.40">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n42" type="unregulated" x="9348.90" y="36919.71" incLanes="-e54_0 e47_0 e52_0" intLanes=":n42_0_0 :n42_1_0 :n42_2_0 :n42_3_0 :n42_4_0 :n42_5_0 :n42_6_0 :n42_7_0 :n42_8_0" shape="9354.39,37133.81 9472.97,37094.28 9460.02,37025.78 9439.22,36896.33 9419.91,36766.63 9411.40,36697.41 9286.40,36697.41 9126.60,36857.21 9126.60,36982.21" radius="159.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n43" type="unregulated" x="13663.78" y="36680.00" incLanes="-e49_0 e48_0" intLanes=":n43_0_0 :n43_1_0 :n43_2_0 :n43_3_0" shape="13644.90,36740.43 13700.81,36628.63 13612.42,36717.02 13620.95,36725.39 13627.25,36730.68 13634.26,36734.99" radius="113.00">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n44" type="unregulated" x="14622.64" y="37159.43" incLanes="e49_0" intLanes=":n44_0_0" shape="14617.05,37170.61 14650.60,37103.52 14628.23,37148.25" radius="76.60">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n45" type="unregulated" x="0.00" y="36919.71" incLanes="-e50_0" intLanes=":n45_0_0" shape="0.00,36914.80 0.00,36944.29 0.00,36924.63" radius="22.60">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n46" type="unregulated" x="239.72" y="36919.71" incLanes="-e51_0 e50_0" intLanes=":n46_0_0 :n46_1_0 :n46_2_0 :n46_3_0" shape="229.54,36944.29 264.29,36909.53 256.72,36903.23 248.40,36898.73 239.34,36896.03 229.54,36895.14" radius="19.70">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n47" type="unregulated" x="479.43" y="37159.43" incLanes="e53_0 e51_0" intLanes=":n47_0_0 :n47_1_0 :n47_2_0 :n47_3_0" shape="534.50,37275.57 607.16,37173.85 571.41,37152.83 511.27,37119.42 451.64,37085.42 417.39,37062.63 382.63,37097.38 410.96,37130.64 457.57,37187.66 504.68,37244.08" radius="113.00">
        <param key="kind" value="terminal:track"/>
    </junction>
    <junction id="n48" type="unregulated" x="6472.32" y="36919.71" incLanes="-e52_0 -e53_0" intLanes=":n48_0_0 :n48_1_0 :n48_2_0 :n48_3_0" shape="6482.46,36982.21 6482.46,36857.21 6470.51,36857.32 6462.31,36858.04 6454.31,36859.95 6442.93,36863.63" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n49" type="unregulated" x="10068.05" y="40994.87" incLanes="-e55_0 e54_0" intLanes=":n49_0_0 :n49_1_0 :n49_2_0 :n49_3_0" shape="10008.41,41015.34 10130.98,40990.82 10128.97,40981.14 10127.16,40974.59 10124.56,40968.31 10120.21,40959.44" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n5" type="unregulated" x="10787.20" y="11509.87" incLanes="e5_0 e4_0 -e6_0" intLanes=":n5_0_0 :n5_1_0 :n5_2_0 :n5_3_0 :n5_4_0 :n5_5_0 :n5_6_0 :n5_7_0 :n5_8_0" shape="11084.87,11300.59 10996.48,11212.20 10558.58,11226.78 10476.26,11320.85 10575.54,11793.44 10687.34,11849.34 10751.68,11756.65 10883.67,11573.21 11016.87,11390.64" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n50" type="unregulated" x="11026.91" y="44590.61" incLanes="-e63_0 e55_0 -e62_0" intLanes=":n50_0_0 :n50_1_0 :n50_2_0 :n50_3_0 :n50_4_0 :n50_5_0 :n50_6_0 :n50_7_0 :n50_8_0" shape="11180.50,44913.16 11282.21,44840.50 11230.65,44740.42 11130.84,44538.27 11032.41,44335.44 10984.98,44233.33 10865.25,44269.25 10679.07,44682.31 10731.45,44795.81" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n51" type="unregulated" x="29005.57" y="42433.17" incLanes="-e56_0" intLanes=":n51_0_0" shape="29007.66,42431.08 28995.15,42443.59 29003.49,42435.25" radius="162.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n52" type="unregulated" x="28286.43" y="46028.90" incLanes="-e66_0 e56_0 -e65_0" intLanes=":n52_0_0 :n52_1_0 :n52_2_0 :n52_3_0 :n52_4_0 :n52_5_0 :n52_6_0 :n52_7_0 :n52_8_0" shape="28397.63,46124.61 28409.45,46108.85 28362.46,45909.79 28336.09,45896.61 28309.54,45939.05 28260.68,46011.92 28210.61,46083.92 28180.40,46123.72 28191.61,46134.93" radius="133.20">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n53" type="unregulated" x="14862.36" y="43631.74" incLanes="-e57_0" intLanes=":n53_0_0" shape="14869.91,43631.74 14824.60,43631.74 14854.81,43631.74" radius="30.20">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n54" type="unregulated" x="14862.36" y="43871.46" incLanes="e58_0 e57_0 -e59_0" intLanes=":n54_0_0 :n54_1_0 :n54_2_0 :n54_3_0 :n54_4_0 :n54_5_0 :n54_6_0 :n54_7_0 :n54_8_0" shape="14985.04,43826.93 14971.59,43800.04 14940.98,43807.77 14918.57,43798.45 14904.81,43775.14 14900.12,43740.93 14824.60,43740.93 14821.07,43779.42 14810.47,43814.98 14792.82,43847.62 14768.10,43877.33 14856.49,43965.72 14880.89,43938.15 14919.01,43893.89 14958.00,43850.85" radius="79.90">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n55" type="unregulated" x="15341.79" y="43631.74" incLanes="-e58_0" intLanes=":n55_0_0" shape="15343.14,43634.43 15335.07,43618.30 15340.45,43629.06" radius="12.00">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n56" type="unregulated" x="14382.93" y="44350.89" incLanes="-e61_0 e59_0 -e60_0" intLanes=":n56_0_0 :n56_1_0 :n56_2_0 :n56_3_0 :n56_4_0 :n56_5_0 :n56_6_0 :n56_7_0 :n56_8_0" shape="14574.89,44584.50 14652.98,44486.89 14636.31,44185.90 14547.92,44097.51 14480.69,44170.09 14348.84,44313.96 14217.30,44458.12 14151.01,44531.56 14247.04,44611.58" radius="226.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n57" type="unregulated" x="12225.49" y="46268.61" incLanes="-e67_0 e60_0 e63_0" intLanes=":n57_0_0 :n57_1_0 :n57_2_0 :n57_3_0 :n57_4_0 :n57_5_0 :n57_6_0 :n57_7_0 :n57_8_0" shape="12162.99,46607.24 12287.99,46607.24 12569.54,46166.47 12513.63,46054.67 12070.93,45944.71 11969.22,46017.36 12005.63,46114.60 12071.55,46310.56 12134.76,46507.39" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n58" type="unregulated" x="19656.67" y="48905.49" incLanes="-e68_0 e61_0" intLanes=":n58_0_0 :n58_1_0 :n58_2_0 :n58_3_0" shape="20012.37,49057.39 20032.38,48997.39 19945.39,48950.54 19775.73,48853.95 19607.01,48755.73 19522.82,48704.03 19440.12,48797.76 19534.11,48844.19 19724.38,48930.81 19915.59,49015.81" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n59" type="unregulated" x="7910.61" y="46028.90" incLanes="-e64_0 e62_0" intLanes=":n59_0_0 :n59_1_0 :n59_2_0 :n59_3_0" shape="7872.84,46105.56 7989.72,46061.22 7937.33,45947.73" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n6" type="unregulated" x="9828.33" y="13667.31" incLanes="-e11_0 e6_0 e9_0" intLanes=":n6_0_0 :n6_1_0 :n6_2_0 :n6_3_0 :n6_4_0 :n6_5_0 :n6_6_0 :n6_7_0 :n6_8_0" shape="9765.83,13889.61 9890.83,13889.61 9899.34,13820.39 9918.66,13690.69 9939.45,13561.24 9952.41,13492.74 9833.82,13453.21 9606.03,13604.81 9606.03,13729.81" radius="159.80">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n60" type="unregulated" x="10068.05" y="53460.08" incLanes="-e71_0 e64_0 -e70_0" intLanes=":n60_0_0 :n60_1_0 :n60_2_0 :n60_3_0 :n60_4_0 :n60_5_0 :n60_6_0 :n60_7_0 :n60_8_0" shape="10518.94,53522.58 10518.94,53397.58 10430.18,53184.59 10341.47,53095.92 9741.09,53422.55 9750.68,53547.18" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n61" type="unregulated" x="25170.13" y="52501.22" incLanes="e65_0 e68_0" intLanes=":n61_0_0 :n61_1_0 :n61_2_0 :n61_3_0" shape="25450.67,52323.71 25441.88,52310.52 24923.94,52342.77 24895.65,52399.34" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n62" type="unregulated" x="31163.01" y="49864.35" incLanes="e66_0" intLanes=":n62_0_0" shape="31164.41,49865.74 31156.05,49857.38 31161.62,49862.95" radius="133.30">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n63" type="unregulated" x="12225.49" y="49145.20" incLanes="-e69_0 e67_0" intLanes=":n63_0_0 :n63_1_0 :n63_2_0 :n63_3_0" shape="12163.75,49155.54 12287.99,49141.74 12162.99,49141.74 12163.00,49145.85 12163.09,49148.66 12163.31,49151.46" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n64" type="unregulated" x="12704.92" y="53460.08" incLanes="-e72_0 e69_0 e71_0" intLanes=":n64_0_0 :n64_1_0 :n64_2_0 :n64_3_0 :n64_4_0 :n64_5_0 :n64_6_0 :n64_7_0 :n64_8_0" shape="12877.57,53745.68 12969.81,53654.64 12926.39,53560.38 12843.94,53371.58 12763.51,53182.05 12726.20,53085.61 12601.96,53099.41 12335.09,53397.58 12335.09,53522.58" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n65" type="unregulated" x="6951.75" y="53699.79" incLanes="-e82_0 -e74_0" intLanes=":n65_0_0 :n65_1_0 :n65_2_0 :n65_3_0" shape="7060.94,53754.08 7051.35,53629.45 6993.42,53657.94 6888.73,53719.79 6784.81,53783.89 6729.20,53819.10 6756.02,53859.33 6808.94,53837.31 6906.93,53802.23 7005.70,53769.39" radius="166.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n66" type="unregulated" x="13184.35" y="57535.24" incLanes="-e76_0 e72_0 e75_0" intLanes=":n66_0_0 :n66_1_0 :n66_2_0 :n66_3_0 :n66_4_0 :n66_5_0 :n66_6_0 :n66_7_0 :n66_8_0" shape="13199.36,57878.25 13321.16,57850.14 13315.94,57738.89 13310.25,57516.05 13306.38,57293.16 13306.63,57181.74 13183.33,57161.19 12844.16,57379.72 12811.92,57500.49" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n67" type="unregulated" x="8150.33" y="56336.67" incLanes="-e83_0" intLanes=":n67_0_0" shape="8150.33,56324.17 8150.33,56399.17 8150.33,56349.17" radius="73.10">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n68" type="unregulated" x="5273.74" y="55857.23" incLanes="e74_0" intLanes=":n68_0_0" shape="5270.32,55853.81 5290.84,55874.33 5277.16,55860.65" radius="133.80">
        <param key="kind" value="terminal:FAIRWY"/>
    </junction>
    <junction id="n69" type="unregulated" x="13903.50" y="60651.54" incLanes="-e78_0 e76_0 -e77_0" intLanes=":n69_0_0 :n69_1_0 :n69_2_0 :n69_3_0 :n69_4_0 :n69_5_0 :n69_6_0 :n69_7_0 :n69_8_0" shape="14041.52,61012.20 14149.50,60949.22 14104.29,60843.88 14016.71,60631.35 13930.43,60418.32 13889.15,60311.42 13767.35,60339.53 13589.84,60876.81 13678.23,60965.20" radius="300.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n7" type="unregulated" x="23492.12" y="12229.02" incLanes="-e7_0" intLanes=":n7_0_0" shape="23492.78,12233.64 23488.81,12205.88 23491.46,12224.39" radius="222.20">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n70" type="unregulated" x="11985.77" y="62569.27" incLanes="e77_0" intLanes=":n70_0_0" shape="11976.94,62560.43 12029.97,62613.46 11994.61,62578.11" radius="300.00">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n71" type="unregulated" x="16060.94" y="65445.85" incLanes="e78_0" intLanes=":n71_0_0" shape="16048.81,65448.89 16121.57,65430.69 16073.06,65442.82" radius="189.30">
        <param key="kind" value="terminal:deep_water"/>
    </junction>
    <junction id="n72" type="unregulated" x="17406.38" y="23503.24" incLanes="e79_0 e17_0 e19_0" intLanes=":n72_0_0 :n72_1_0 :n72_2_0 :n72_3_0 :n72_4_0 :n72_5_0 :n72_6_0 :n72_7_0 :n72_8_0" shape="17422.40,23586.55 17452.23,23574.62 17449.98,23510.77 17454.04,23391.05 17459.74,23271.01 17462.40,23206.16 17337.43,23208.89 17333.90,23218.93 17325.31,23223.79 17315.50,23222.68 17308.32,23214.83 17278.49,23226.76" radius="83.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n73" type="unregulated" x="6398.64" y="25469.16" incLanes="e80_0 e24_0 e23_0" intLanes=":n73_0_0 :n73_1_0 :n73_2_0 :n73_3_0 :n73_4_0 :n73_5_0 :n73_6_0 :n73_7_0 :n73_8_0" shape="6361.45,25620.09 6484.60,25598.67 6481.43,25547.38 6478.84,25456.71 6477.55,25365.99 6478.31,25314.58 6312.35,25337.72" radius="143.30">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n74" type="unregulated" x="15309.07" y="33907.98" incLanes="e81_0 e28_0 -e43_0" intLanes=":n74_0_0 :n74_1_0 :n74_2_0 :n74_3_0 :n74_4_0 :n74_5_0 :n74_6_0 :n74_7_0 :n74_8_0" shape="15365.89,34021.99 15410.97,33984.42 15264.02,33808.08 15218.94,33845.64 15218.92,34000.65 15261.87,34028.34 15286.14,34000.57 15311.75,33990.24 15338.41,33997.37" radius="88.00">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n75" type="unregulated" x="7450.28" y="53661.45" incLanes="-e73_0 e70_0 e82_0" intLanes=":n75_0_0 :n75_1_0 :n75_2_0 :n75_3_0 :n75_4_0 :n75_5_0 :n75_6_0 :n75_7_0 :n75_8_0" shape="7619.12,53762.70 7612.76,53586.26 7280.34,53611.83 7289.93,53736.47 7348.45,53739.00 7454.72,53746.84 7560.89,53756.06" radius="166.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n76" type="unregulated" x="8695.33" y="56336.67" incLanes="-e75_0 e73_0 e83_0" intLanes=":n76_0_0 :n76_1_0 :n76_2_0 :n76_3_0 :n76_4_0 :n76_5_0 :n76_6_0 :n76_7_0 :n76_8_0" shape="8871.69,56448.45 8877.87,56274.17 8514.47,56274.17 8514.47,56399.17 8577.44,56405.96 8693.40,56421.39 8809.20,56438.02" radius="181.70">
        <param key="kind" value="junction"/>
    </junction>
    <junction id="n8" type="unregulated" x="18697.81" y="15585.03" incLanes="e7_0 -e15_0" intLanes=":n8_0_0 :n8_1_0 :n8_2_0 :n8_3_0" shape="18996.57,15549.12 18987.40,15503.28 18889.30,15514.33 18695.75,15534.77 18502.71,15556.58 18406.14,15571.75 18415.08,15717.37 18510.24,15684.61 18703.52,15628.72 18897.95,15575.09" radius="300.00">
        <param key="kind" value="terminal:open_water"/>
    </junction>
    <junction id="n9" type="unregulated" x="4554.59" y="13427.59" incLanes="-e8_0" intLanes=":n9_0_0" shape="4563.43,13418.76 4510.40,13471.79 4545.76,13436.43" radius="113.00">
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
    <connection from="-e13" to="-e11" fromLane="0" toLane="0" via=":n12_6_0" dir="r" state="M"/>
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
    <connection from="-e26" to="e79" fromLane="0" toLane="0" via=":n17_0_0" dir="s" state="M"/>
    <connection from="-e26" to="e26" fromLane="0" toLane="0" via=":n17_1_0" dir="t" state="M"/>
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
    <connection from="-e31" to="e80" fromLane="0" toLane="0" via=":n21_2_0" dir="r" state="M"/>
    <connection from="-e31" to="e31" fromLane="0" toLane="0" via=":n21_3_0" dir="t" state="M"/>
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
    <connection from="-e43" to="-e28" fromLane="0" toLane="0" via=":n74_6_0" dir="r" state="M"/>
    <connection from="-e43" to="-e81" fromLane="0" toLane="0" via=":n74_7_0" dir="l" state="M"/>
    <connection from="-e43" to="e43" fromLane="0" toLane="0" via=":n74_8_0" dir="t" state="M"/>
    <connection from="-e44" to="e81" fromLane="0" toLane="0" via=":n26_0_0" dir="s" state="M"/>
    <connection from="-e44" to="e44" fromLane="0" toLane="0" via=":n26_1_0" dir="t" state="M"/>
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
    <connection from="-e72" to="-e71" fromLane="0" toLane="0" via=":n64_0_0" dir="r" state="M"/>
    <connection from="-e72" to="-e69" fromLane="0" toLane="0" via=":n64_1_0" dir="s" state="M"/>
    <connection from="-e72" to="e72" fromLane="0" toLane="0" via=":n64_2_0" dir="t" state="M"/>
    <connection from="-e73" to="-e82" fromLane="0" toLane="0" via=":n75_0_0" dir="s" state="M"/>
    <connection from="-e73" to="-e70" fromLane="0" toLane="0" via=":n75_1_0" dir="l" state="M"/>
    <connection from="-e73" to="e73" fromLane="0" toLane="0" via=":n75_2_0" dir="t" state="M"/>
    <connection from="-e74" to="e82" fromLane="0" toLane="0" via=":n65_2_0" dir="s" state="M"/>
    <connection from="-e74" to="e74" fromLane="0" toLane="0" via=":n65_3_0" dir="t" state="M"/>
    <connection from="-e75" to="-e83" fromLane="0" toLane="0" via=":n76_0_0" dir="s" state="M"/>
    <connection from="-e75" to="-e73" fromLane="0" toLane="0" via=":n76_1_0" dir="l" state="M"/>
    <connection from="-e75" to="e75" fromLane="0" toLane="0" via=":n76_2_0" dir="t" state="M"/>
    <connection from="-e76" to="-e75" fromLane="0" toLane="0" via=":n66_0_0" dir="r" state="M"/>
    <connection from="-e76" to="-e72" fromLane="0" toLane="0" via=":n66_1_0" dir="s" state="M"/>
    <connection from="-e76" to="e76" fromLane="0" toLane="0" via=":n66_2_0" dir="t" state="M"/>
    <connection from="-e77" to="-e76" fromLane="0" toLane="0" via=":n69_6_0" dir="r" state="M"/>
    <connection from="-e77" to="e78" fromLane="0" toLane="0" via=":n69_7_0" dir="l" state="M"/>
    <connection from="-e77" to="e77" fromLane="0" toLane="0" via=":n69_8_0" dir="t" state="M"/>
    <connection from="-e78" to="e77" fromLane="0" toLane="0" via=":n69_0_0" dir="r" state="M"/>
    <connection from="-e78" to="-e76" fromLane="0" toLane="0" via=":n69_1_0" dir="s" state="M"/>
    <connection from="-e78" to="e78" fromLane="0" toLane="0" via=":n69_2_0" dir="t" state="M"/>
    <connection from="-e79" to="e26" fromLane="0" toLane="0" via=":n17_2_0" dir="s" state="M"/>
    <connection from="-e79" to="e79" fromLane="0" toLane="0" via=":n17_3_0" dir="t" state="M"/>
    <connection from="-e8" to="e8" fromLane="0" toLane="0" via=":n9_0_0" dir="t" state="M"/>
    <connection from="-e80" to="e31" fromLane="0" toLane="0" via=":n21_0_0" dir="l" state="M"/>
    <connection from="-e80" to="e80" fromLane="0" toLane="0" via=":n21_1_0" dir="t" state="M"/>
    <connection from="-e81" to="e44" fromLane="0" toLane="0" via=":n26_2_0" dir="s" state="M"/>
    <connection from="-e81" to="e81" fromLane="0" toLane="0" via=":n26_3_0" dir="t" state="M"/>
    <connection from="-e82" to="e74" fromLane="0" toLane="0" via=":n65_0_0" dir="s" state="M"/>
    <connection from="-e82" to="e82" fromLane="0" toLane="0" via=":n65_1_0" dir="t" state="M"/>
    <connection from="-e83" to="e83" fromLane="0" toLane="0" via=":n67_0_0" dir="t" state="M"/>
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
    <connection from="e17" to="-e79" fromLane="0" toLane="0" via=":n72_3_0" dir="s" state="M"/>
    <connection from="e17" to="-e19" fromLane="0" toLane="0" via=":n72_4_0" dir="l" state="M"/>
    <connection from="e17" to="-e17" fromLane="0" toLane="0" via=":n72_5_0" dir="t" state="M"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" via=":n18_2_0" dir="s" state="M"/>
    <connection from="e18" to="-e18" fromLane="0" toLane="0" via=":n18_3_0" dir="t" state="M"/>
    <connection from="e19" to="-e17" fromLane="0" toLane="0" via=":n72_6_0" dir="r" state="M"/>
    <connection from="e19" to="-e79" fromLane="0" toLane="0" via=":n72_7_0" dir="s" state="M"/>
    <connection from="e19" to="-e19" fromLane="0" toLane="0" via=":n72_8_0" dir="t" state="M"/>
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
    <connection from="e23" to="-e80" fromLane="0" toLane="0" via=":n73_6_0" dir="s" state="M"/>
    <connection from="e23" to="-e24" fromLane="0" toLane="0" via=":n73_7_0" dir="r" state="M"/>
    <connection from="e23" to="-e23" fromLane="0" toLane="0" via=":n73_8_0" dir="t" state="M"/>
    <connection from="e24" to="-e80" fromLane="0" toLane="0" via=":n73_3_0" dir="s" state="M"/>
    <connection from="e24" to="-e23" fromLane="0" toLane="0" via=":n73_4_0" dir="l" state="M"/>
    <connection from="e24" to="-e24" fromLane="0" toLane="0" via=":n73_5_0" dir="t" state="M"/>
    <connection from="e25" to="e34" fromLane="0" toLane="0" via=":n23_3_0" dir="r" state="M"/>
    <connection from="e25" to="-e33" fromLane="0" toLane="0" via=":n23_4_0" dir="l" state="M"/>
    <connection from="e25" to="-e25" fromLane="0" toLane="0" via=":n23_5_0" dir="t" state="M"/>
    <connection from="e26" to="e29" fromLane="0" toLane="0" via=":n24_3_0" dir="s" state="M"/>
    <connection from="e26" to="e28" fromLane="0" toLane="0" via=":n24_4_0" dir="L" state="M"/>
    <connection from="e26" to="-e26" fromLane="0" toLane="0" via=":n24_5_0" dir="t" state="M"/>
    <connection from="e27" to="e37" fromLane="0" toLane="0" via=":n25_3_0" dir="s" state="M"/>
    <connection from="e27" to="-e36" fromLane="0" toLane="0" via=":n25_4_0" dir="l" state="M"/>
    <connection from="e27" to="-e27" fromLane="0" toLane="0" via=":n25_5_0" dir="t" state="M"/>
    <connection from="e28" to="-e81" fromLane="0" toLane="0" via=":n74_3_0" dir="s" state="M"/>
    <connection from="e28" to="e43" fromLane="0" toLane="0" via=":n74_4_0" dir="l" state="M"/>
    <connection from="e28" to="-e28" fromLane="0" toLane="0" via=":n74_5_0" dir="t" state="M"/>
    <connection from="e29" to="e38" fromLane="0" toLane="0" via=":n27_2_0" dir="r" state="M"/>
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
    <connection from="e70" to="-e82" fromLane="0" toLane="0" via=":n75_3_0" dir="s" state="M"/>
    <connection from="e70" to="e73" fromLane="0" toLane="0" via=":n75_4_0" dir="r" state="M"/>
    <connection from="e70" to="-e70" fromLane="0" toLane="0" via=":n75_5_0" dir="t" state="M"/>
    <connection from="e71" to="-e69" fromLane="0" toLane="0" via=":n64_6_0" dir="r" state="M"/>
    <connection from="e71" to="e72" fromLane="0" toLane="0" via=":n64_7_0" dir="l" state="M"/>
    <connection from="e71" to="-e71" fromLane="0" toLane="0" via=":n64_8_0" dir="t" state="M"/>
    <connection from="e72" to="e76" fromLane="0" toLane="0" via=":n66_3_0" dir="s" state="M"/>
    <connection from="e72" to="-e75" fromLane="0" toLane="0" via=":n66_4_0" dir="l" state="M"/>
    <connection from="e72" to="-e72" fromLane="0" toLane="0" via=":n66_5_0" dir="t" state="M"/>
    <connection from="e73" to="-e83" fromLane="0" toLane="0" via=":n76_3_0" dir="s" state="M"/>
    <connection from="e73" to="e75" fromLane="0" toLane="0" via=":n76_4_0" dir="r" state="M"/>
    <connection from="e73" to="-e73" fromLane="0" toLane="0" via=":n76_5_0" dir="t" state="M"/>
    <connection from="e74" to="-e74" fromLane="0" toLane="0" via=":n68_0_0" dir="t" state="M"/>
    <connection from="e75" to="-e72" fromLane="0" toLane="0" via=":n66_6_0" dir="r" state="M"/>
    <connection from="e75" to="e76" fromLane="0" toLane="0" via=":n66_7_0" dir="l" state="M"/>
    <connection from="e75" to="-e75" fromLane="0" toLane="0" via=":n66_8_0" dir="t" state="M"/>
    <connection from="e76" to="e78" fromLane="0" toLane="0" via=":n69_3_0" dir="s" state="M"/>
    <connection from="e76" to="e77" fromLane="0" toLane="0" via=":n69_4_0" dir="l" state="M"/>
    <connection from="e76" to="-e76" fromLane="0" toLane="0" via=":n69_5_0" dir="t" state="M"/>
    <connection from="e77" to="-e77" fromLane="0" toLane="0" via=":n70_0_0" dir="t" state="M"/>
    <connection from="e78" to="-e78" fromLane="0" toLane="0" via=":n71_0_0" dir="t" state="M"/>
    <connection from="e79" to="-e19" fromLane="0" toLane="0" via=":n72_0_0" dir="s" state="M"/>
    <connection from="e79" to="-e17" fromLane="0" toLane="0" via=":n72_1_0" dir="L" state="M"/>
    <connection from="e79" to="-e79" fromLane="0" toLane="0" via=":n72_2_0" dir="t" state="M"/>
    <connection from="e8" to="e9" fromLane="0" toLane="0" via=":n10_6_0" dir="r" state="M"/>
    <connection from="e8" to="e10" fromLane="0" toLane="0" via=":n10_7_0" dir="s" state="M"/>
    <connection from="e8" to="-e8" fromLane="0" toLane="0" via=":n10_8_0" dir="t" state="M"/>
    <connection from="e80" to="-e23" fromLane="0" toLane="0" via=":n73_0_0" dir="s" state="M"/>
    <connection from="e80" to="-e24" fromLane="0" toLane="0" via=":n73_1_0" dir="L" state="M"/>
    <connection from="e80" to="-e80" fromLane="0" toLane="0" via=":n73_2_0" dir="t" state="M"/>
    <connection from="e81" to="e43" fromLane="0" toLane="0" via=":n74_0_0" dir="r" state="M"/>
    <connection from="e81" to="-e28" fromLane="0" toLane="0" via=":n74_1_0" dir="s" state="M"/>
    <connection from="e81" to="-e81" fromLane="0" toLane="0" via=":n74_2_0" dir="t" state="M"/>
    <connection from="e82" to="-e70" fromLane="0" toLane="0" via=":n75_6_0" dir="s" state="M"/>
    <connection from="e82" to="e73" fromLane="0" toLane="0" via=":n75_7_0" dir="L" state="M"/>
    <connection from="e82" to="-e82" fromLane="0" toLane="0" via=":n75_8_0" dir="t" state="M"/>
    <connection from="e83" to="-e73" fromLane="0" toLane="0" via=":n76_6_0" dir="s" state="M"/>
    <connection from="e83" to="e75" fromLane="0" toLane="0" via=":n76_7_0" dir="L" state="M"/>
    <connection from="e83" to="-e83" fromLane="0" toLane="0" via=":n76_8_0" dir="t" state="M"/>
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
    <connection from=":n12_6" to="-e11" fromLane="0" toLane="0" dir="r" state="M"/>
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
    <connection from=":n17_0" to="e79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_1" to="e26" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n17_2" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_3" to="e79" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n21_0" to="e31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n21_1" to="e80" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n21_2" to="e80" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_3" to="e31" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n26_0" to="e81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_1" to="e44" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n26_2" to="e44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_3" to="e81" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n27_0" to="-e29" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n27_1" to="e38" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n27_2" to="e38" fromLane="0" toLane="0" dir="r" state="M"/>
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
    <connection from=":n64_0" to="-e71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n64_1" to="-e69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n64_2" to="e72" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n64_3" to="e72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n64_4" to="-e71" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n64_5" to="-e69" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n64_6" to="-e69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n64_7" to="e72" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n64_8" to="-e71" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n65_0" to="e74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n65_1" to="e82" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n65_2" to="e82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n65_3" to="e74" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_0" to="-e75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n66_1" to="-e72" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n66_2" to="e76" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_3" to="e76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n66_4" to="-e75" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n66_5" to="-e72" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n66_6" to="-e72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n66_7" to="e76" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n66_8" to="-e75" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n67_0" to="e83" fromLane="0" toLane="0" dir="t" state="M"/>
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
    <connection from=":n72_0" to="-e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n72_1" to="-e17" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n72_2" to="-e79" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n72_3" to="-e79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n72_4" to="-e19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n72_5" to="-e17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n72_6" to="-e17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n72_7" to="-e79" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n72_8" to="-e19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n73_0" to="-e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n73_1" to="-e24" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n73_2" to="-e80" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n73_3" to="-e80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n73_4" to="-e23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n73_5" to="-e24" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n73_6" to="-e80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n73_7" to="-e24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n73_8" to="-e23" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n74_0" to="e43" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n74_1" to="-e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n74_2" to="-e81" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n74_3" to="-e81" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n74_4" to="e43" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n74_5" to="-e28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n74_6" to="-e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n74_7" to="-e81" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n74_8" to="e43" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n75_0" to="-e82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n75_1" to="-e70" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n75_2" to="e73" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n75_3" to="-e82" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n75_4" to="e73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n75_5" to="-e70" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n75_6" to="-e70" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n75_7" to="e73" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n75_8" to="-e82" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n76_0" to="-e83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n76_1" to="-e73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n76_2" to="e75" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n76_3" to="-e83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n76_4" to="e75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n76_5" to="-e73" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n76_6" to="-e73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n76_7" to="e75" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":n76_8" to="-e83" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_0" to="e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_1" to="-e7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n8_2" to="-e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n8_3" to="e15" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n9_0" to="e8" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
