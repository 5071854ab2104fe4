"""Starting `vwsim run --web 0` for the web station's tests: the scenario written with absolute
paths (so a second run can add events to the same one), the URL read from vwsim's stderr, and
small HTTP helpers that return (status, JSON body)."""
import json
import os
import subprocess
import threading
import time
import urllib.error
import urllib.request


def write_scenario(source, path, duration_s, events=None):
    """scenarios/default.json with its SUMO config made absolute, optionally with events."""
    s = json.load(open(os.path.join(source, "scenarios", "default.json")))
    s["sumo"]["config"] = os.path.join(source, "sumo_net", "demo", "demo.sumocfg")
    s["time"]["duration_s"] = duration_s
    if events:
        s["events"] = events
    with open(path, "w") as f:
        json.dump(s, f, indent=1)
    return path


class WebRun:
    """vwsim run SCENARIO --web 0 --real-time FACTOR: the station's URL and token once it serves."""

    def __init__(self, vwsim, scenario, out, factor):
        self.process = subprocess.Popen(
            [vwsim, "run", scenario, "--web", "0", "--real-time", str(factor), "--out", out],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.stderr_lines = []
        self.url = None
        ready = threading.Event()

        def read_stderr():
            for line in self.process.stderr:
                self.stderr_lines.append(line)
                if "web station at " in line and not self.url:
                    self.url = line.split("web station at ", 1)[1].strip()
                    ready.set()
            ready.set()

        threading.Thread(target=read_stderr, daemon=True).start()
        if not ready.wait(60) or not self.url:
            self.process.kill()
            raise SystemExit("vwsim printed no web station URL:\n" + "".join(self.stderr_lines))
        self.base = self.url.split("/?", 1)[0]
        self.token = self.url.split("token=", 1)[1]

    def get(self, path, headers=None):
        return request(self.base + path, headers=headers)

    def post(self, path, body, headers=None):
        return request(self.base + path, json.dumps(body).encode(), headers)

    def wait_for(self, predicate, timeout_s=60, poll_s=0.1):
        """The first /api/state for which predicate holds, or None."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            status, state = self.get("/api/state")
            if status == 200 and predicate(state):
                return state
            time.sleep(poll_s)
        return None

    def finish(self, timeout_s=300):
        stdout, _ = self.process.communicate(timeout=timeout_s)
        return self.process.returncode, stdout, "".join(self.stderr_lines)


def request(url, data=None, headers=None):
    r = urllib.request.Request(url, data=data, headers=headers or {},
                               method="POST" if data is not None else "GET")
    if data is not None:
        r.add_header("Content-Type", "application/json")
    try:
        with urllib.request.urlopen(r, timeout=10) as answer:
            return answer.status, json.loads(answer.read() or b"null")
    except urllib.error.HTTPError as e:
        body = e.read()
        try:
            return e.code, json.loads(body)
        except ValueError:
            return e.code, body.decode(errors="replace")


def truth_rows(path):
    """truth.csv as a list of dicts, numbers as floats."""
    import csv
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append({k: (float(v) if k not in ("id", "type", "edge") and v != "" else v)
                         for k, v in r.items()})
    return rows
