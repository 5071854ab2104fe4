#!/usr/bin/python3
"""Checks on the demo waterway sumo_net/demo (run by CTest as demo_net_checks).

Usage: /usr/bin/python3 check_demo_net.py SUMO_NET_DEMO_DIR
Needs SUMO_HOME (sumolib) and netconvert on PATH. Exits non-zero and lists every failed check.
"""

import math
import os
import subprocess
import sys
import tempfile

SUMO_HOME = os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
sys.path.append(os.path.join(SUMO_HOME, "tools"))
import sumolib  # noqa: E402

ENDS = ["river_upstream_end", "river_downstream_end", "canal_end", "harbour"]
MIN_RIVER_AXIS_M = 15000.0
MIN_CANAL_AXIS_M = 3000.0
MAX_LANE_TURN_DEG = 30.0
HULL_WINDOW_M = 185.0  # the push convoy, the library's longest inland hull
MIN_TURN_RADIUS_M = 200.0
WIDTHS_M = {"river": (50.0, 60.0), "canal": (35.0, 45.0), "harbour": (35.0, 45.0)}
SPEEDS_MPS = {"river": (4.0, 6.0), "canal": (3.0, 4.0), "harbour": (2.0, 3.0)}

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
    return cond


def polyline_length(shape):
    return sum(math.dist(shape[i], shape[i + 1]) for i in range(len(shape) - 1))


def turn_deg(a, b, c):
    h1 = math.atan2(b[1] - a[1], b[0] - a[0])
    h2 = math.atan2(c[1] - b[1], c[0] - b[0])
    d = math.degrees(h2 - h1)
    return abs((d + 180.0) % 360.0 - 180.0)


# --- UTM on WGS84 (Krueger series, n^4), stdlib only; sumolib's own conversion needs pyproj. ---
_A, _F = 6378137.0, 1.0 / 298.257223563
_N = _F / (2.0 - _F)
_AA = _A / (1.0 + _N) * (1.0 + _N**2 / 4.0 + _N**4 / 64.0)
_ALPHA = (_N / 2 - 2 * _N**2 / 3 + 5 * _N**3 / 16 + 41 * _N**4 / 180,
          13 * _N**2 / 48 - 3 * _N**3 / 5 + 557 * _N**4 / 1440,
          61 * _N**3 / 240 - 103 * _N**4 / 140,
          49561 * _N**4 / 161280)
_BETA = (_N / 2 - 2 * _N**2 / 3 + 37 * _N**3 / 96 - _N**4 / 360,
         _N**2 / 48 + _N**3 / 15 - 437 * _N**4 / 1440,
         17 * _N**3 / 480 - 37 * _N**4 / 840,
         4397 * _N**4 / 161280)
_DELTA = (2 * _N - 2 * _N**2 / 3 - 2 * _N**3 + 116 * _N**4 / 45,
          7 * _N**2 / 3 - 8 * _N**3 / 5 - 227 * _N**4 / 45,
          56 * _N**3 / 15 - 136 * _N**4 / 35,
          4279 * _N**4 / 630)
_K0, _E0 = 0.9996, 500000.0


def utm_forward(lon, lat, zone):
    lam = math.radians(lon - (6 * zone - 183))
    phi = math.radians(lat)
    e = math.sqrt(_F * (2 - _F))
    t = math.sinh(math.atanh(math.sin(phi)) - e * math.atanh(e * math.sin(phi)))
    xi_p = math.atan2(t, math.cos(lam))
    eta_p = math.atanh(math.sin(lam) / math.sqrt(1 + t * t))
    xi, eta = xi_p, eta_p
    for j, a in enumerate(_ALPHA, 1):
        xi += a * math.sin(2 * j * xi_p) * math.cosh(2 * j * eta_p)
        eta += a * math.cos(2 * j * xi_p) * math.sinh(2 * j * eta_p)
    return _E0 + _K0 * _AA * eta, _K0 * _AA * xi


def utm_inverse(x, y, zone):
    xi = y / (_K0 * _AA)
    eta = (x - _E0) / (_K0 * _AA)
    xi_p, eta_p = xi, eta
    for j, b in enumerate(_BETA, 1):
        xi_p -= b * math.sin(2 * j * xi) * math.cosh(2 * j * eta)
        eta_p -= b * math.cos(2 * j * xi) * math.sinh(2 * j * eta)
    chi = math.asin(math.sin(xi_p) / math.cosh(eta_p))
    phi = chi + sum(d * math.sin(2 * j * chi) for j, d in enumerate(_DELTA, 1))
    lam = math.atan2(math.sinh(eta_p), math.cos(xi_p))
    return math.degrees(lam) + (6 * zone - 183), math.degrees(phi)


class GeoConverter:
    """Net x/y <-> lon/lat: sumolib (pyproj) when available, else the UTM series above."""

    def __init__(self, net):
        self.net = net
        proj = net._location.get("projParameter", "")
        fields = dict(f.lstrip("+").split("=", 1) for f in proj.split() if "=" in f)
        self.zone = int(fields.get("zone", "0"))
        self.south = "+south" in proj
        self.offset = net.getLocationOffset()
        try:
            import pyproj  # noqa: F401
            self.use_sumolib = True
        except ImportError:
            self.use_sumolib = False

    def xy2lonlat(self, x, y):
        if self.use_sumolib:
            return self.net.convertXY2LonLat(x, y)
        return utm_inverse(x - self.offset[0], y - self.offset[1] + (1e7 if self.south else 0.0), self.zone)

    def lonlat2xy(self, lon, lat):
        if self.use_sumolib:
            return self.net.convertLonLat2XY(lon, lat)
        x, y = utm_forward(lon, lat, self.zone)
        return x + self.offset[0], y + self.offset[1] - (1e7 if self.south else 0.0)


def clipped(shape, length_m, at_end):
    """The last (at_end) or first length_m of a polyline."""
    pts = list(reversed(shape)) if at_end else list(shape)
    out, run = [pts[0]], 0.0
    for a, b in zip(pts, pts[1:]):
        out.append(b)
        run += math.dist(a, b)
        if run >= length_m:
            break
    return list(reversed(out)) if at_end else out


def least_radius_over_m(line, window_m, step_m=5.0):
    """window / heading change over window, least over the polyline (sampled every step_m)."""
    cum = [0.0]
    for a, b in zip(line, line[1:]):
        cum.append(cum[-1] + math.dist(a, b))

    def heading(s):
        i = max(0, min(len(line) - 2, next((k for k in range(len(cum) - 1) if cum[k + 1] > s), len(cum) - 2)))
        while i < len(line) - 2 and math.dist(line[i], line[i + 1]) < 1e-6:
            i += 1
        return math.atan2(line[i + 1][0] - line[i][0], line[i + 1][1] - line[i][1])

    least, s = float("inf"), 0.0
    while s + window_m <= cum[-1]:
        d = abs((heading(s + window_m) - heading(s) + math.pi) % (2 * math.pi) - math.pi)
        least = min(least, window_m / max(d, 1e-9))
        s += step_m
    return least


def waterway_class(edge_id):
    return edge_id.split("_")[0]


def check_net(net, demo_dir):
    edges = net.getEdges(withInternal=False)
    check(len(edges) >= 10, "expected at least 10 edges, got %d" % len(edges))
    ids = {e.getID() for e in edges}

    # every edge allows ship only on one lane, has its opposite, sane width and speed
    for e in edges:
        eid = e.getID()
        check(e.allows("ship"), "%s does not allow ship" % eid)
        check(e.getLaneNumber() == 1, "%s has %d lanes, want 1" % (eid, e.getLaneNumber()))
        opposite = [o for o in e.getToNode().getOutgoing() if o.getToNode() == e.getFromNode()]
        check(opposite, "%s has no opposite edge (two-way traffic)" % eid)
        cls = waterway_class(eid)
        if check(cls in WIDTHS_M, "%s: unknown waterway class %s" % (eid, cls)):
            lo, hi = WIDTHS_M[cls]
            w = e.getLane(0).getWidth()
            check(lo <= w <= hi, "%s: lane width %.1f not in [%g, %g]" % (eid, w, lo, hi))
            lo, hi = SPEEDS_MPS[cls]
            check(lo <= e.getSpeed() <= hi, "%s: speed %.2f not in [%g, %g]" % (eid, e.getSpeed(), lo, hi))

    # axis lengths (edge geometry from node to node, both river directions separately)
    for direction in ("down", "up"):
        river = [e for e in edges if e.getID().startswith("river_") and e.getID().endswith("_" + direction)]
        axis = sum(polyline_length(e.getRawShape()) for e in river)
        check(axis >= MIN_RIVER_AXIS_M, "river %s axis %.0f m < %.0f m" % (direction, axis, MIN_RIVER_AXIS_M))
    canal = sum(polyline_length(e.getRawShape()) for e in edges if e.getID().startswith("canal_")) / 2.0
    check(canal >= MIN_CANAL_AXIS_M, "canal axis %.0f m < %.0f m" % (canal, MIN_CANAL_AXIS_M))
    check(any(e.getID().startswith("harbour_") for e in edges), "no harbour edges")

    # geo-referenced: UTM projection, nodes where the plain XML puts them (lon/lat), round trip
    loc = net.getLocationOffset()
    check(loc != [0.0, 0.0], "netOffset is zero")
    proj = net._location.get("projParameter", "")
    if check("+proj=utm" in proj, "projParameter is not UTM: %r" % proj):
        geo = GeoConverter(net)
        plain = {n.id: (float(n.x), float(n.y)) for n in sumolib.xml.parse(os.path.join(demo_dir, "demo.nod.xml"), "node")}
        for nid in ENDS + ["harbour_junction", "canal_junction"]:
            if not check(net.hasNode(nid), "node %s missing" % nid):
                continue
            x, y = net.getNode(nid).getCoord()[:2]
            lon, lat = geo.xy2lonlat(x, y)
            check(45.0 < lat < 56.0 and 0.0 < lon < 15.0, "%s at implausible lon/lat %f,%f" % (nid, lon, lat))
            if nid in plain:
                px, py = geo.lonlat2xy(*plain[nid])
                check(math.hypot(px - x, py - y) < 0.1, "%s: lon/lat of demo.nod.xml maps %.2f m away from the net"
                      % (nid, math.hypot(px - x, py - y)))
            x2, y2 = geo.lonlat2xy(lon, lat)
            check(math.hypot(x2 - x, y2 - y) < 0.01, "%s: lon/lat round trip off by %.3f m" % (nid, math.hypot(x2 - x, y2 - y)))

    # smooth lane shapes (normal and internal lanes)
    for e in net.getEdges(withInternal=True):
        for lane in e.getLanes():
            s = lane.getShape()
            for i in range(len(s) - 2):
                t = turn_deg(s[i], s[i + 1], s[i + 2])
                if not check(t <= MAX_LANE_TURN_DEG, "%s: turn of %.1f deg at point %d" % (lane.getID(), t, i + 1)):
                    break

    # every turn through a junction (lane end, junction lane, next lane start) sailable by the
    # longest hull of the library: over one push-convoy length the heading turns no more than
    # a circle of MIN_TURN_RADIUS_M allows (the push convoy turns at about 140 m)
    for n in net.getNodes():
        for c in n.getConnections():
            if not c.getViaLaneID():
                continue
            via = net.getLane(c.getViaLaneID()).getShape()
            line = clipped(c.getFromLane().getShape(), 400.0, at_end=True) + via + \
                clipped(c.getToLane().getShape(), 400.0, at_end=False)
            r = least_radius_over_m(line, HULL_WINDOW_M)
            check(r >= MIN_TURN_RADIUS_M, "%s -> %s: turns at a radius of %.0f m over %.0f m (< %.0f m)"
                  % (c.getFromLane().getID(), c.getToLane().getID(), r, HULL_WINDOW_M, MIN_TURN_RADIUS_M))

    # junctions: unregulated everywhere (internal junction points excepted)
    for n in net.getNodes():
        check(n.getType() == "unregulated", "junction %s has type %s" % (n.getID(), n.getType()))

    # routes between all ends, both ways
    for a in ENDS:
        for b in ENDS:
            if a == b or not (net.hasNode(a) and net.hasNode(b)):
                continue
            starts = net.getNode(a).getOutgoing()
            goals = net.getNode(b).getIncoming()
            ok = any(net.getShortestPath(s, g, vClass="ship")[0] for s in starts for g in goals)
            check(ok, "no ship route from %s to %s" % (a, b))
    return ids


def check_demand(demo_dir, net):
    vtypes = {v.id: v for v in sumolib.xml.parse(os.path.join(demo_dir, "demo.rou.xml"), "vType")}
    for name in ("inland_motor_cargo", "push_convoy", "passenger_rhine", "tug", "recreational"):
        if check(name in vtypes, "vType %s missing" % name):
            v = vtypes[name]
            check(v.vClass == "ship", "vType %s is not vClass ship" % name)
            params = {p.key: p.value for p in (v.param or [])}
            check(params.get("vw.type") == name, "vType %s lacks param vw.type=%s" % (name, name))
    # every route is a connected sequence of edges in the net
    routes = [r.edges for r in sumolib.xml.parse(os.path.join(demo_dir, "demo.rou.xml"), "route")]
    check(routes, "no routes in demo.rou.xml")
    for edges in routes:
        ids = edges.split()
        if not all(check(net.hasEdge(i), "route edge %s not in net" % i) for i in ids):
            continue
        for a, b in zip(ids, ids[1:]):
            check(net.getEdge(b) in net.getEdge(a).getOutgoing(), "route: %s does not connect to %s" % (a, b))


def check_up_to_date(demo_dir, net):
    """Regenerate into a temp dir: plain XML and demand identical, net edges of the same length."""
    with tempfile.TemporaryDirectory() as tmp:
        r = subprocess.run(["/usr/bin/python3", os.path.join(demo_dir, "generate.py"), "--outdir", tmp],
                           capture_output=True, text=True)
        if not check(r.returncode == 0, "generate.py failed: %s" % r.stderr[-2000:]):
            return
        for name in ("demo.nod.xml", "demo.edg.xml", "demo.con.xml", "demo.rou.xml", "demo.sumocfg"):
            with open(os.path.join(tmp, name)) as f1, open(os.path.join(demo_dir, name)) as f2:
                check(f1.read() == f2.read(), "%s is not what generate.py writes: regenerate" % name)
        fresh = sumolib.net.readNet(os.path.join(tmp, "demo.net.xml"), withInternal=True)
        old = {e.getID(): e for e in net.getEdges(withInternal=True)}
        new = {e.getID(): e for e in fresh.getEdges(withInternal=True)}
        check(set(old) == set(new), "demo.net.xml edges differ from a fresh build: %s"
              % sorted(set(old) ^ set(new)))
        for eid in set(old) & set(new):
            lo, ln = old[eid].getLength(), new[eid].getLength()
            check(abs(lo - ln) < 0.05, "%s: length %.2f in demo.net.xml, %.2f freshly built" % (eid, lo, ln))


def main():
    demo_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "sumo_net", "demo")
    net = sumolib.net.readNet(os.path.join(demo_dir, "demo.net.xml"), withInternal=True)
    check_net(net, demo_dir)
    check_demand(demo_dir, net)
    check_up_to_date(demo_dir, net)
    if failures:
        print("%d check(s) failed:" % len(failures))
        for f in failures:
            print("  " + f)
        return 1
    print("demo net checks passed: %d edges" % len(net.getEdges(withInternal=False)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
