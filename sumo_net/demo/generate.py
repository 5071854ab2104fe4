#!/usr/bin/python3
"""Generate the Virtual Waterway demo waterway (fictional, geo-referenced).

Writes SUMO plain XML (demo.nod.xml, demo.edg.xml, demo.con.xml), the demand
(demo.rou.xml), the configuration (demo.sumocfg) and builds demo.net.xml with
netconvert (UTM projection of the lon/lat input).

Usage (from anywhere):
    /usr/bin/python3 sumo_net/demo/generate.py [--outdir DIR] [--netconvert PATH]

The geometry is laid out in a local east/north frame (metres) with a "turtle"
of straights and circular arcs, then converted to WGS84 lon/lat around ORIGIN.
Stdlib only.
"""

import argparse
import math
import os
import subprocess
import sys

# Fictional inland location on the Lower Rhine plain (lat, lon of the river's upstream end).
ORIGIN_LAT_DEG = 51.2000
ORIGIN_LON_DEG = 6.7000

# Arc sampling step along the axis, metres (brief: shape points every <= 100 m along arcs).
ARC_STEP_M = 50.0

# Waterway classes: lane width (m), speed limit (m/s).
RIVER = dict(width=55.0, speed=5.0)
CANAL = dict(width=40.0, speed=3.5)
HARBOUR = dict(width=40.0, speed=2.5)

# River axis, upstream -> downstream: ('S', length_m) or ('A', radius_m, turn_deg, + = starboard/right).
RIVER_START_HEADING_DEG = 350.0
RIVER_PATH = [
    ("S", 1500.0),
    ("A", 1500.0, +40.0),
    ("S", 1200.0),
    ("A", 900.0, -75.0),
    ("S", 1000.0),  # harbour junction in the middle of this reach
    ("A", 1200.0, +50.0),
    ("S", 2000.0),
    ("A", 2500.0, -30.0),
    ("S", 1500.0),  # canal junction in the middle of this reach
    ("A", 700.0, +60.0),
    ("S", 1500.0),
    ("A", 1800.0, -45.0),
    ("S", 2000.0),
]
# Where the branches leave the river (index of the straight in RIVER_PATH, fraction along it).
HARBOUR_AT = (4, 0.5)
CANAL_AT = (8, 0.5)
# Branch paths; the first heading is relative to the river heading at the junction (+ = right).
HARBOUR_REL_HEADING_DEG = -90.0  # left (west) bank, at right angles
HARBOUR_PATH = [("S", 500.0), ("A", 400.0, +50.0), ("S", 200.0)]
CANAL_REL_HEADING_DEG = -90.0  # left (west) bank, at right angles
CANAL_PATH = [
    ("S", 800.0),
    ("A", 1000.0, +40.0),
    ("S", 1500.0),
    ("A", 800.0, -30.0),
    ("S", 600.0),
]

# WGS84, for the local tangent-plane conversion.
WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563


def turtle(start_xy, heading_deg, path):
    """Polyline (list of (x, y)) of straights and arcs; heading clockwise from north."""
    x, y = start_xy
    h = math.radians(heading_deg)
    pts = [(x, y)]
    for op in path:
        if op[0] == "S":
            x += op[1] * math.sin(h)
            y += op[1] * math.cos(h)
            pts.append((x, y))
        else:
            radius, turn = op[1], math.radians(op[2])
            n = max(2, int(math.ceil(radius * abs(turn) / ARC_STEP_M)))
            side = 1.0 if turn > 0 else -1.0
            # centre of the arc, to starboard for a right turn
            cx = x + side * radius * math.cos(h)
            cy = y - side * radius * math.sin(h)
            for i in range(1, n + 1):
                hi = h + turn * i / n
                pts.append((cx - side * radius * math.cos(hi), cy + side * radius * math.sin(hi)))
            h += turn
            x, y = pts[-1]
    return pts, math.degrees(h) % 360.0


def reach_point(start_xy, heading_deg, path, index, fraction):
    """Point and heading at `fraction` along the straight path[index]."""
    prefix = path[:index] + [("S", path[index][1] * fraction)]
    pts, h = turtle(start_xy, heading_deg, prefix)
    return pts[-1], h


def split_polyline(pts, at):
    """Split pts at the point `at` (which lies on the polyline); returns (head, tail)."""
    best = None
    for i in range(len(pts) - 1):
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        dx, dy = x1 - x0, y1 - y0
        seg2 = dx * dx + dy * dy
        t = max(0.0, min(1.0, ((at[0] - x0) * dx + (at[1] - y0) * dy) / seg2))
        d = math.hypot(x0 + t * dx - at[0], y0 + t * dy - at[1])
        if best is None or d < best[0]:
            best = (d, i)
    assert best[0] < 1e-6, "split point not on polyline"
    i = best[1]
    head = pts[: i + 1] + [at]
    tail = [at] + pts[i + 1 :]
    # drop degenerate duplicates
    head = [p for j, p in enumerate(head) if j == 0 or math.dist(p, head[j - 1]) > 1e-6]
    tail = [p for j, p in enumerate(tail) if j == 0 or math.dist(p, tail[j - 1]) > 1e-6]
    return head, tail


def length(pts):
    return sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))


def to_lonlat(xy):
    """Local east/north metres around ORIGIN -> (lon, lat) degrees (tangent plane, WGS84 radii)."""
    lat0 = math.radians(ORIGIN_LAT_DEG)
    e2 = WGS84_F * (2.0 - WGS84_F)
    w = math.sqrt(1.0 - e2 * math.sin(lat0) ** 2)
    r_meridian = WGS84_A * (1.0 - e2) / w**3
    r_normal = WGS84_A / w
    x, y = xy
    lat = ORIGIN_LAT_DEG + math.degrees(y / r_meridian)
    lon = ORIGIN_LON_DEG + math.degrees(x / (r_normal * math.cos(lat0)))
    return lon, lat


def fmt(xy):
    lon, lat = to_lonlat(xy)
    return "%.9f,%.9f" % (lon, lat)


def build_geometry():
    """Nodes {id: (x, y)} and waterways [(base_id, fwd, bwd, from, to, pts, cls)] in local metres."""
    river, _ = turtle((0.0, 0.0), RIVER_START_HEADING_DEG, RIVER_PATH)
    h_pt, h_head = reach_point((0.0, 0.0), RIVER_START_HEADING_DEG, RIVER_PATH, *HARBOUR_AT)
    c_pt, c_head = reach_point((0.0, 0.0), RIVER_START_HEADING_DEG, RIVER_PATH, *CANAL_AT)
    river_1, rest = split_polyline(river, h_pt)
    river_2, river_3 = split_polyline(rest, c_pt)
    harbour, _ = turtle(h_pt, h_head + HARBOUR_REL_HEADING_DEG, HARBOUR_PATH)
    canal, _ = turtle(c_pt, c_head + CANAL_REL_HEADING_DEG, CANAL_PATH)
    nodes = {
        "river_upstream_end": river[0],
        "harbour_junction": h_pt,
        "canal_junction": c_pt,
        "river_downstream_end": river[-1],
        "harbour": harbour[-1],
        "canal_end": canal[-1],
    }
    ways = [
        ("river_1", "down", "up", "river_upstream_end", "harbour_junction", river_1, RIVER),
        ("river_2", "down", "up", "harbour_junction", "canal_junction", river_2, RIVER),
        ("river_3", "down", "up", "canal_junction", "river_downstream_end", river_3, RIVER),
        ("harbour_1", "in", "out", "harbour_junction", "harbour", harbour, HARBOUR),
        ("canal_1", "out", "in", "canal_junction", "canal_end", canal, CANAL),
    ]
    return nodes, ways


def check_clearance(ways, min_clear_m=400.0):
    """Waterways that do not share a node must stay apart (no crossing, no touching banks)."""
    for i in range(len(ways)):
        for j in range(i + 1, len(ways)):
            a, b = ways[i], ways[j]
            if {a[3], a[4]} & {b[3], b[4]}:
                continue
            d = min(math.dist(p, q) for p in densify(a[5]) for q in densify(b[5]))
            if d < min_clear_m:
                raise SystemExit("%s and %s are only %.0f m apart" % (a[0], b[0], d))


def densify(pts, step=50.0):
    out = []
    for i in range(len(pts) - 1):
        n = max(1, int(math.ceil(math.dist(pts[i], pts[i + 1]) / step)))
        for k in range(n):
            t = k / n
            out.append((pts[i][0] + t * (pts[i + 1][0] - pts[i][0]), pts[i][1] + t * (pts[i + 1][1] - pts[i][1])))
    out.append(pts[-1])
    return out


HEADER = "<!-- generated by sumo_net/demo/generate.py: edit the script, not this file -->\n"


def write_plain(outdir, nodes, ways):
    with open(os.path.join(outdir, "demo.nod.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
        f.write("<!-- x = longitude, y = latitude (WGS84); netconvert projects them to UTM -->\n")
        f.write("<nodes>\n")
        for nid, xy in nodes.items():
            lon, lat = to_lonlat(xy)
            radius = ' radius="%.0f"' % JUNCTION_RADIUS_M if nid in BRANCH_JUNCTIONS else ""
            f.write('    <node id="%s" x="%.9f" y="%.9f" type="unregulated"%s/>\n' % (nid, lon, lat, radius))
        f.write("</nodes>\n")
    with open(os.path.join(outdir, "demo.edg.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
        f.write("<edges>\n")
        for base, fwd, bwd, frm, to, pts, cls in ways:
            for suffix, a, b, shape in ((fwd, frm, to, pts), (bwd, to, frm, list(reversed(pts)))):
                f.write(
                    '    <edge id="%s_%s" from="%s" to="%s" numLanes="1" speed="%.2f" width="%.1f"'
                    ' allow="ship" spreadType="right" shape="%s"/>\n'
                    % (base, suffix, a, b, cls["speed"], cls["width"], " ".join(fmt(p) for p in shape))
                )
        f.write("</edges>\n")


def connections(ways):
    """Every incoming edge to every outgoing edge at each junction, except the U-turn."""
    inc, out = {}, {}
    for base, fwd, bwd, frm, to, _, _ in ways:
        for eid, a, b in (("%s_%s" % (base, fwd), frm, to), ("%s_%s" % (base, bwd), to, frm)):
            out.setdefault(a, []).append((eid, b))
            inc.setdefault(b, []).append((eid, a))
    cons = []
    for node in inc:
        for e_in, came_from in inc[node]:
            for e_out, goes_to in out.get(node, []):
                if goes_to != came_from:
                    cons.append((e_in, e_out))
    return cons


def write_connections(outdir, ways, turn_shapes=None):
    """The connections; `turn_shapes` {(from, to): local points} gives the junction turns' lanes."""
    with open(os.path.join(outdir, "demo.con.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
        f.write("<connections>\n")
        for a, b in connections(ways):
            shape = (turn_shapes or {}).get((a, b))
            extra = ' shape="%s"' % " ".join(fmt(p) for p in shape) if shape else ""
            f.write('    <connection from="%s" to="%s" fromLane="0" toLane="0"%s/>\n' % (a, b, extra))
        f.write("</connections>\n")


# The branches meet the river at right angles in junctions this large (netconvert's node radius:
# lanes end about this far from the node), and each turn through a junction is drawn as a smooth
# curve between the lane ends (netconvert itself draws them straight in junctions this large):
# the turn radius then stays >= MIN_TURN_RADIUS_M, which the longest hull (the push convoy,
# 185 m) can sail on its rudder.
BRANCH_JUNCTIONS = ("harbour_junction", "canal_junction")
JUNCTION_RADIUS_M = 300.0
MIN_TURN_RADIUS_M = 250.0
TURN_POINTS = 24
BEZIER_ROUND = 0.5523  # control arm / tangent leg of a cubic Bezier close to a circular arc


def affine_fit(src, dst):
    """Least-squares affine map src -> dst (lists of (x, y)); returns f(x, y) -> (x', y')."""
    def solve3(m, v):
        det = lambda a: (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                         - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                         + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
        d = det(m)
        out = []
        for k in range(3):
            mk = [row[:] for row in m]
            for r in range(3):
                mk[r][k] = v[r]
            out.append(det(mk) / d)
        return out

    rows = [(x, y, 1.0) for x, y in src]
    ata = [[sum(r[i] * r[j] for r in rows) for j in range(3)] for i in range(3)]
    cx = solve3(ata, [sum(r[i] * q[0] for r, q in zip(rows, dst)) for i in range(3)])
    cy = solve3(ata, [sum(r[i] * q[1] for r, q in zip(rows, dst)) for i in range(3)])
    return lambda x, y: (cx[0] * x + cx[1] * y + cx[2], cy[0] * x + cy[1] * y + cy[2])


def turn_curve(p0, d0, p3, d1):
    """Cubic Bezier from p0 (heading along unit d0) to p3 (leaving along unit d1)."""
    cross = d0[0] * d1[1] - d0[1] * d1[0]
    if abs(cross) < 1e-3:
        return None  # straight on: netconvert's straight lane is right
    # Where the two lane directions meet: p0 + s d0 = p3 - u d1.
    rx, ry = p3[0] - p0[0], p3[1] - p0[1]
    s = (rx * d1[1] - ry * d1[0]) / cross
    u = (d0[0] * ry - d0[1] * rx) / cross
    p1 = (p0[0] + BEZIER_ROUND * s * d0[0], p0[1] + BEZIER_ROUND * s * d0[1])
    p2 = (p3[0] - BEZIER_ROUND * u * d1[0], p3[1] - BEZIER_ROUND * u * d1[1])
    pts = []
    for i in range(TURN_POINTS + 1):
        t = i / TURN_POINTS
        a, b, c, d = (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3
        pts.append((a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0],
                    a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]))
    return pts


def min_radius_m(pts):
    """Smallest radius of the circles through three consecutive points."""
    r = float("inf")
    for a, b, c in zip(pts, pts[1:], pts[2:]):
        area2 = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        if area2 > 1e-9:
            r = min(r, math.dist(a, b) * math.dist(b, c) * math.dist(a, c) / (2.0 * area2))
    return r


def junction_turn_shapes(outdir, nodes):
    """Smooth lanes for the turns through the branch junctions of the net built in `outdir`."""
    import xml.etree.ElementTree as ET

    root = ET.parse(os.path.join(outdir, "demo.net.xml")).getroot()
    net_xy = {j.get("id"): (float(j.get("x")), float(j.get("y"))) for j in root.iter("junction")}
    to_local = affine_fit([net_xy[n] for n in nodes], [nodes[n] for n in nodes])
    lanes = {}
    for edge in root.iter("edge"):
        if edge.get("function") is None:
            lane = edge.find("lane")
            pts = [tuple(map(float, p.split(","))) for p in lane.get("shape").split()]
            lanes[edge.get("id")] = [to_local(*p) for p in pts]

    def unit(a, b):
        d = math.dist(a, b)
        return ((b[0] - a[0]) / d, (b[1] - a[1]) / d)

    shapes = {}
    for c in root.iter("connection"):
        a, b = c.get("from"), c.get("to")
        if a not in lanes or b not in lanes or c.get("via") is None:
            continue
        edge_to = next(e for e in root.iter("edge") if e.get("id") == a).get("to")
        if edge_to not in BRANCH_JUNCTIONS:
            continue
        la, lb = lanes[a], lanes[b]
        curve = turn_curve(la[-1], unit(la[-2], la[-1]), lb[0], unit(lb[0], lb[1]))
        if curve is None:
            continue
        radius = min_radius_m(curve)
        if radius < MIN_TURN_RADIUS_M:
            raise SystemExit("turn %s -> %s: radius %.0f m < %.0f m" % (a, b, radius, MIN_TURN_RADIUS_M))
        shapes[(a, b)] = curve
    return shapes


# ---------------------------------------------------------------------------------------------
# Demand. Ends: U = river_upstream_end, D = river_downstream_end, C = canal_end, H = harbour.
ROUTES = {
    "U_D": "river_1_down river_2_down river_3_down",
    "U_H": "river_1_down harbour_1_in",
    "U_C": "river_1_down river_2_down canal_1_out",
    "D_U": "river_3_up river_2_up river_1_up",
    "D_H": "river_3_up river_2_up harbour_1_in",
    "D_C": "river_3_up canal_1_out",
    "H_U": "harbour_1_out river_1_up",
    "H_D": "harbour_1_out river_2_down river_3_down",
    "H_C": "harbour_1_out river_2_down canal_1_out",
    "C_U": "canal_1_in river_2_up river_1_up",
    "C_D": "canal_1_in river_3_down",
    "C_H": "canal_1_in river_2_up harbour_1_in",
}

# id, length, width, maxSpeed (m/s), accel, decel, colour. Names and maxSpeed = the vessel library
# (scenarios/vessel_types/<name>.json: length_m, beam_m, service_speed_mps).
VTYPES = [
    ("inland_motor_cargo", 110.0, 11.4, 4.5, 0.08, 0.12, "0.2,0.4,0.8"),
    ("push_convoy", 185.0, 22.8, 3.5, 0.05, 0.08, "0.6,0.3,0.1"),
    ("passenger_rhine", 110.0, 11.4, 5.0, 0.10, 0.15, "1,1,1"),
    ("tug", 25.0, 8.0, 5.5, 0.20, 0.30, "0.9,0.1,0.1"),
    ("recreational", 12.0, 4.0, 6.0, 0.40, 0.60, "1,0.8,0"),
]

# Flows: route, vType, period (s), first departure (s). All end at 3600 s.
FLOWS = [
    # main river traffic
    ("U_D", "inland_motor_cargo", 900, 0), ("D_U", "inland_motor_cargo", 900, 0),
    ("U_D", "push_convoy", 1800, 450), ("D_U", "push_convoy", 1800, 900),
    ("U_D", "passenger_rhine", 3600, 1200), ("D_U", "passenger_rhine", 3600, 300),
    ("U_D", "recreational", 1800, 600), ("D_U", "recreational", 1800, 1500),
    # harbour calls
    ("U_H", "inland_motor_cargo", 1800, 300), ("H_U", "inland_motor_cargo", 1800, 0),
    ("D_H", "inland_motor_cargo", 1800, 200), ("H_D", "inland_motor_cargo", 1800, 1100),
    ("C_H", "inland_motor_cargo", 3600, 100), ("H_C", "inland_motor_cargo", 3600, 1800),
    ("U_H", "tug", 3600, 0), ("H_U", "tug", 3600, 1200),
    ("D_H", "tug", 3600, 2400), ("H_D", "tug", 3600, 600),
    # canal traffic
    ("U_C", "inland_motor_cargo", 1800, 120), ("C_U", "inland_motor_cargo", 1800, 0),
    ("D_C", "inland_motor_cargo", 1800, 1000), ("C_D", "inland_motor_cargo", 1800, 400),
    ("U_C", "push_convoy", 3600, 1500), ("C_D", "push_convoy", 3600, 2000),
    ("C_U", "recreational", 3600, 500), ("D_C", "recreational", 3600, 800),
]

END_S = 3600
DEPART_SPEED_MPS = {"harbour": 2.0, "canal": 3.0, "river": 3.0}
# Vessels under way at t = 0: each flow is taken to have run before t = 0 as well; its earlier
# vessels are placed where they would be at SPEED_AT_START_MPS, if they keep this clearance.
SPEED_AT_START_MPS = 3.5
START_CLEARANCE_M = 500.0
START_EDGE_MARGIN_M = 250.0


def read_net_lengths(outdir):
    """Lengths (m) of the built net's lanes and of the internal lanes between two edges."""
    import xml.etree.ElementTree as ET

    root = ET.parse(os.path.join(outdir, "demo.net.xml")).getroot()
    lane_len = {}
    for edge in root.iter("edge"):
        for lane in edge.iter("lane"):
            lane_len[lane.get("id")] = float(lane.get("length"))
    edge_len = {e.get("id"): lane_len[e.get("id") + "_0"] for e in root.iter("edge") if e.get("function") is None}
    via_len = {}
    for c in root.iter("connection"):
        if c.get("via"):
            via_len[(c.get("from"), c.get("to"))] = lane_len[c.get("via")]
    return edge_len, via_len


def vessels_under_way_at_start(edge_len, via_len):
    """(id, vType, edges, departPos) for the vessels of each flow that departed before t = 0."""
    placed = {}  # edge -> positions taken
    out = []
    for rid, vtype, period, begin in FLOWS:
        edges = ROUTES[rid].split()
        k = 1
        while True:
            travelled = (k * period - begin) * SPEED_AT_START_MPS
            k += 1
            if travelled <= 0:
                continue
            # walk the route: which edge, which position?
            rest, where = travelled, None
            for i, e in enumerate(edges):
                if rest < edge_len[e]:
                    where = (i, rest)
                    break
                rest -= edge_len[e]
                if i + 1 < len(edges):
                    rest -= via_len[(e, edges[i + 1])]
                    if rest < 0:
                        where = (i + 1, 0.0)
                        break
            if where is None:
                break  # would have arrived already
            i, pos = where
            e = edges[i]
            pos = min(max(pos, START_EDGE_MARGIN_M), edge_len[e] - START_EDGE_MARGIN_M)
            if any(abs(pos - p) < START_CLEARANCE_M for p in placed.get(e, [])):
                continue
            placed.setdefault(e, []).append(pos)
            out.append(("start_%s_%s.%d" % (rid, vtype, k - 2), vtype, " ".join(edges[i:]), int(pos)))
    return out


def write_demand(outdir, edge_len, via_len):
    with open(os.path.join(outdir, "demo.rou.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
        f.write('<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">\n')
        for vid, length_m, width_m, vmax, accel, decel, colour in VTYPES:
            f.write(
                '    <vType id="%s" vClass="ship" guiShape="ship" length="%.1f" width="%.1f" minGap="20"'
                ' maxSpeed="%.1f" accel="%.2f" decel="%.2f" emergencyDecel="%.2f" sigma="0"'
                ' speedFactor="1" speedDev="0.05" color="%s">\n'
                '        <param key="vw.type" value="%s"/>\n'
                "    </vType>\n" % (vid, length_m, width_m, vmax, accel, decel, 2 * decel, colour, vid)
            )
        for rid, edges in ROUTES.items():
            f.write('    <route id="%s" edges="%s"/>\n' % (rid, edges))
        # vehicles and flows must be sorted by departure time
        entries = []
        for vid, vtype, edges, pos in vessels_under_way_at_start(edge_len, via_len):
            first = edges.split()[0].split("_")[0]
            entries.append((0, 0, '    <vehicle id="%s" type="%s" depart="0" departLane="best" departPos="%d"'
                            ' departSpeed="%.1f">\n        <route edges="%s"/>\n    </vehicle>\n'
                            % (vid, vtype, pos, DEPART_SPEED_MPS[first], edges)))
        for rid, vtype, period, begin in FLOWS:
            first = ROUTES[rid].split()[0].split("_")[0]
            entries.append((begin, 1, '    <flow id="%s_%s" type="%s" route="%s" begin="%d" end="%d" period="%d"'
                            ' departLane="best" departPos="base" departSpeed="%.1f"/>\n'
                            % (rid, vtype, vtype, rid, begin, END_S, period, DEPART_SPEED_MPS[first])))
        for _, _, text in sorted(entries, key=lambda e: (e[0], e[1])):
            f.write(text)
        f.write("</routes>\n")
    with open(os.path.join(outdir, "demo.sumocfg"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n' + HEADER)
        f.write(
            "<configuration>\n"
            "    <input>\n"
            '        <net-file value="demo.net.xml"/>\n'
            '        <route-files value="demo.rou.xml"/>\n'
            "    </input>\n"
            "    <time>\n"
            '        <begin value="0"/>\n'
            '        <end value="%d"/>\n'
            '        <step-length value="1"/>\n'
            "    </time>\n"
            "    <processing>\n"
            '        <time-to-teleport value="-1"/>\n'
            "    </processing>\n"
            "    <random_number>\n"
            '        <seed value="42"/>\n'
            "    </random_number>\n"
            "</configuration>\n" % END_S
        )


NETCONVERT_OPTIONS = [
    "--node-files", "demo.nod.xml",
    "--edge-files", "demo.edg.xml",
    "--connection-files", "demo.con.xml",
    "--proj.utm",
    "--no-turnarounds",
    "--junctions.corner-detail", "8",
    "--junctions.internal-link-detail", "16",
    "--output-file", "demo.net.xml",
    "--output.street-names", "false",
]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--outdir", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--netconvert", default="netconvert")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)

    nodes, ways = build_geometry()
    check_clearance(ways)
    write_plain(args.outdir, nodes, ways)
    write_connections(args.outdir, ways)
    env = dict(os.environ)
    env.setdefault("SUMO_HOME", "/usr/share/sumo")
    subprocess.run([args.netconvert] + NETCONVERT_OPTIONS, cwd=args.outdir, check=True, env=env)
    # Second pass: the junction turns drawn between the lane ends the first pass cut.
    write_connections(args.outdir, ways, junction_turn_shapes(args.outdir, nodes))
    subprocess.run([args.netconvert] + NETCONVERT_OPTIONS, cwd=args.outdir, check=True, env=env)
    # the demand places vessels under way at t = 0 by the built net's lane lengths
    write_demand(args.outdir, *read_net_lengths(args.outdir))
    river_m = sum(length(w[5]) for w in ways if w[0].startswith("river"))
    print("river axis %.0f m, harbour %.0f m, canal %.0f m"
          % (river_m, length(ways[3][5]), length(ways[4][5])), file=sys.stderr)


if __name__ == "__main__":
    main()
