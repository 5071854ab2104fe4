"""Decodes a receiver's AIS log (tag block, !AIVDM/!AIVDO) with libais (python3-ais), on its own,
for the replay tests: one JSON object a line per message received (VDO, the station's own, left
out) with a position: {"c": UNIX SECONDS, "type", "mmsi", "lat_deg", "lon_deg"}.
usage: /usr/bin/python3 decode_ais_log.py LOG
"""
import json
import sys

import ais


def messages(path):
    parts = []
    for line in open(path, encoding="ascii"):
        line = line.strip()
        if not line:
            continue
        tag, sentence = line[1:].split("\\", 1)
        fields = dict(f.split(":", 1) for f in tag.split("*")[0].split(","))
        body = sentence.split("*")[0].split(",")
        count, number, payload, fill = int(body[1]), int(body[2]), body[5], int(body[6])
        parts.append(payload)
        if number < count:
            continue
        whole, parts = "".join(parts), []
        if body[0].endswith("VDO"):
            continue
        yield int(fields["c"]), ais.decode(whole, fill)


def main():
    for c, m in messages(sys.argv[1]):
        if m["id"] not in (1, 2, 3, 4, 18, 19, 21):
            continue
        if abs(m["x"]) > 180 or abs(m["y"]) > 90:
            continue
        print(json.dumps({"c": c, "type": m["id"], "mmsi": m["mmsi"], "lat_deg": m["y"],
                          "lon_deg": m["x"]}))


if __name__ == "__main__":
    main()
