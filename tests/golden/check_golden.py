#!/usr/bin/python3
"""Golden cases: every committed scenario, with a fixed seed and a shortened duration, must give
the same output files, byte for byte, as the recorded baseline (checksums.json). A refactor that
changes any output shows here as DIFFER with both checksums. See docs/golden-cases.md.

usage: check_golden.py VWSIM OUT_DIR SOURCE_DIR [--update] [--cases FILE] [--only NAME ...]
  --update   rewrite checksums.json from this run (for a change meant to alter outputs)
  --cases    another cases file (default: cases.json beside this script)
  --only     run only the named cases (with --update, the other cases keep their checksums)
"""
import argparse
import copy
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
from check_list import check, failures  # noqa: E402

# summary.json fields that measure the host, not the simulation: the wall clock, per-step
# timings and real-time pacing. timing.vessel_steps is a count and stays in.
WALL_CLOCK_FIELDS = ("wall_time_s",)
TIMING_KEPT = ("vessel_steps",)
REAL_TIME_KEPT = ("factor",)
# Files that describe the sweep machinery's bookkeeping of a run, not its outputs.
SWEEP_BOOKKEEPING = ("stdout.txt", "stderr.txt", "exit_status")


def deterministic_summary(data):
    j = json.loads(data)
    for k in WALL_CLOCK_FIELDS:
        j.pop(k, None)
    if "timing" in j:
        j["timing"] = {k: v for k, v in j["timing"].items() if k in TIMING_KEPT}
    if "real_time" in j:
        j["real_time"] = {k: v for k, v in j["real_time"].items() if k in REAL_TIME_KEPT}
    return (json.dumps(j, indent=2) + "\n").encode()


def normalised(path, data, replacements):
    """The bytes that are checksummed: written as is, except that absolute paths of this checkout
    and of the out dir (which summary and sweep files name) become placeholders, and summary.json
    loses its wall-clock fields."""
    name = os.path.basename(path)
    if name.endswith((".json", ".csv")):
        for old, new in replacements:
            data = data.replace(old.encode(), new.encode())
    if name == "summary.json":
        data = deterministic_summary(data)
    return data


def output_checksums(case_dir, replacements):
    sums = {}
    for root, dirs, files in os.walk(case_dir):
        dirs.sort()
        for name in sorted(files):
            if name in SWEEP_BOOKKEEPING:
                continue
            p = os.path.join(root, name)
            rel = os.path.relpath(p, case_dir)
            with open(p, "rb") as f:
                sums[rel] = hashlib.sha256(normalised(p, f.read(), replacements)).hexdigest()
    return sums


def sweep_file_of(case, source_dir, out_dir):
    """The case's sweep spec, written beside its out dir with the base resolved in the checkout."""
    spec = copy.deepcopy(case["sweep"])
    spec["base"] = os.path.join(source_dir, spec["base"])
    path = os.path.join(out_dir, case["name"] + ".sweep.json")
    with open(path, "w") as f:
        json.dump(spec, f, indent=2)
    return path


def command_of(case, vwsim, source_dir, out_dir, case_dir):
    if "sweep" in case:
        return [vwsim, "sweep", sweep_file_of(case, source_dir, out_dir), "--out", case_dir, "--jobs", "1",
                "--quiet"]
    return [vwsim, "run", os.path.join(source_dir, case["scenario"]), "--out", case_dir,
            "--seed", str(case["seed"]), "--duration", str(case["duration_s"]), "--quiet"] + case.get("args", [])


def compare(name, expected, actual):
    """Prints one line per file; returns whether the case matches its recorded checksums."""
    same = True
    for rel in sorted(set(expected) | set(actual)):
        e, a = expected.get(rel, "(no file)"), actual.get(rel, "(no file)")
        status = "OK" if e == a else "DIFFER"
        same = same and e == a
        print(f"  {status:6} {rel}" + ("" if e == a else f"\n         expected {e}\n         actual   {a}"))
    check(same, f"{name}: outputs differ from checksums.json")
    return same


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("vwsim")
    parser.add_argument("out_dir")
    parser.add_argument("source_dir")
    parser.add_argument("--update", action="store_true")
    parser.add_argument("--cases", default=os.path.join(here, "cases.json"))
    parser.add_argument("--checksums", default=os.path.join(here, "checksums.json"))
    parser.add_argument("--only", nargs="+")
    a = parser.parse_args()
    out_dir = os.path.abspath(a.out_dir)
    source_dir = os.path.abspath(a.source_dir)
    with open(a.cases) as f:
        cases = json.load(f)["cases"]
    if a.only:
        cases = [c for c in cases if c["name"] in a.only]
        check(len(cases) == len(a.only), f"--only names a case that {a.cases} does not have")
    recorded = {}
    if os.path.exists(a.checksums):
        with open(a.checksums) as f:
            recorded = json.load(f)

    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    started = time.monotonic()
    results = {}
    for case in cases:
        name = case["name"]
        case_dir = os.path.join(out_dir, name)
        t0 = time.monotonic()
        run = subprocess.run(command_of(case, a.vwsim, source_dir, out_dir, case_dir),
                             capture_output=True, text=True)
        seconds = time.monotonic() - t0
        print(f"{name}: {run.args[1]} {os.path.basename(run.args[2])}, {seconds:.1f} s wall", flush=True)
        if run.returncode != 0:
            check(False, f"{name}: vwsim exited {run.returncode}: {run.stdout[-2000:]}{run.stderr[-2000:]}")
            continue
        replacements = [(case_dir, "<out>"), (out_dir, "<golden_out>"), (source_dir, "<source>")]
        actual = output_checksums(case_dir, replacements)
        check(len(actual) > 0, f"{name}: no output files")
        results[name] = actual
        if not a.update:
            check(name in recorded, f"{name}: no recorded checksums (run with --update)")
            compare(name, recorded.get(name, {}), actual)
        else:
            for rel in sorted(actual):
                print(f"  RECORD {rel} {actual[rel]}")
    print(f"{len(cases)} cases in {time.monotonic() - started:.1f} s wall")

    if a.update:
        if failures:
            sys.exit(f"{len(failures)} failures: checksums.json not rewritten")
        kept = {k: v for k, v in recorded.items() if a.only and k not in results}
        with open(a.checksums, "w") as f:
            json.dump({**kept, **results}, f, indent=2, sort_keys=True)
            f.write("\n")
        print(f"wrote {a.checksums}")
        return
    if failures:
        sys.exit(f"{len(failures)} checks failed")
    print("all golden cases match")


main()
