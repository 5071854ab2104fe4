#!/usr/bin/python3
"""End-to-end: the faults of docs/traci.md ("Faults") against a real `vwsim run --traci-port P`,
real SUMO, SUMO's own Python traci client and raw sockets:
  lost     a client killed (SIGKILL) mid-run: the run completes, summary.json counts the lost
           client, the vessel it held returns to its pilot when its lease runs out;
  garbage  random bytes, length prefixes 2 and 2 GB, half a message, a silent connection that
           closes: each refused (closed, counted); a proper client after them steps the run to
           its end, and a client beyond the places gets a TraCI error;
  no_client nobody connects: a clear error after --traci-wait, exit non-zero, SUMO stopped;
  kill9    vwsim killed with SIGKILL while waiting: its SUMO child does not outlive it.
usage: traci_faults.py VWSIM OUT_DIR [CASE...]
       traci_faults.py --client PORT  (the client the 'lost' case kills)
"""
import json
import os
import random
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


def run_client(port):
    """Takes the helm of one vessel with a 5 s lease, says so, then steps until it is killed."""
    import traci
    traci.init(port)
    traci.setOrder(2)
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


def start_vwsim(vwsim, out_dir, port, duration, *extra):
    shutil.rmtree(out_dir, ignore_errors=True)
    return subprocess.Popen([vwsim, "run", "--traci-port", str(port), "--traci-clients", "1",
                             "--duration", str(duration), "--out", out_dir, "--quiet", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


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
    check("went away without close()" in err, f"lost: no word of the lost client: {err}")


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
    check(err.count("connection refused") == len(faults) + 1,
          f"garbage: stderr does not name every refusal: {err}")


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


if sys.argv[1] == "--client":
    run_client(int(sys.argv[2]))
    sys.exit(0)

vwsim, out_dir, *cases = sys.argv[1:]
cases = cases or ["lost", "garbage", "no_client", "kill9"]
for case in cases:
    {"lost": lost_client, "garbage": garbage, "no_client": no_client, "kill9": kill9}[case](
        vwsim, os.path.join(out_dir, case))
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
