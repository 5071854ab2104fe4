"""Connecting a test's TraCI client to the program it started: vwsim (or sumo-gui) opens its
TraCI port only once SUMO is up, so the client retries for a while; it gives up at once when
the program has died, naming what it waited for and the program's error output."""
import sys
import time


def connect_traci(port, program, what="vwsim's TraCI port", wait_s=20.0):
    """traci.init(port), retried every 0.2 s for wait_s while `program` (the subprocess.Popen
    that serves the port) runs; exits the test when no connection came."""
    import traci
    deadline = time.monotonic() + wait_s
    while True:
        try:
            traci.init(port)
            return
        except Exception:
            if program.poll() is not None or time.monotonic() > deadline:
                break
            time.sleep(0.2)
    program.kill()
    _, err = program.communicate()
    sys.exit(f"cannot connect to {what} (exit status {program.returncode}): {err or ''}")
