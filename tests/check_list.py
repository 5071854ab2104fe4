"""The frame the end-to-end check scripts share: checks that note a failure and go on (one run
shows everything that is wrong), printed as they happen; each script ends with its own report
and exits non-zero when `failures` is not empty."""
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message, flush=True)
