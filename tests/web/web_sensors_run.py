"""The scenario of the web station's sensor tests: scenarios/radar_chesapeake_processing.json
(a shore radar with video processing, one in model mode, five vessels on the Chesapeake chart)
with its paths made absolute and an AIS shore station beside the video radar that logs what it
receives, a base station and an aid to navigation it hears. Run as a script it writes the scenario: web_sensors_run.py SOURCE_DIR OUT.json DURATION_S
"""
import json
import os
import sys

AIS_STATION = "annapolis"
BASE_STATION_MMSI = 3669001
AID_MMSI = 993669018


def write_sensor_scenario(source, path, duration_s):
    base = os.path.join(source, "scenarios")
    s = json.load(open(os.path.join(base, "radar_chesapeake_processing.json")))
    s["sumo"]["net"] = os.path.normpath(os.path.join(base, s["sumo"]["net"]))
    s["sumo"]["routes"] = [os.path.normpath(os.path.join(base, r)) for r in s["sumo"]["routes"]]
    s["radar"]["world"] = os.path.normpath(os.path.join(base, s["radar"]["world"]))
    s["time"]["duration_s"] = duration_s
    s["shore_stations"] = {
        AIS_STATION: {
            "position": {"lat_deg": 38.98752, "lon_deg": -76.42587},
            "antenna_height_m": 30,
            "ais": {"output": {"udp": False, "log_file": "ais_annapolis.log"}},
        },
        # A base station (type 4) the receiver hears; not a receiver itself.
        "kent": {
            "position": {"lat_deg": 38.9823, "lon_deg": -76.3334},
            "antenna_height_m": 25,
            "ais": {"receiver": False, "base_station_mmsi": BASE_STATION_MMSI,
                    "output": {"udp": False, "log_file": False}},
        },
    }
    # An aid to navigation (type 21) whose fixed slots put its first report at 9 s.
    s["ais"] = {"aids_to_navigation": [{"mmsi": AID_MMSI, "name": "WEB TEST BUOY", "aid_type": 24,
                                        "position": {"lat_deg": 38.975, "lon_deg": -76.41}}]}
    with open(path, "w") as f:
        json.dump(s, f, indent=1)
    return path


if __name__ == "__main__":
    write_sensor_scenario(os.path.abspath(sys.argv[1]), sys.argv[2], float(sys.argv[3]))
