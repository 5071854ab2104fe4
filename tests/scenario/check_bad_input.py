#!/usr/bin/python3
"""Bad input to `vwsim run`: each case must fail with a clear message naming the file and the
problem, a non-zero exit, no crash, and no output presented as complete.
usage: check_bad_input.py VWSIM WORK_DIR SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys

vwsim, work, source = sys.argv[1:4]
source = os.path.abspath(source)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
demo = os.path.join(source, "sumo_net/demo")
failures = []


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def expect_failure(case, args, exit_code, *needles):
    out = os.path.join(work, "out_" + case)
    run = subprocess.run([vwsim, *args, "--out", out, "--quiet"], capture_output=True, text=True, timeout=120)
    message = run.stderr
    if run.returncode != exit_code:
        failures.append(f"{case}: exit {run.returncode}, expected {exit_code}; stderr: {message}")
    if run.returncode < 0:
        failures.append(f"{case}: crashed with signal {-run.returncode}")
    for n in needles:
        if n not in message:
            failures.append(f"{case}: message lacks '{n}': {message.strip()}")
    if os.path.exists(os.path.join(out, "truth.csv")):
        failures.append(f"{case}: truth.csv presented as complete")
    summary = os.path.join(out, "summary.json")
    if os.path.exists(summary) and json.load(open(summary))["complete"]:
        failures.append(f"{case}: summary.json says complete")
    print(f"{case}: exit {run.returncode}: {message.strip().splitlines()[0] if message.strip() else ''}")


config = os.path.join(demo, "demo.sumocfg")
expect_failure("missing_scenario", ["run", os.path.join(work, "nope.json")], 1, "nope.json", "cannot open")
expect_failure("malformed_json", ["run", write("broken.json", '{"sumo": {"config": ')], 1,
               "broken.json", "not valid JSON")
expect_failure("typo_key", ["run", write("typo.json", json.dumps(
    {"sumo": {"config": config}, "time": {"duraton_s": 10}}))], 1, "typo.json", "/time/duraton_s", "unknown field")
expect_failure("missing_net", ["run", write("nonet.json", json.dumps(
    {"sumo": {"net": "nowhere.net.xml", "routes": ["x.rou.xml"]}}))], 1, "nonet.json", "/sumo/net", "nowhere.net.xml")

# A route file whose vType names no library type.
routes = write("submarine.rou.xml", """<routes>
  <vType id="submarine" vClass="ship" length="60" maxSpeed="5"/>
  <route id="r" edges="river_1_down river_2_down"/>
  <vehicle id="u1" type="submarine" route="r" depart="0"/>
</routes>""")
expect_failure("unknown_vessel_type", ["run", write("sub.json", json.dumps(
    {"sumo": {"net": os.path.join(demo, "demo.net.xml"), "routes": [routes]}}))], 1, "submarine", "vw.type")

# A route file SUMO cannot parse.
bad_routes = write("bad.rou.xml", "<routes><vehicle id='x' route='nowhere' depart='0'/></routes>")
expect_failure("sumo_rejects_routes", ["run", write("badroutes.json", json.dumps(
    {"sumo": {"net": os.path.join(demo, "demo.net.xml"), "routes": [bad_routes]}}))], 1, "SUMO")

expect_failure("unknown_option", ["run", "--speed", "3"], 2, "unknown option --speed")
expect_failure("bad_duration", ["run", "--duration", "abc"], 2, "--duration")

# The values issue 14 found accepted (exit 0, "complete": true) or hanging: each is refused now,
# naming the file and the JSON path, before any output exists.
scenarios = os.path.join(source, "scenarios")


def variant(case, base, edit, text_edit=None):
    s = json.load(open(os.path.join(scenarios, base)))
    for key in ("net", "config"):
        if key in s["sumo"]:
            s["sumo"][key] = os.path.normpath(os.path.join(scenarios, s["sumo"][key]))
    if "routes" in s["sumo"]:
        s["sumo"]["routes"] = [os.path.normpath(os.path.join(scenarios, r)) for r in s["sumo"]["routes"]]
    edit(s)
    text = json.dumps(s, indent=1)
    return write(case + ".json", text_edit(text) if text_edit else text)


def set_path(path, value):
    def edit(s):
        node = s
        for k in path[:-1]:
            node = node.setdefault(k, {}) if isinstance(k, str) else node[k]
        node[path[-1]] = value
    return edit


def no_output(case):
    out = os.path.join(work, "out_" + case)
    if os.path.exists(out):
        failures.append(f"{case}: the output folder was created: {os.listdir(out)}")


def expect_refused(case, base, edit, json_path, text_edit=None, extra_args=()):
    path = variant(case, base, edit, text_edit)
    expect_failure(case, ["run", path, "--duration", "5", *extra_args], 1, case + ".json", json_path)
    no_output(case)


own = "start_U_D_inland_motor_cargo.0"
gps = ["sensors", "vessels", own, 0]
expect_refused("wind_1e6", "default.json", set_path(["environment", "wind"], {"speed_mps": 1e6, "towards_deg": 0}), "/environment/wind/speed_mps")
expect_refused("current_500", "default.json", set_path(["environment", "current"], {"speed_mps": 500, "towards_deg": 0}), "/environment/current/speed_mps")
expect_refused("direction_1e300", "default.json", set_path(["environment", "wind"], {"speed_mps": 5, "towards_deg": 1e300}), "/environment/wind/towards_deg")
expect_refused("step_1e9", "default.json", set_path(["time", "step_length_s"], 1e9), "/time/step_length_s")
expect_refused("substep_1e-7", "default.json", set_path(["time", "model_substep_s"], 1e-7), "/time/model_substep_s")
expect_refused("truth_interval_1e-9", "default.json", set_path(["outputs", "truth_interval_s"], 1e-9), "/outputs/truth_interval_s")
expect_refused("feb_31", "default.json", set_path(["start_utc"], "2026-02-31T00:00:00Z"), "/start_utc")
expect_refused("year_minus_999", "default.json", set_path(["start_utc"], "-999-01-01T00:00:00Z"), "/start_utc")
expect_refused("utc_junk", "default.json", set_path(["start_utc"], "2026-06-10T08:00:00Zjunk"), "/start_utc")
expect_refused("duplicate_key", "default.json", lambda s: None, "/seed",
               text_edit=lambda t: t.replace('"seed":', '"seed": 3, "seed":', 1))
expect_refused("overflow_1e999", "default.json", lambda s: None, "/seed",
               text_edit=lambda t: t.replace('"seed": 1', '"seed": 1e999', 1))
expect_refused("config_and_net", "default.json", set_path(["sumo", "net"], os.path.join(demo, "demo.net.xml")), "/sumo/net")
expect_refused("scale_nan", "default.json", set_path(["sumo", "extra_args"], ["--scale", "nan"]), "/sumo/extra_args/1")
expect_refused("scale_1e12", "default.json", set_path(["sumo", "extra_args"], ["--scale", "1e12"]), "/sumo/extra_args/1")
expect_refused("sumo_bad_option", "default.json", set_path(["sumo", "extra_args"], ["--no-such-option"]), "/sumo")
expect_refused("long_name", "default.json", set_path(["name"], "n" * 5000), "/name")
expect_refused("name_escapes", "default.json", set_path(["name"], "../../escaped"), "/name")
expect_refused("ais_own_ship_missing", "ais_demo.json", set_path(["ais", "own_ship", "vessel"], "nobody"), "/ais/own_ship/vessel")
expect_refused("ais_log_empty", "ais_demo.json", set_path(["ais", "own_ship", "output", "log_file"], ""), "/ais/own_ship/output/log_file")
expect_refused("ais_log_root", "ais_demo.json", set_path(["ais", "own_ship", "output", "log_file"], "/"), "/ais/own_ship/output/log_file")
expect_refused("rate_1e-12", "sensors_own_ship.json", set_path(gps + ["rate_hz"], 1e-12), "/rate_hz")
expect_refused("sounder_forward_1e300", "sensors_own_ship.json",
               lambda s: s["sensors"]["vessels"][own].append({"type": "depth_sounder", "transducer_forward_m": -1e300}),
               "/transducer_forward_m")
expect_refused("radar_vessel_missing", "radar_chesapeake.json",
               lambda s: s["radar"].update(world=os.path.normpath(os.path.join(scenarios, s["radar"]["world"])),
                                           vessels=[dict(s["radar"]["vessels"][0], vessel_id="nobody")]),
               "/radar/vessels/0/vessel_id")
expect_refused("radar_pcap_empty", "radar_chesapeake.json",
               lambda s: s["radar"].update(world=os.path.normpath(os.path.join(scenarios, s["radar"]["world"])),
                                           sites=[dict(s["radar"]["sites"][0], pcap="")]),
               "/radar/sites/0/pcap")
expect_failure("duration_inf", ["run", "--duration", "inf"], 2, "--duration")
expect_failure("duration_nan", ["run", "--duration", "nan"], 2, "--duration")
expect_failure("duration_huge", ["run", "--duration", "1e12"], 2, "--duration")
expect_failure("dev_zero", ["run", "/dev/zero"], 1, "/dev/zero")

for f in failures:
    print("FAIL:", f)
if failures:
    sys.exit(f"{len(failures)} checks failed")
print("all checks passed")
