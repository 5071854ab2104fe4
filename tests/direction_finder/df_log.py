"""What the direction-finder end-to-end checks share: the WGS 84 inverse geodesic (Vincenty
1975, written here: the reference the bearings are held against) and a parser of the DF log
($PVWDB lines behind io::NmeaLogWriter's time stamp, docs/direction-finder.md), which checks each
line's checksum, fields and time as it reads it."""
import math

from check_list import check

# --- WGS 84 inverse geodesic (Vincenty 1975): the initial azimuth and the distance ---
A_M, F = 6378137.0, 1 / 298.257223563
B_M = A_M * (1 - F)


def geodesic(lat1, lon1, lat2, lon2):
    u1 = math.atan((1 - F) * math.tan(math.radians(lat1)))
    u2 = math.atan((1 - F) * math.tan(math.radians(lat2)))
    big_l = math.radians(lon2 - lon1)
    lam = big_l
    for _ in range(200):
        sl, cl = math.sin(lam), math.cos(lam)
        ss = math.hypot(math.cos(u2) * sl, math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * cl)
        if ss == 0:
            return 0.0, 0.0
        cs = math.sin(u1) * math.sin(u2) + math.cos(u1) * math.cos(u2) * cl
        sigma = math.atan2(ss, cs)
        sa = math.cos(u1) * math.cos(u2) * sl / ss
        c2a = 1 - sa * sa
        c2sm = cs - 2 * math.sin(u1) * math.sin(u2) / c2a if c2a else 0.0
        c = F / 16 * c2a * (4 + F * (4 - 3 * c2a))
        prev = lam
        lam = big_l + (1 - c) * F * sa * (sigma + c * ss * (c2sm + c * cs * (-1 + 2 * c2sm * c2sm)))
        if abs(lam - prev) < 1e-13:
            break
    u_sq = c2a * (A_M * A_M - B_M * B_M) / (B_M * B_M)
    k_a = 1 + u_sq / 16384 * (4096 + u_sq * (-768 + u_sq * (320 - 175 * u_sq)))
    k_b = u_sq / 1024 * (256 + u_sq * (-128 + u_sq * (74 - 47 * u_sq)))
    d_sigma = k_b * ss * (c2sm + k_b / 4 * (cs * (-1 + 2 * c2sm * c2sm) - k_b / 6 * c2sm *
                                            (-3 + 4 * ss * ss) * (-3 + 4 * c2sm * c2sm)))
    dist = B_M * k_a * (sigma - d_sigma)
    az = math.degrees(math.atan2(math.cos(u2) * math.sin(lam),
                                 math.cos(u1) * math.sin(u2) - math.sin(u1) * math.cos(u2) * math.cos(lam)))
    return az % 360.0, dist


def wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


# --- the DF log: "YYYY-MM-DDThh:mm:ss.sssZ $PVWDB,...*hh" per line ---
def parse_df_log(path):
    rows = []
    with open(path, "rb") as f:
        for n, raw in enumerate(f, 1):
            check(raw.endswith(b"\n") and not raw.endswith(b"\r\n"),
                  f"{path}:{n}: a timestamped log line ends with LF (io::NmeaLogWriter)")
            line = raw.decode("ascii").rstrip("\n")
            stamp, _, sentence = line.partition(" ")
            check(sentence.startswith("$") and sentence[-3] == "*", f"{path}:{n}: {sentence!r}")
            body, given = sentence[1:-3], sentence[-2:]
            value = 0
            for ch in body:
                value ^= ord(ch)
            check(f"{value:02X}" == given, f"{path}:{n}: checksum {given}, computed {value:02X}")
            check(len(sentence) <= 82, f"{path}:{n}: longer than 82 characters")
            fields = body.split(",")
            check(fields[0] == "PVWDB" and len(fields) == 8 and fields[4] == "T",
                  f"{path}:{n}: fields {fields}")
            hh, mm, ss = int(stamp[11:13]), int(stamp[14:16]), float(stamp[17:23])
            day_s = hh * 3600 + mm * 60 + ss
            t = fields[2]
            sentence_day_s = int(t[0:2]) * 3600 + int(t[2:4]) * 60 + float(t[4:])
            # The log stamp has milliseconds truncated; the sentence hundredths rounded or truncated.
            check(abs(sentence_day_s - day_s) < 0.011, f"{path}:{n}: time {t} vs stamp {stamp}")
            rows.append({"station": fields[1], "day_s": day_s, "bearing": float(fields[3]),
                         "sigma": float(fields[5]), "mmsi": int(fields[6]) if fields[6] else None,
                         "channel": fields[7]})
    return rows
