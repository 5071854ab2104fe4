<?xml version="1.0" encoding="UTF-8"?>

<!-- routed by duarouter (vwsim demand) -->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="coastal_feeder" length="149.00" minGap="74.50" maxSpeed="9.50" vClass="ship" width="23.25" sigma="0">
        <param key="vw.least_depth_m" value="9.35"/>
        <param key="vw.type" value="coastal_feeder"/>
        <param key="vw.vertical_clearance_m" value="39"/>
    </vType>
    <vehicle id="od0_bay_south_bay_north_coastal_feeder.0" type="coastal_feeder" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_coastal_feeder.0" type="coastal_feeder" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_coastal_feeder.0" type="coastal_feeder" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 e12 e18"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_coastal_feeder.0" type="coastal_feeder" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vType id="ferry" length="170.00" minGap="85.00" maxSpeed="10.80" vClass="ship" width="27.00" sigma="0">
        <param key="vw.least_depth_m" value="7.15"/>
        <param key="vw.type" value="ferry"/>
        <param key="vw.vertical_clearance_m" value="41"/>
    </vType>
    <vehicle id="od0_bay_south_bay_north_ferry.0" type="ferry" depart="60.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_ferry.0" type="ferry" depart="60.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_ferry.0" type="ferry" depart="90.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 e12 e18 e19 -e79 e26 e29"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_ferry.0" type="ferry" depart="90.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vType id="recreational" length="12.00" minGap="6.00" maxSpeed="6.00" vClass="ship" width="4.00" sigma="0">
        <param key="vw.least_depth_m" value="1.5"/>
        <param key="vw.type" value="recreational"/>
        <param key="vw.vertical_clearance_m" value="5"/>
    </vType>
    <vehicle id="od0_bay_south_bay_north_recreational.0" type="recreational" depart="120.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.0" type="recreational" depart="120.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vType id="tug" length="25.00" minGap="12.50" maxSpeed="5.50" vClass="ship" width="8.00" sigma="0">
        <param key="vw.least_depth_m" value="3.5"/>
        <param key="vw.type" value="tug"/>
        <param key="vw.vertical_clearance_m" value="11"/>
    </vType>
    <vehicle id="od0_bay_south_bay_north_tug.0" type="tug" depart="180.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_tug.0" type="tug" depart="180.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_recreational.0" type="recreational" depart="180.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.0" type="recreational" depart="180.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_tug.0" type="tug" depart="270.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_tug.0" type="tug" depart="270.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.1" type="recreational" depart="700.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.1" type="recreational" depart="700.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_tug.1" type="tug" depart="1035.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_tug.1" type="tug" depart="1035.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_recreational.1" type="recreational" depart="1035.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.1" type="recreational" depart="1035.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_coastal_feeder.1" type="coastal_feeder" depart="1200.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_coastal_feeder.1" type="coastal_feeder" depart="1200.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.2" type="recreational" depart="1280.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.2" type="recreational" depart="1280.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_tug.1" type="tug" depart="1380.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_tug.1" type="tug" depart="1380.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_coastal_feeder.1" type="coastal_feeder" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 e12 e18"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_coastal_feeder.1" type="coastal_feeder" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_ferry.1" type="ferry" depart="1830.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_ferry.1" type="ferry" depart="1830.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.3" type="recreational" depart="1860.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.3" type="recreational" depart="1860.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_tug.2" type="tug" depart="1890.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_tug.2" type="tug" depart="1890.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_recreational.2" type="recreational" depart="1890.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.2" type="recreational" depart="1890.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_coastal_feeder.2" type="coastal_feeder" depart="2400.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_coastal_feeder.2" type="coastal_feeder" depart="2400.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.4" type="recreational" depart="2440.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.4" type="recreational" depart="2440.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_tug.2" type="tug" depart="2490.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_tug.2" type="tug" depart="2490.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_tug.3" type="tug" depart="2745.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_tug.3" type="tug" depart="2745.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_choptank_recreational.3" type="recreational" depart="2745.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 e46 -e43 -e28 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.3" type="recreational" depart="2745.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.5" type="recreational" depart="3020.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.5" type="recreational" depart="3020.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
</routes>
