#!/usr/bin/python3
"""End to end: every direction vwsim writes is measured from true north, read independently of
our C++ code (geodesy on the WGS-84 ellipsoid written here, tshark and gpsdecode as decoders).

1. truth.csv cog_deg against the bearing between the fixes before and after (lat_deg/lon_deg),
   on the Chesapeake chart net (UTM 18, ~1.4° west of its central meridian: convergence ≈ 0.9°)
   and on the demo net (UTM 32, ~2.4° west: ≈ 1.9°): |median| < 0.05°.
2. Radar (scenarios/radar_chesapeake.json, both shore sites: X and S band): the azimuth of each
   vessel's echo in the CAT240 pcap (tshark's field values) against the geodesic azimuth from the
   site to the vessel: |median| within one spoke.
3. AIS (scenarios/ais_demo.json, demo net): course and heading as gpsdecode decodes them against
   the bearing of successive reported positions of the vessel.
4. A scheduled take-over with a heading set point of X° (true) on the demo net: truth.csv's
   heading settles on X°.
usage: check_true_north.py VWSIM OUT_DIR SOURCE_DIR
"""
import bisect
import collections
import csv
import glob
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

vwsim, out_dir, source_dir = sys.argv[1:4]
shutil.rmtree(out_dir, ignore_errors=True)
os.makedirs(out_dir)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402

A_M, F = 6378137.0, 1 / 298.257223563  # WGS-84
E2 = F * (2 - F)


def step_bearing_deg(lat0, lon0, lat1, lon1):
    """Bearing of a short step (metres to a few hundred metres), clockwise from true north:
    east and north lengths from the prime-vertical and meridian radii of curvature."""
    phi = math.radians(0.5 * (lat0 + lat1))
    w = 1 - E2 * math.sin(phi) ** 2
    n, m = 1 / math.sqrt(w), (1 - E2) / w ** 1.5
    east = math.radians(lon1 - lon0) * math.cos(phi) * n
    north = math.radians(lat1 - lat0) * m
    return math.degrees(math.atan2(east, north)) % 360


def geodesic_azimuth_deg(lat1, lon1, lat2, lon2):
    """Forward azimuth at point 1 of the geodesic to point 2 (Vincenty's inverse iteration)."""
    u1, u2 = math.atan((1 - F) * math.tan(math.radians(lat1))), math.atan((1 - F) * math.tan(math.radians(lat2)))
    big_l = math.radians(lon2 - lon1)
    lam = big_l
    for _ in range(200):
        sin_l, cos_l = math.sin(lam), math.cos(lam)
        sin_s = math.hypot(math.cos(u2) * sin_l, math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * cos_l)
        cos_s = math.sin(u1) * math.sin(u2) + math.cos(u1) * math.cos(u2) * cos_l
        sigma = math.atan2(sin_s, cos_s)
        sin_a = math.cos(u1) * math.cos(u2) * sin_l / sin_s
        cos2_a = 1 - sin_a ** 2
        cos_2sm = cos_s - 2 * math.sin(u1) * math.sin(u2) / cos2_a
        c = F / 16 * cos2_a * (4 + F * (4 - 3 * cos2_a))
        previous = lam
        lam = big_l + (1 - c) * F * sin_a * (sigma + c * sin_s * (cos_2sm + c * cos_s * (-1 + 2 * cos_2sm ** 2)))
        if abs(lam - previous) < 1e-13:
            break
    return math.degrees(math.atan2(math.cos(u2) * math.sin(lam),
                                   math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * math.cos(lam))) % 360


def signed_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def case_file(name, edit):
    """The committed scenario with its paths made absolute, edited by `edit`."""
    path = os.path.join(source_dir, "scenarios", name)
    s = json.load(open(path))
    base = os.path.dirname(path)
    for key in ("net", "config"):
        if key in s["sumo"]:
            s["sumo"][key] = os.path.normpath(os.path.join(base, s["sumo"][key]))
    if "routes" in s["sumo"]:
        s["sumo"]["routes"] = [os.path.normpath(os.path.join(base, r)) for r in s["sumo"]["routes"]]
    if "world" in s.get("radar", {}):
        s["radar"]["world"] = os.path.normpath(os.path.join(base, s["radar"]["world"]))
    edit(s)
    out = os.path.join(out_dir, name)
    json.dump(s, open(out, "w"), indent=1)
    return out


def run(case, out, duration_s):
    args = [vwsim, "run"] + ([case] if case else []) + ["--out", out, "--duration", str(duration_s), "--quiet"]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"vwsim failed ({r.returncode}): {r.stderr}")
    return out


def read_truth(out):
    rows = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(out, "truth.csv"))):
        rows[r["id"]].append(r)
    return rows


def truth_course_errors(out):
    """cog_deg at t against the bearing from the fix at t − 1 to the fix at t + 1, where the
    vessel moves steadily (the course over the two steps is the course at t)."""
    errors = []
    for track in read_truth(out).values():
        for a, r, b in zip(track, track[1:], track[2:]):
            if float(b["t_s"]) - float(a["t_s"]) > 2.01 or float(r["sog_mps"]) < 1.0:
                continue
            if abs(float(r["rot_degps"])) > 0.05:
                continue
            bearing = step_bearing_deg(float(a["lat_deg"]), float(a["lon_deg"]), float(b["lat_deg"]), float(b["lon_deg"]))
            errors.append(signed_deg(float(r["cog_deg"]) - bearing))
    return errors


# 1. Truth course on a chart net far from its central meridian and on the demo net.
medians = {}
for label, case, duration in (("chesapeake", case_file("chesapeake.json", lambda s: None), 600),
                              ("demo", None, 600)):
    out = run(case, os.path.join(out_dir, "truth_" + label), duration)
    e = truth_course_errors(out)
    check(len(e) > 500, f"{label}: only {len(e)} steady truth steps")
    medians[label] = statistics.median(e) if e else float("nan")
    print(f"{label}: truth cog − bearing of the fixes, median {medians[label]:+.4f}° over {len(e)} steps", flush=True)
    check(abs(medians[label]) < 0.05, f"{label}: truth cog − bearing of the fixes, median {medians[label]:+.4f}°")

# 2. Radar echoes against the geodesic azimuth from the site.
def radar_edit(s):
    for r in s["radar"]["sites"] + s["radar"]["vessels"]:
        r["udp"] = dict(r["udp"], port=9)
    # The S-band site sees land and clutter out to ~2 km and its vessels lie 11–16 km out: its
    # video reaches 20 km here (same cell size), so that it has echoes to measure.
    for r in s["radar"]["sites"]:
        if r["id"] == "kent_island":
            r["parameters"].update({"max_range_m": 20000, "range_cells": 2048})


radar_case = case_file("radar_chesapeake.json", radar_edit)
radar_out = run(radar_case, os.path.join(out_dir, "radar"), 20)
radar_scenario = json.load(open(radar_case))
truth = read_truth(radar_out)
times = {}
for vid, track in truth.items():
    times[vid] = [float(r["t_s"]) for r in track]
start_utc_s = 1781078400.0  # the scenario gives no start_utc: the default, 2026-06-10T08:00:00Z
check("start_utc" not in radar_scenario, "the radar scenario sets start_utc: read it here")
radar_medians = {}
# Both shore sites: X band (western_shore) and S band (kent_island, other parameters and its own
# convergence at the site).
for site in radar_scenario["radar"]["sites"]:
    pcap = os.path.join(radar_out, site["pcap"])
    fields = subprocess.run(["tshark", "-r", pcap, "-d", "udp.port==9,asterix", "-T", "fields", "-e", "frame.time_epoch",
                             "-e", "asterix.240_000_VALUE", "-e", "asterix.240_041_STARTAZ", "-e", "asterix.240_041_ENDAZ",
                             "-e", "asterix.240_041_STARTRG", "-e", "asterix.240_041_CELLDUR",
                             "-e", "asterix.240_049_NBVB", "-e", "asterix.240_049_NBCELLS", "-e", "udp.payload"],
                            capture_output=True, text=True).stdout.splitlines()
    spokes = []  # (utc, start az, end az, start cell, cell_m, cells)
    for line in fields:
        utc, kind, az0, az1, rg, dur, nbvb, nbcells, payload = (line.split("\t") + [""] * 9)[:9]
        if kind != "2":
            continue
        data = bytes.fromhex(payload.replace(":", ""))
        nbvb = int(nbvb)
        # I240/052 (or 051/050): REP then the video octets; I240/140 (3 octets) closes the record.
        block_end = len(data) - 3
        rep_blocks = [(256, block_end), (64, block_end), (4, block_end)]
        cells = None
        for size, end in rep_blocks:
            rep = (nbvb + size - 1) // size
            begin = end - rep * size
            if begin >= 1 and data[begin - 1] == rep:
                cells = data[begin:begin + int(nbcells)]
                break
        check(cells is not None, f"{site['id']}: no video block in a spoke")
        if cells is None:
            break
        spokes.append((float(utc), float(az0), float(az1), int(rg), 299792458.0 * float(dur) * 1e-15 / 2, cells))
    check(len(spokes) > 4 * 4096, f"{site['id']}: {len(spokes)} spokes")
    errors = []
    azimuths = 4096
    for rev in range(len(spokes) // azimuths):
        chunk = spokes[rev * azimuths:(rev + 1) * azimuths]
        for vid, track in truth.items():
            ts = times[vid]

            def where(t):
                k = bisect.bisect_right(ts, t) - 1
                if k < 0 or k + 1 >= len(ts):
                    return None
                a, b = track[k], track[k + 1]
                f = (t - ts[k]) / (ts[k + 1] - ts[k])
                return (float(a["lat_deg"]) + f * (float(b["lat_deg"]) - float(a["lat_deg"])),
                        float(a["lon_deg"]) + f * (float(b["lon_deg"]) - float(a["lon_deg"])))

            # Where the vessel is when the beam passes it: first guess at mid revolution.
            p = where(chunk[azimuths // 2][0] - start_utc_s)
            if p is None:
                continue
            s_near = int(geodesic_azimuth_deg(site["lat_deg"], site["lon_deg"], *p) / 360.0 * azimuths) % azimuths
            p = where(chunk[s_near][0] - start_utc_s)
            if p is None:
                continue
            az = geodesic_azimuth_deg(site["lat_deg"], site["lon_deg"], *p)
            # Range on the sphere of mean radius is enough to find the cells.
            p1, p2 = math.radians(site["lat_deg"]), math.radians(p[0])
            dl = math.radians(p[1] - site["lon_deg"])
            rng = 6371000.0 * math.acos(min(1.0, math.sin(p1) * math.sin(p2) + math.cos(p1) * math.cos(p2) * math.cos(dl)))
            if not 1500.0 < rng < 20000.0:
                continue
            # Spokes within ±3° of the geodesic azimuth: the strongest cell within the hull's
            # reach; the echo's extent is where that stands above half its peak over the floor.
            strength = []
            for sp in chunk:
                off = signed_deg(0.5 * (sp[1] + (sp[2] if sp[2] > sp[1] else sp[2] + 360.0)) - az)
                if abs(off) > 3.0:
                    continue
                c0 = max(0, int((rng - 120.0) / sp[4]) - sp[3])
                c1 = min(len(sp[5]), int((rng + 120.0) / sp[4]) - sp[3] + 1)
                strength.append((off, max(sp[5][c0:c1]) if c1 > c0 else 0))
            if len(strength) < 10:
                continue
            strength.sort()
            floor = statistics.median(v for _, v in strength)
            peak = max(v for _, v in strength)
            if peak - floor < 20:  # no clear echo (hidden, beyond the horizon, another ship near)
                continue
            above = [o for o, v in strength if v >= floor + 0.5 * (peak - floor)]
            errors.append(0.5 * (above[0] + above[-1]))
    spoke_deg = 360.0 / 4096
    check(len(errors) >= 5, f"{site['id']}: only {len(errors)} vessel echoes measured")
    radar_medians[site["id"]] = statistics.median(errors) if errors else float("nan")
    check(abs(radar_medians[site["id"]]) < spoke_deg,
          f"{site['id']}: echo azimuth − geodesic azimuth, median {radar_medians[site['id']]:+.3f}° "
          f"(one spoke {spoke_deg:.3f}°, {len(errors)} echoes)")

# 3. AIS as gpsdecode reads it, on the demo net (convergence ≈ 1.9°).
ais_case = case_file("ais_demo.json", lambda s: None)
ais_out = run(ais_case, os.path.join(out_dir, "ais"), 600)
sentences = []
for log in sorted(glob.glob(os.path.join(ais_out, "*.log"))):
    # The log's NMEA 4.0 tag block goes: gpsdecode reads the bare sentence.
    sentences += [line[line.index("!AIVDM"):] for line in open(log, errors="replace") if "!AIVDM" in line]
    if sentences:
        break
check(len(sentences) > 200, f"AIS: {len(sentences)} !AIVDM sentences")
decoded = subprocess.run(["gpsdecode", "-j"], input="".join(sentences), capture_output=True, text=True).stdout
reports = collections.defaultdict(list)
for line in decoded.splitlines():
    m = json.loads(line)
    if m.get("type") in (1, 2, 3, 18) and "speed" in m and m.get("lat", 91) < 91 and m.get("course", 360) < 360:
        reports[m["mmsi"]].append(m)
course_errors, heading_errors = [], []
for mmsi, rs in reports.items():
    for a, b, c in zip(rs, rs[1:], rs[2:]):
        if min(a["speed"], b["speed"], c["speed"]) < 1.5 or max(a["speed"], b["speed"], c["speed"]) > 102:  # knots
            continue
        if abs(signed_deg(a["course"] - c["course"])) > 1.0 or b.get("turn", 0) not in (0, "nan", -128):
            continue
        bearing = step_bearing_deg(a["lat"], a["lon"], c["lat"], c["lon"])
        course_errors.append(signed_deg(b["course"] - bearing))
        if b.get("heading", 511) != 511:
            heading_errors.append(signed_deg(b["heading"] - bearing))
check(len(course_errors) > 50, f"AIS: only {len(course_errors)} steady reports")
ais_course = statistics.median(course_errors) if course_errors else float("nan")
ais_heading = statistics.median(heading_errors) if heading_errors else float("nan")
check(abs(ais_course) < 0.1, f"AIS course − bearing of the positions, median {ais_course:+.3f}°")
check(abs(ais_heading) < 0.5, f"AIS heading − bearing of the positions, median {ais_heading:+.3f}°")

# 4. A heading set point is true: a scheduled take-over steering 047° true on the demo net
#    (γ ≈ 1.9°, so a grid set point would read 045.1° in truth.csv) settles on 047° true.
TURNER, SET_POINT_DEG, TAKE_OVER_S, HAND_BACK_S = "start_U_D_inland_motor_cargo.1", 47.0, 250.0, 450.0


def with_heading_event(s):
    s["sensors"]["outputs"] = [{"type": "log", "file": "nmea.log"}]
    s["events"] = [{"t_s": TAKE_OVER_S, "take_over": {"vessel": TURNER, "heading_deg": SET_POINT_DEG}},
                   {"t_s": HAND_BACK_S, "hand_back": {"vessel": TURNER}}]


heading_out = run(case_file("sensors_own_ship.json", with_heading_event), os.path.join(out_dir, "heading"), 500)
held = [float(r["heading_deg"]) for r in read_truth(heading_out)[TURNER]
        if HAND_BACK_S - 60.0 <= float(r["t_s"]) < HAND_BACK_S]
check(len(held) >= 50, f"heading set point: {len(held)} truth rows of {TURNER} in the last minute of the take-over")
held_error = statistics.median(signed_deg(h - SET_POINT_DEG) for h in held) if held else float("nan")
check(abs(held_error) < 0.1, f"heading set point {SET_POINT_DEG}° true: truth heading off by {held_error:+.3f}°")

print("truth cog − bearing: " + ", ".join(f"{k} {v:+.4f}°" for k, v in medians.items()) +
      "; radar echo − geodesic: " + ", ".join(f"{k} {v:+.3f}°" for k, v in radar_medians.items()) +
      f"; AIS course {ais_course:+.3f}°, heading {ais_heading:+.3f}° ({len(course_errors)} reports)"
      f"; heading set point {SET_POINT_DEG}° true held at {held_error:+.3f}°")
if failures:
    print("\n".join(failures))
    sys.exit(1)
