#!/usr/bin/python3
"""Mutation test of scenario reading (docs/faults.md): generated variants of the committed
scenarios (numbers out of range, wrong types, deleted and unknown keys, huge, NaN and infinite
values, empty, long and escaping paths, duplicated keys) are each run by vwsim for a few seconds.
Every variant must give either
  - a clean error: non-zero exit, a message naming the scenario file, and no output created
    (not even the output folder), or
  - a complete run: exit 0, summary.json "complete": true, no NAME.partial left;
never a hang (timeout), a crash (signal, abort), an uncaught exception, or a file written outside
the output folder.
usage: check_scenario_mutants.py VWSIM WORK_DIR SOURCE_DIR [COUNT] [SEED]
"""
import concurrent.futures
import copy
import json
import os
import random
import shutil
import subprocess
import sys

vwsim, work, source = sys.argv[1:4]
count = int(sys.argv[4]) if len(sys.argv) > 4 else 300
seed = int(sys.argv[5]) if len(sys.argv) > 5 else 14
source = os.path.abspath(source)
work = os.path.abspath(work)
DURATION_S = "3"
TIMEOUT_S = 90

# Quick bases (each runs a few steps in about a second); scenarios that wait for TraCI clients
# or build a radar world over a whole chart would make the test long without reaching new code.
BASES = ["default.json", "ais_demo.json", "sensors_own_ship.json", "structures_demo.json",
         "sweep_base_density.json", "ais_dense.json"]

shutil.rmtree(work, ignore_errors=True)
# The mutants live in WORK/tree/scenarios, beside links to the source tree's folders, so that the
# committed scenarios' relative paths (../sumo_net/...) still resolve.
tree = os.path.join(work, "tree")
os.makedirs(os.path.join(tree, "scenarios"))
for entry in os.listdir(source):
    if entry not in ("scenarios", "build", ".git"):
        os.symlink(os.path.join(source, entry), os.path.join(tree, entry))
for entry in os.listdir(os.path.join(source, "scenarios")):
    os.symlink(os.path.join(source, "scenarios", entry), os.path.join(tree, "scenarios", entry))
outs = os.path.join(work, "out")
os.makedirs(outs)
rng = random.Random(seed)

HUGE_TEXT = "x" * 5000
NUMBERS = [-1e300, 1e300, -1.0, 0.0, 1e-12, 1e12, 4294967296.0, -0.5, 7e22]
# Written into the JSON text as they are (not valid numbers for json.dumps).
RAW_NUMBERS = ["1e999", "-1e999", "NaN", "Infinity", "1" + "0" * 400]
STRINGS = ["", " ", "../../escaped.log", "/", "/dev/zero", "a/../../../escaped", HUGE_TEXT,
           "nul\u0000byte", "\u00e9\u00e8", "-1", "1e999"]


def leaves(node, path=()):
    """Every (path, value) of the tree: objects, arrays and scalars."""
    yield path, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, path + (i,))


def set_at(root, path, value):
    node = root
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def delete_at(root, path):
    node = root
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]


RAW_MARK = "@@raw@@"


def mutate(base):
    """One mutant of `base`: (JSON text, what was done)."""
    doc = copy.deepcopy(base)
    paths = [(p, v) for p, v in leaves(doc) if p]
    path, value = rng.choice(paths)
    where = "/" + "/".join(str(p) for p in path)
    kind = rng.random()
    if isinstance(value, bool):
        new = rng.choice(["true", 1, None, []])
        set_at(doc, path, new)
        what = f"{where} = {new!r}"
    elif isinstance(value, (int, float)):
        if kind < 0.45:
            new = rng.choice(NUMBERS)
            set_at(doc, path, new)
            what = f"{where} = {new!r}"
        elif kind < 0.7:
            new = rng.choice(RAW_NUMBERS)
            set_at(doc, path, RAW_MARK + new)
            what = f"{where} = {new}"
        elif kind < 0.8:
            new = value * rng.choice([1e3, 1e6, -1, 1e-6])
            set_at(doc, path, new)
            what = f"{where} = {new!r}"
        else:
            new = rng.choice([str(value), None, [value], {"v": value}, True])
            set_at(doc, path, new)
            what = f"{where} = {new!r} (wrong type)"
    elif isinstance(value, str):
        if kind < 0.7:
            new = rng.choice(STRINGS)
            set_at(doc, path, new)
            what = f"{where} = {new[:40]!r}"
        else:
            new = rng.choice([5, None, [value], {}, False])
            set_at(doc, path, new)
            what = f"{where} = {new!r} (wrong type)"
    elif isinstance(value, (dict, list)):
        if kind < 0.5 and isinstance(path[-1], (str, int)):
            delete_at(doc, path)
            what = f"{where} deleted"
        elif kind < 0.7 and isinstance(value, dict):
            value["no_such_key"] = 1
            what = f"{where}/no_such_key added"
        elif kind < 0.85:
            new = rng.choice([[], {}, None, "x", 0])
            set_at(doc, path, new)
            what = f"{where} = {new!r} (wrong type)"
        else:
            set_at(doc, path, [value, value] if isinstance(value, dict) else value + value)
            what = f"{where} repeated"
    else:
        delete_at(doc, path)
        what = f"{where} deleted"
    text = json.dumps(doc, indent=1, ensure_ascii=False)
    text = text.replace('"' + RAW_MARK, "").replace(RAW_MARK, "")
    # A raw number was written as a string: strip its quotes.
    for raw in RAW_NUMBERS:
        text = text.replace(raw + '"', raw)
    if rng.random() < 0.04:  # a duplicated key, at the text level
        i = text.index("{") + 1
        text = text[:i] + '\n "seed": 1, "seed": 2,' + text[i:]
        what += ", duplicated key /seed"
    return text, what


def files_under(folder):
    found = set()
    for root, dirs, names in os.walk(folder, followlinks=False):
        for n in names + [d for d in dirs if os.path.islink(os.path.join(root, d))]:
            found.add(os.path.relpath(os.path.join(root, n), folder))
    return found


def judge(index, base_name, text, what):
    """Runs one mutant; returns a failure message or None, and a short outcome."""
    name = f"m{index:03d}_{base_name}"
    path = os.path.join(tree, "scenarios", name)
    with open(path, "w", encoding="utf-8", errors="surrogatepass") as f:
        f.write(text)
    out = os.path.join(outs, name[:-5])
    label = f"{name} ({what})"
    try:
        run = subprocess.run([vwsim, "run", path, "--out", out, "--duration", DURATION_S,
                              "--quiet"], capture_output=True, text=True, errors="replace",
                             timeout=TIMEOUT_S, cwd=work)
    except subprocess.TimeoutExpired:
        return f"{label}: no answer within {TIMEOUT_S} s (a hang)", "hang"
    err = run.stderr
    if run.returncode < 0:
        return f"{label}: killed by signal {-run.returncode}: {err[-300:]}", "crash"
    for bad in ("terminate called", "Traceback", "Assertion", "Segmentation", "std::"):
        if bad in err:
            return f"{label}: '{bad}' in the message: {err[-300:]}", "crash"
    if run.returncode == 0:
        summary = os.path.join(out, "summary.json")
        if not os.path.isfile(summary) or not json.load(open(summary)).get("complete"):
            return f"{label}: exit 0 without a complete summary.json", "bad"
        partial = [f for f in files_under(out) if f.endswith(".partial")]
        if partial:
            return f"{label}: exit 0 but {partial} left", "bad"
        return None, "run"
    if name not in err:
        return f"{label}: exit {run.returncode}, message does not name the file: {err[-300:]}", "bad"
    if os.path.exists(out):
        left = sorted(files_under(out))
        # An error found only once SUMO runs (e.g. a vType no library type matches) leaves the
        # run's record: summary.json "complete": false, nothing renamed.
        summary = os.path.join(out, "summary.json")
        late = os.path.isfile(summary) and not json.load(open(summary)).get("complete") and all(
            f == "summary.json" or f.endswith(".partial") for f in left)
        if not late:
            return f"{label}: error, but outputs were created: {left[:5]}", "bad"
        return None, "late error"
    return None, "error"


bases = {}
for b in BASES:
    with open(os.path.join(source, "scenarios", b)) as f:
        bases[b] = json.load(f)
mutants = []
for i in range(count):
    b = BASES[i % len(BASES)]
    text, what = mutate(bases[b])
    mutants.append((i, b, text, what))

before = files_under(tree)
failures, outcomes = [], {}
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for (failure, outcome), (i, b, _, what) in zip(
            pool.map(lambda m: judge(*m), mutants), mutants):
        outcomes[outcome] = outcomes.get(outcome, 0) + 1
        if failure:
            failures.append(failure)
            print("FAIL", failure[:400])
# Nothing may be written beside the mutants (an escaping output path).
escaped = sorted(f for f in files_under(tree) - before if not f.startswith("scenarios/m"))
escaped += sorted(f for f in files_under(work) if "escaped" in f and not f.startswith("tree/"))
if escaped:
    failures.append(f"files written outside the output folders: {escaped[:10]}")

print(f"{len(mutants)} mutants: " + ", ".join(f"{v} {k}" for k, v in sorted(outcomes.items())))
if failures:
    print(f"{len(failures)} FAILED")
    sys.exit(1)
print("scenario mutants: OK")
