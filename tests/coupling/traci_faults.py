#!/usr/bin/python3
"""End-to-end: the faults of docs/traci.md ("Faults") against a real `vwsim run --traci-port P`,
real SUMO, SUMO's own Python traci client and raw sockets:
  lost     a client killed (SIGKILL) mid-run: the run completes, summary.json counts the lost
           client, the vessel it held returns to its pilot when its lease runs out;
  garbage  random bytes, length prefixes 2 and 2 GB, half a message, a silent connection that
           closes: each refused (closed, counted); a proper client after them steps the run to
           its end, and a client beyond the places gets a TraCI error;
  no_client nobody connects: a clear error after --traci-wait, exit non-zero, SUMO stopped;
  kill9    vwsim killed with SIGKILL while waiting: its SUMO child does not outlive it;
  stopped  of two Python clients, one is stopped with SIGSTOP mid-run: it is dropped after the
           client timeout, its vessel returns to its pilot, the other client steps to the end;
  silent   a raw client sends getVersion, then nothing: dropped after the client timeout
           (before the first step), the Python client beside it steps the run to its end;
  unread   a raw client that steps but reads none of its answers (a small receive buffer):
           dropped, the Python client beside it steps to the end;
  paced    a client waiting for its answers longer than the client timeout (a run paced by
           --real-time): not dropped;
  malformed standard calls of every kind pass; then well-framed messages with malformed commands
           from the Python client's socket: each answered with a TraCI error (SUMO sees none),
           and the client steps the run to its end.
usage: traci_faults.py VWSIM OUT_DIR [CASE...]
       traci_faults.py --client PORT ORDER  (a client that takes a vessel, then steps forever)
       traci_faults.py --stepper PORT ORDER  (a client that steps until the run ends)
"""
import json
import os
import random
import re
import select
import shutil
import signal
import socket
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from check_list import check, failures  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_client(port, order=2):
    """Takes the helm of one vessel with a 5 s lease, says so, then steps until it is killed."""
    import traci
    traci.init(port)
    traci.setOrder(order)
    for _ in range(3):
        traci.simulationStep()
    vid = sorted(traci.vehicle.getIDList())[0]
    traci.vehicle.setParameter(vid, "vw.control", "external")
    traci.vehicle.setParameter(vid, "vw.timeout_s", "5")
    traci.vehicle.setParameter(vid, "vw.rudder_deg", "10")
    traci.simulationStep()
    print("took", vid, flush=True)  # traci prints its connection retries on stdout too
    while True:
        traci.simulationStep()
        time.sleep(0.005)  # slow enough to be killed mid-run


def run_stepper(port, order):
    """Steps until the run ends; prints how many steps it made."""
    import traci
    traci.init(port)
    traci.setOrder(order)
    steps = 0
    try:
        while True:
            traci.simulationStep()
            steps += 1
    except traci.FatalTraCIError:
        pass  # vwsim finished the run and SUMO closed
    print("steps", steps, flush=True)


def start_vwsim(vwsim, out_dir, port, duration, *extra, clients=1):
    shutil.rmtree(out_dir, ignore_errors=True)
    return subprocess.Popen([vwsim, "run", "--traci-port", str(port), "--traci-clients",
                             str(clients), "--duration", str(duration), "--out", out_dir,
                             "--quiet", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def start_helper(role, port, order):
    return subprocess.Popen([sys.executable, os.path.abspath(__file__), role, str(port),
                             str(order)], stdout=subprocess.PIPE, text=True)


def stepper_steps(stepper, what):
    try:
        out, _ = stepper.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        stepper.kill()
        out, _ = stepper.communicate()
        check(False, f"{what}: the well-behaved client hung")
    words = out.split()
    return int(words[words.index("steps") + 1]) if "steps" in words else -1


def summary_of(out_dir):
    return json.load(open(os.path.join(out_dir, "summary.json")))


def finish(sim, what, timeout=300):
    try:
        out, err = sim.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        sim.kill()
        out, err = sim.communicate()
        check(False, f"{what}: vwsim hung")
    return out, err


def sumo_children(pid):
    """SUMO processes whose parent is `pid`."""
    found = subprocess.run(["pgrep", "-P", str(pid), "sumo"], capture_output=True, text=True)
    return [int(p) for p in found.stdout.split()]


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def wait_for(condition, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


def lost_client(vwsim, out_dir):
    port = free_port()
    duration = 120
    sim = start_vwsim(vwsim, out_dir, port, duration)
    client = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--client", str(port)],
                              stdout=subprocess.PIPE, text=True)
    vid = ""
    for line in client.stdout:
        if line.startswith("took "):
            vid = line.split()[1]
            break
    check(vid != "", "lost: the client did not take a vessel over")
    time.sleep(0.3)
    client.send_signal(signal.SIGKILL)
    client.wait()
    out, err = finish(sim, "lost")
    check(sim.returncode == 0, f"lost: vwsim exit {sim.returncode}: {err}")
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    t = summary["traci"]
    print(f"lost: vessel {vid}, summary traci {t}, sim_time_s {summary['sim_time_s']}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"lost: run stopped at {summary['sim_time_s']} s, complete {summary['complete']}")
    check(t["clients_lost"] == 1, f"lost: clients_lost {t['clients_lost']}, not 1")
    check(t["connections_refused"] == 0, f"lost: connections_refused {t['connections_refused']}")
    check(t["take_overs"] == 1 and t["timeouts"] == 1,
          f"lost: the vessel did not return to its pilot after its lease: {t}")
    check(re.search(r"client \d+ \(127\.0\.0\.1:\d+\) went away without close\(\)", err),
          f"lost: no word of the lost client, named by number and address: {err}")


def expect_closed(sock, what):
    """The proxy closes the connection (EOF or reset) soon."""
    sock.settimeout(10)
    try:
        while sock.recv(4096):
            pass
    except ConnectionResetError:
        pass
    except socket.timeout:
        check(False, f"garbage: connection not closed after {what}")
    sock.close()


def garbage(vwsim, out_dir):
    port = free_port()
    duration = 60
    sim = start_vwsim(vwsim, out_dir, port, duration)
    import traci

    def raw():
        for _ in range(100):
            try:
                return socket.create_connection(("127.0.0.1", port))
            except OSError:
                time.sleep(0.1)
        sys.exit("garbage: cannot connect to vwsim's TraCI port")

    rng = random.Random(14)
    get_version = struct.pack(">IBB", 6, 2, 0x00)
    faults = {
        "random bytes": bytes(rng.randrange(256) for _ in range(64)),
        "length prefix 2": struct.pack(">I", 2) + b"\x00\x00",
        "length prefix 2 GB": struct.pack(">I", 2 ** 31) + b"\x02\x00",
        "half a message": get_version[:5],
        "a silent connection": b"",
    }
    for what, data in faults.items():
        s = raw()
        s.sendall(data)
        if what in ("half a message", "a silent connection", "random bytes"):
            s.shutdown(socket.SHUT_WR)  # it closes (random bytes may look like a long message)
        expect_closed(s, what)
    # A proper client after them takes the place and steps the run to its end.
    traci.init(port)
    traci.setOrder(2)
    # One beyond the places gets a TraCI error, and its connection is closed.
    extra = raw()
    extra.sendall(get_version)
    extra.settimeout(10)
    reply = extra.recv(4096)
    check(len(reply) >= 7 and reply[5] == 0x00 and reply[6] == 0xFF,
          f"garbage: a client beyond the places got {reply!r}, not a TraCI error")
    check(b"all have connected" in reply, f"garbage: the error does not say why: {reply!r}")
    expect_closed(extra, "a client beyond the places")
    steps = 0
    while steps < duration + 5:
        try:
            traci.simulationStep()
        except traci.FatalTraCIError:
            break  # vwsim finished the run and SUMO closed
        steps += 1
    try:
        traci.close()
    except Exception:
        pass
    out, err = finish(sim, "garbage")
    check(sim.returncode == 0, f"garbage: vwsim exit {sim.returncode}: {err}")
    summary = json.load(open(os.path.join(out_dir, "summary.json")))
    t = summary["traci"]
    print(f"garbage: client stepped {steps} times, summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"garbage: run stopped at {summary['sim_time_s']} s")
    check(steps >= duration - 2, f"garbage: the proper client stepped only {steps} times")
    check(t["connections_refused"] == len(faults) + 1,
          f"garbage: connections_refused {t['connections_refused']}, not {len(faults) + 1}")
    check(t["clients_lost"] == 0, f"garbage: clients_lost {t['clients_lost']}")
    refusals = re.findall(r"connection refused, client (\d+) \(127\.0\.0\.1:\d+\)", err)
    check(len(refusals) == len(faults) + 1 and len(set(refusals)) == len(refusals),
          f"garbage: stderr does not name every refusal by its own client: {err}")


def no_client(vwsim, out_dir):
    port = free_port()
    seed = 914141  # names this run's SUMO in `pgrep -f`
    sim = start_vwsim(vwsim, out_dir, port, 60, "--traci-wait", "3", "--seed", str(seed))
    children = []
    wait_for(lambda: children.extend(sumo_children(sim.pid)) or children, 10)
    check(children, "no_client: no SUMO child seen while vwsim waited")
    out, err = finish(sim, "no_client", timeout=60)
    print(f"no_client: vwsim exit {sim.returncode}: {err.strip()}")
    check(sim.returncode != 0, "no_client: vwsim exit 0 without a client")
    check("0 of 1 TraCI client(s) connected" in err and "within 3 s" in err and "--traci-wait" in err,
          f"no_client: unclear error: {err}")
    check(all(not alive(p) for p in children), f"no_client: SUMO {children} still running")
    left = subprocess.run(["pgrep", "-f", f"sumo.*--seed {seed}"], capture_output=True, text=True)
    check(left.stdout.strip() == "", f"no_client: orphan SUMO left: {left.stdout}")


def kill9(vwsim, out_dir):
    port = free_port()
    seed = 914142
    sim = start_vwsim(vwsim, out_dir, port, 60, "--traci-wait", "600", "--seed", str(seed))
    children = []
    wait_for(lambda: children.extend(sumo_children(sim.pid)) or children, 10)
    check(children, "kill9: no SUMO child seen while vwsim waited")
    sim.send_signal(signal.SIGKILL)
    sim.communicate()
    gone = wait_for(lambda: all(not alive(p) for p in children), 10)
    check(gone, f"kill9: SUMO {children} outlived vwsim's kill -9")
    left = subprocess.run(["pgrep", "-f", f"sumo.*--seed {seed}"], capture_output=True, text=True)
    check(left.stdout.strip() == "", f"kill9: orphan SUMO left: {left.stdout}")
    print(f"kill9: SUMO {children} ended with vwsim")


TIMEOUT_S = 2  # the client timeout of these cases: short in wall time, far above a step's work


def stopped_client(vwsim, out_dir):
    port = free_port()
    # Long enough that the run is still going when the client is stopped: the two clients step
    # a 60 s run within about 0.4 s on an idle machine, so it could end before the SIGSTOP.
    duration = 300
    sim = start_vwsim(vwsim, out_dir, port, duration, "--traci-timeout", str(TIMEOUT_S),
                      clients=2)
    bad = start_helper("--client", port, 2)
    good = start_helper("--stepper", port, 3)
    vid = ""
    for line in bad.stdout:
        if line.startswith("took "):
            vid = line.split()[1]
            break
    check(vid != "", "stopped: the client did not take a vessel over")
    time.sleep(0.1)
    bad.send_signal(signal.SIGSTOP)
    steps = stepper_steps(good, "stopped")
    out, err = finish(sim, "stopped")
    bad.send_signal(signal.SIGKILL)
    bad.wait()
    check(sim.returncode == 0, f"stopped: vwsim exit {sim.returncode}: {err}")
    summary = summary_of(out_dir)
    t = summary["traci"]
    print(f"stopped: vessel {vid}, the other client stepped {steps} times, summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"stopped: run stopped at {summary['sim_time_s']} s, complete {summary['complete']}")
    check(steps >= duration - 2, f"stopped: the well-behaved client stepped only {steps} times")
    check(t["clients_timed_out"] == 1 and t["clients_lost"] == 0,
          f"stopped: not counted as timed out: {t}")
    check(t["take_overs"] == 1 and t["timeouts"] == 1,
          f"stopped: the vessel did not return to its pilot after its lease: {t}")
    check(f"sent nothing for {TIMEOUT_S} s while the run waited for it" in err,
          f"stopped: no word of the dropped client: {err}")


def raw_connection(port):
    for _ in range(100):
        try:
            return socket.create_connection(("127.0.0.1", port))
        except OSError:
            time.sleep(0.1)
    sys.exit("cannot connect to vwsim's TraCI port")


def silent_after_get_version(vwsim, out_dir):
    port = free_port()
    duration = 30
    sim = start_vwsim(vwsim, out_dir, port, duration, "--traci-timeout", str(TIMEOUT_S),
                      clients=2)
    silent = raw_connection(port)
    silent.sendall(struct.pack(">IBB", 6, 2, 0x00))  # getVersion, then nothing more
    good = start_helper("--stepper", port, 3)
    silent.settimeout(30)
    reply = silent.recv(4096)  # SUMO answers once every client has connected
    check(len(reply) > 6 and reply[5] == 0x00 and reply[6] == 0x00,
          f"silent: getVersion not answered: {reply!r}")
    expect_closed(silent, "silence after getVersion")
    steps = stepper_steps(good, "silent")
    out, err = finish(sim, "silent")
    check(sim.returncode == 0, f"silent: vwsim exit {sim.returncode}: {err}")
    summary = summary_of(out_dir)
    t = summary["traci"]
    print(f"silent: the other client stepped {steps} times, summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"silent: run stopped at {summary['sim_time_s']} s")
    check(steps >= duration - 2, f"silent: the well-behaved client stepped only {steps} times")
    check(t["clients_timed_out"] == 1, f"silent: not counted as timed out: {t}")


def unread_answers(vwsim, out_dir):
    port = free_port()
    duration = 30
    # Paced (4 simulated s per wall s), so the run lasts longer than the client timeout.
    sim = start_vwsim(vwsim, out_dir, port, duration, "--traci-timeout", str(TIMEOUT_S),
                      "--real-time", "4", clients=2)
    greedy = socket.socket()
    greedy.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    for _ in range(100):
        try:
            greedy.connect(("127.0.0.1", port))
            break
        except OSError:
            time.sleep(0.1)
    good = start_helper("--stepper", port, 3)
    # setOrder(2), then step after step without reading an answer (each message on its own,
    # as TraCI wants); each step also asks for every vehicle id, so the answers pile up.
    greedy.sendall(struct.pack(">IBBi", 10, 6, 0x03, 2))
    get_ids = struct.pack(">IBBBi", 11, 7, 0xa4, 0x00, 0)  # vehicle.getIDList
    step = struct.pack(">IBBd", 14, 10, 0x02, 0.0)
    flood = (get_ids * 200 + step) * 100
    greedy.setblocking(False)
    sent = 0
    end = time.monotonic() + 60
    dropped = False
    while time.monotonic() < end and sent < len(flood) and sim.poll() is None:
        select.select([], [greedy], [], 0.1)
        try:
            sent += greedy.send(flood[sent:sent + 65536])
        except BlockingIOError:
            pass
        except (BrokenPipeError, ConnectionResetError):
            dropped = True
            break
    sent_steps = sent // len(get_ids * 200 + step)
    steps = stepper_steps(good, "unread")
    out, err = finish(sim, "unread")
    greedy.close()
    check(sim.returncode == 0, f"unread: vwsim exit {sim.returncode}: {err}")
    summary = summary_of(out_dir)
    t = summary["traci"]
    print(f"unread: the greedy client sent {sent_steps} steps, the other client stepped {steps} "
          f"times, summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"unread: run stopped at {summary['sim_time_s']} s")
    check(steps >= duration - 2, f"unread: the well-behaved client stepped only {steps} times")
    check(t["clients_timed_out"] == 1, f"unread: not counted as timed out: {t}")
    check("stopped reading its answers" in err, f"unread: no word of the dropped client: {err}")


def paced(vwsim, out_dir):
    """A client that waits longer for its answer than the client timeout (the run is paced to
    2 s per step, the timeout is 1 s) is not dropped: the run waits for vwsim, not for it."""
    port = free_port()
    duration = 3
    sim = start_vwsim(vwsim, out_dir, port, duration, "--traci-timeout", "1", "--real-time",
                      "0.5")
    good = start_helper("--stepper", port, 2)
    steps = stepper_steps(good, "paced")
    out, err = finish(sim, "paced")
    check(sim.returncode == 0, f"paced: vwsim exit {sim.returncode}: {err}")
    summary = summary_of(out_dir)
    t = summary["traci"]
    print(f"paced: the client stepped {steps} times in {summary['wall_time_s']:.1f} s, "
          f"summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"paced: run stopped at {summary['sim_time_s']} s")
    check(steps >= duration - 1, f"paced: the client stepped only {steps} times")
    check(t["clients_timed_out"] == 0, f"paced: a waiting client was dropped: {t}")


def malformed_commands(vwsim, out_dir):
    port = free_port()
    duration = 30
    sim = start_vwsim(vwsim, out_dir, port, duration, "--traci-timeout", str(TIMEOUT_S))
    import traci
    traci.init(port)
    traci.setOrder(2)
    traci.simulationStep()
    # First, calls of the standard client across the domains and command kinds (gets with and
    # without parameters, setters, subscriptions with parameters, context subscriptions and
    # their filters): none may be taken for malformed (SUMO answers its own errors, if any).
    tc = traci.constants
    v = sorted(traci.vehicle.getIDList())[0]
    edge, lane = traci.vehicle.getRoadID(v), traci.vehicle.getLaneID(v)
    standard = [
        lambda: traci.getVersion(),
        lambda: traci.simulation.getDistance2D(0, 0, 100, 100),
        lambda: traci.simulation.getDistanceRoad(edge, 1.0, edge, 5.0),
        lambda: traci.simulation.convert2D(edge, 1.0),
        lambda: traci.simulation.convertGeo(0, 0),
        lambda: traci.simulation.findRoute(edge, traci.vehicle.getRoute(v)[-1]),
        lambda: traci.vehicle.getParameter(v, "vw.rot_degps"),
        lambda: traci.vehicle.getLeader(v, 100),
        lambda: traci.vehicle.getDrivingDistance2D(v, 0, 0),
        lambda: traci.vehicle.getDrivingDistance(v, edge, 10),
        lambda: traci.vehicle.getNeighbors(v, 0),
        lambda: traci.vehicle.getFollowSpeed(v, 3, 10, 3, 1),
        lambda: traci.vehicle.couldChangeLane(v, 1),
        lambda: traci.vehicle.getAdaptedTraveltime(v, 0, edge),
        lambda: traci.vehicle.setColor(v, (255, 0, 0)),
        lambda: traci.vehicle.setParameter(v, "my.key", "x"),
        lambda: traci.vehicle.updateBestLanes(v),
        lambda: traci.vehicle.subscribe(v, [tc.VAR_SPEED, tc.VAR_POSITION]),
        lambda: traci.vehicle.subscribe(v, [tc.VAR_LEADER], parameters={tc.VAR_LEADER: ("d", 50.0)}),
        lambda: traci.vehicle.subscribeParameterWithKey(v, "vw.rot_degps"),
        lambda: traci.vehicle.subscribeContext(v, tc.CMD_GET_VEHICLE_VARIABLE, 500, [tc.VAR_SPEED]),
        lambda: traci.vehicle.addSubscriptionFilterLanes([0, -1]),
        lambda: traci.vehicle.add("extra1", traci.vehicle.getRouteID(v),
                                  typeID=traci.vehicle.getTypeID(v)),
        lambda: traci.edge.getEffort(edge, 0),
        lambda: traci.lane.getLinks(lane),
        lambda: traci.polygon.add("p1", [(0, 0), (10, 0), (10, 10)], (0, 255, 0, 255)),
        lambda: traci.poi.add("poi1", 1, 2, (1, 2, 3, 4)),
        lambda: traci.route.add("r_extra", traci.vehicle.getRoute(v)),
        lambda: traci.vehicletype.copy(traci.vehicle.getTypeID(v), "copied"),
        lambda: traci.vehicle.slowDown(v, 2, 3),
    ]
    for k, call in enumerate(standard):
        try:
            call()
        except traci.TraCIException as e:
            check("malformed" not in str(e), f"malformed: standard call {k} refused: {e}")
    sock = traci.getConnection()._socket

    def command(cid, content=b""):
        return bytes([len(content) + 2, cid]) + content

    def s(text):
        return struct.pack(">I", len(text)) + text.encode()

    faults = {
        "unknown command id": command(0x60),
        "simulationStep with 4 bytes": command(0x02, struct.pack(">i", 0)),
        "a string length beyond the message": command(0xa4, b"\x00" + struct.pack(">I", 1000)),
        "a string length beyond the command": command(0xa4, b"\x00" + struct.pack(">I", 10)) +
        command(0xab, b"\x66" + s("")),
        "simulationStep beside another command": command(0xab, b"\x66" + s("")) +
        command(0x02, bytes(8)),
        "bytes after what SUMO reads": command(0xa4, b"\x00" + s("") + b"\x09" + bytes(4)),
        "getParameter without its key": command(0xa4, b"\x7e" + s("x")),
        "getParameter with an integer key": command(0xa4, b"\x7e" + s("x") + b"\x09" + bytes(4)),
        "a truncated compound": command(0xc4, b"\x7e" + s("x") + b"\x0f" + struct.pack(">i", 2) +
                                        b"\x0c" + s("vw.control")),
        "a truncated subscription": command(0xd4, struct.pack(">dd", 0, 1e9) + s("x")),
    }
    answered = 0
    sock.settimeout(10)
    for what, commands in faults.items():
        sock.sendall(struct.pack(">I", 4 + len(commands)) + commands)
        head = sock.recv(4)
        length = struct.unpack(">I", head)[0]
        body = b""
        while len(body) < length - 4:
            body += sock.recv(length - 4 - len(body))
        ok = body[2] == 0xFF and b"malformed" in body
        check(ok, f"malformed: {what}: not a TraCI error: {body!r}")
        answered += ok
    # The client and SUMO go on: the Python client steps the run to its end.
    steps = 1
    while steps < duration + 5:
        try:
            traci.simulationStep()
        except traci.FatalTraCIError:
            break
        steps += 1
    try:
        traci.close()
    except Exception:
        pass
    out, err = finish(sim, "malformed")
    check(sim.returncode == 0, f"malformed: vwsim exit {sim.returncode}: {err}")
    summary = summary_of(out_dir)
    t = summary["traci"]
    print(f"malformed: {answered} of {len(faults)} answered with a TraCI error, client stepped "
          f"{steps} times, summary traci {t}")
    check(summary["complete"] and summary["sim_time_s"] == duration,
          f"malformed: run stopped at {summary['sim_time_s']} s")
    check(steps >= duration - 2, f"malformed: the client stepped only {steps} times")
    check(t["commands_refused"] == len(faults),
          f"malformed: commands_refused {t['commands_refused']}, not {len(faults)}")
    check(t["clients_lost"] == 0 and t["clients_timed_out"] == 0 and
          t["connections_refused"] == 0, f"malformed: the client was dropped: {t}")


if sys.argv[1] == "--client":
    run_client(int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 2)
    sys.exit(0)
if sys.argv[1] == "--stepper":
    run_stepper(int(sys.argv[2]), int(sys.argv[3]))
    sys.exit(0)

CASES = {"lost": lost_client, "garbage": garbage, "no_client": no_client, "kill9": kill9,
         "stopped": stopped_client, "silent": silent_after_get_version, "unread": unread_answers,
         "paced": paced, "malformed": malformed_commands}
vwsim, out_dir, *cases = sys.argv[1:]
for case in cases or list(CASES):
    CASES[case](vwsim, os.path.join(out_dir, case))
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
