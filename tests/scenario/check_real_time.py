#!/usr/bin/python3
"""Real-time mode: `vwsim run --real-time` paces 20 simulated seconds to 20 wall seconds, every
step within 50 ms of the wall clock (the lag summary.json reports), and stamps outputs with the
UTC of the wall clock (the NMEA log's time stamps and RMC times of the shipped own-ship sensor
scenario fall within the run's wall-clock interval); --real-time 4 runs 8 simulated seconds in
2 wall seconds. While the factor-1 run goes, the kernel's view of the process (/proc: scheduling
policy of its threads, locked memory) must match what summary.json real_time.host says it got
(SCHED_FIFO and mlockall as root; a note saying why not otherwise).
usage: check_real_time.py VWSIM OUT_DIR SOURCE_DIR
"""
import datetime
import json
import os
import shutil
import subprocess
import sys
import time

vwsim, out, source = sys.argv[1:4]
sensors = os.path.join(source, "scenarios", "sensors_own_ship.json")
shutil.rmtree(out, ignore_errors=True)
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def kernel_view(pid):
    """Scheduling policies of the process's threads (1 = SCHED_FIFO) and its locked memory."""
    policies = set()
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            stat = open(f"/proc/{pid}/task/{tid}/stat").read()
            policies.add(int(stat.rsplit(")", 1)[1].split()[38]))  # field 41: policy
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmLck:"):
                return policies, int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError):
        pass
    return policies, -1


for factor, duration in (("1", 20), ("4", 8)):
    d = os.path.join(out, "factor_" + factor)
    scenario = [sensors] if factor == "1" and os.path.exists(sensors) else []
    utc_before = time.time()
    t0 = time.monotonic()
    p = subprocess.Popen([vwsim, "run", *scenario, "--real-time", factor, "--duration", str(duration), "--out", d,
                          "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(min(duration, 8) / float(factor))  # SUMO has started, the paced loop runs
    policies, locked_kib = kernel_view(p.pid)
    stdout, stderr = p.communicate()
    r = subprocess.CompletedProcess(p.args, p.returncode, stdout, stderr)
    wall = time.monotonic() - t0
    utc_after = time.time()
    if r.returncode != 0:
        sys.exit(f"real-time run failed: {r.stderr}")
    s = json.load(open(os.path.join(d, "summary.json")))
    rt = s.get("real_time", {})
    # Pacing starts at the first step (t = 1 s): SUMO's start-up is not lag.
    expected = (duration - 1.0) / float(factor)
    check(rt.get("factor") == float(factor), f"factor {rt}")
    check(rt.get("max_lag_s", 1.0) < 0.05, f"factor {factor}: max lag {rt.get('max_lag_s')} s")
    check(rt.get("mean_lag_s", 1.0) <= rt.get("max_lag_s", 0.0), f"mean lag {rt}")
    # SUMO start-up comes before the paced loop; the loop itself takes the paced time.
    check(expected - 0.05 <= s["wall_time_s"] <= expected + 1.0, f"factor {factor}: loop took {s['wall_time_s']} s")
    check(expected - 0.05 <= wall <= expected + 3.0, f"factor {factor}: process took {wall:.2f} s")
    check(utc_before <= rt.get("start_utc_s", 0) + 1.0 <= utc_before + 3.0,
          f"start UTC {rt.get('start_utc_s')} is not the wall clock ({utc_before})")
    check(s["sim_time_s"] == duration, f"simulated {s['sim_time_s']} s")
    check(0 < rt.get("max_step_work_s", 0) < 1.0 / float(factor), f"step work {rt}")
    host = rt.get("host", "")
    if factor == "1":
        fifo = host.startswith("SCHED_FIFO")
        check(fifo == (1 in policies), f"host '{host}', but the threads' policies were {policies}")
        check(("memory locked" in host) == (locked_kib > 0), f"host '{host}', but VmLck was {locked_kib} kB")
        check(fifo or "refused" in host, f"host note '{host}' says neither")
        print(f"  host: {host} (kernel: thread policies {sorted(policies)}, {locked_kib} kB locked)")
    log = os.path.join(d, "nmea.log")
    if os.path.exists(log):
        stamps = 0
        for line in open(log):
            stamp, sentence = line.split(" ", 1)
            utc = datetime.datetime.strptime(stamp, "%Y-%m-%dT%H:%M:%S.%fZ").replace(
                tzinfo=datetime.timezone.utc).timestamp()
            check(utc_before <= utc <= utc_after, f"NMEA stamp {stamp} outside the run's wall-clock time")
            if sentence[3:6] == "RMC":
                hhmmss = sentence.split(",")[1]
                # RMC carries hundredths, rounded (12.997 s is sent as 13.00); the stamp has milliseconds, cut.
                rmc_s = int(hhmmss[0:2]) * 3600 + int(hhmmss[2:4]) * 60 + float(hhmmss[4:])
                stamp_s = utc % 86400.0
                gap_s = abs((rmc_s - stamp_s + 43200.0) % 86400.0 - 43200.0)
                check(gap_s <= 0.0061, f"RMC time {hhmmss} differs from the stamp {stamp} by {gap_s:.4f} s")
                stamps += 1
        check(stamps > duration, f"only {stamps} RMC sentences")
        print(f"  {stamps} RMC sentences stamped with the wall clock's UTC")
    print(f"factor {factor}: {duration} s simulated in {wall:.2f} s, max lag {1e3 * rt['max_lag_s']:.2f} ms, "
          f"mean {1e3 * rt['mean_lag_s']:.3f} ms, longest step {1e3 * rt['max_step_work_s']:.2f} ms")
if failures:
    print("\n".join(failures))
    sys.exit(1)
