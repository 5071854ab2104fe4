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
    <vType id="recreational" length="12.00" minGap="6.00" maxSpeed="6.00" vClass="ship" width="4.00" sigma="0">
        <param key="vw.least_depth_m" value="1.5"/>
        <param key="vw.type" value="recreational"/>
        <param key="vw.vertical_clearance_m" value="5"/>
    </vType>
    <vehicle id="od2_annapolis_eastern_bay_recreational.0" type="recreational" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e60 e61 e68"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.0" type="recreational" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od4_choptank_bay_south_coastal_feeder.0" type="coastal_feeder" depart="0.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e18 -e12 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="4"/>
    </vehicle>
    <vType id="ferry" length="170.00" minGap="85.00" maxSpeed="10.80" vClass="ship" width="27.00" sigma="0">
        <param key="vw.least_depth_m" value="7.15"/>
        <param key="vw.type" value="ferry"/>
        <param key="vw.vertical_clearance_m" value="41"/>
    </vType>
    <vehicle id="od0_bay_south_bay_north_ferry.0" type="ferry" depart="120.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_ferry.0" type="ferry" depart="120.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.0" type="recreational" depart="240.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.0" type="recreational" depart="240.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od4_choptank_bay_south_recreational.0" type="recreational" depart="360.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e25 -e33 e32 -e38 -e29 -e26 e79 -e19 -e18 -e12 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="4"/>
    </vehicle>
    <vType id="tug" length="25.00" minGap="12.50" maxSpeed="5.50" vClass="ship" width="8.00" sigma="0">
        <param key="vw.least_depth_m" value="3.5"/>
        <param key="vw.type" value="tug"/>
        <param key="vw.vertical_clearance_m" value="11"/>
    </vType>
    <vehicle id="od2_annapolis_eastern_bay_tug.0" type="tug" depart="450.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e60 e61 e68"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_tug.0" type="tug" depart="450.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_tug.0" type="tug" depart="480.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_tug.0" type="tug" depart="480.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_coastal_feeder.1" type="coastal_feeder" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_coastal_feeder.1" type="coastal_feeder" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_eastern_bay_recreational.1" type="recreational" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e60 e61 e68"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_recreational.1" type="recreational" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od5_bay_south_choptank_coastal_feeder.0" type="coastal_feeder" depart="1800.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e12 e18"/>
        <param key="vw.od_row" value="5"/>
    </vehicle>
    <vehicle id="od0_bay_south_bay_north_recreational.1" type="recreational" depart="1920.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e13 e14 e21 e27 e37 e41 e42 e47 e54 e55 e63 e67 e69 e72 e76 e78"/>
        <param key="vw.od_row" value="0"/>
    </vehicle>
    <vehicle id="od1_bay_north_bay_south_recreational.1" type="recreational" depart="1920.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e78 -e76 -e72 -e69 -e67 -e63 -e55 -e54 -e47 -e42 -e41 -e37 -e27 -e21 -e14 -e13 -e11 -e6 -e5 -e3 -e0"/>
        <param key="vw.od_row" value="1"/>
    </vehicle>
    <vehicle id="od2_annapolis_eastern_bay_tug.1" type="tug" depart="2025.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e77 -e76 -e72 -e69 -e67 -e60 e61 e68"/>
        <param key="vw.od_row" value="2"/>
    </vehicle>
    <vehicle id="od3_eastern_bay_annapolis_tug.1" type="tug" depart="2025.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="-e68 -e61 e60 e67 e69 e72 e76 e77"/>
        <param key="vw.od_row" value="3"/>
    </vehicle>
    <vehicle id="od5_bay_south_choptank_recreational.0" type="recreational" depart="2160.00" departLane="best" departPos="base" departSpeed="2.00">
        <route edges="e0 e3 e5 e6 e11 e12 e18 e19 -e79 e26 e29 e38 -e32 e33 -e25"/>
        <param key="vw.od_row" value="5"/>
    </vehicle>
</routes>
