#!/usr/bin/python3
"""Decodes AIS sentences with libais (python3-ais): reads a file of !AIVDM/!AIVDO lines, each
optionally behind an NMEA 4.0 tag block, joins multi-fragment messages and prints one JSON
object per message: libais's fields plus "c" (tag block time), "channel", "sentence" (VDM/VDO)."""
import json
import sys

import ais


def checksum_ok(body: str, given: str) -> bool:
    value = 0
    for ch in body:
        value ^= ord(ch)
    return f"{value:02X}" == given.upper()


def main(path: str) -> int:
    pending = {}
    bad = 0
    with open(path, encoding="ascii") as f:
        for raw in f:
            line = raw.strip()
            if not line:
                continue
            tag = {}
            if line.startswith("\\"):
                end = line.index("\\", 1)
                block = line[1:end]
                body, _, cs = block.partition("*")
                if not checksum_ok(body, cs):
                    bad += 1
                    continue
                for field in body.split(","):
                    key, _, value = field.partition(":")
                    tag[key] = value
                line = line[end + 1:]
            sentence, _, cs = line[1:].partition("*")
            if not checksum_ok(sentence, cs) or len(line) > 82:
                bad += 1
                continue
            parts = sentence.split(",")
            total, number, seq, channel, payload, fill = int(parts[1]), int(parts[2]), parts[3], parts[4], parts[5], int(parts[6])
            key = (seq, channel)
            if total > 1:
                pending.setdefault(key, []).append(payload)
                if number < total:
                    continue
                payload = "".join(pending.pop(key))
            msg = ais.decode(payload, fill)
            msg = {k: (v if not isinstance(v, bytes) else v.decode()) for k, v in msg.items()}
            msg["channel"] = channel
            msg["sentence"] = parts[0][2:]
            if "c" in tag:
                msg["c"] = int(tag["c"])
            if "s" in tag:
                msg["source"] = tag["s"]
            print(json.dumps(msg))
    if bad:
        print(f"{bad} sentences with a bad checksum or too long", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
