#!/usr/bin/env python3
"""Whether two roadmap files (format version 3, include/rogue/roadmap/roadmap_io.hpp) hold the
same roadmap: fingerprint, milestones and edges byte for byte. The build statistics (rollouts,
dynamics steps, controller calls) are reported but not compared: an updated roadmap
(`rogue roadmap update`) counts the update's own rollouts.

    tools/compare_roadmaps.py A.roadmap B.roadmap     # exit 0: same roadmap, 1: not, 2: unreadable
"""
import struct
import sys

STATS = ("milestones", "rejected_milestones", "edges", "rollouts", "dynamics_steps",
         "controller_calls")


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(2)


def parts(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if data[:8] != b"ROGUERMP":
        fail(f"{path}: not a rogue roadmap file")
    version, = struct.unpack_from("<I", data, 8)
    if version != 3:
        fail(f"{path}: format version {version}, this tool reads 3")
    pos = 24
    entries, = struct.unpack_from("<Q", data, pos)
    pos += 8
    for _ in range(entries):
        for _ in range(2):  # key, value
            length, = struct.unpack_from("<Q", data, pos)
            pos += 8 + length
    fingerprint = data[24:pos]
    stats = dict(zip(STATS, struct.unpack_from("<6Q", data, pos)))
    pos += 48
    body = data[pos:-8]  # milestones and edges, without the checksum
    return fingerprint, stats, body


def main(a, b):
    fa, sa, ba = parts(a)
    fb, sb, bb = parts(b)
    for key in STATS:
        print(f"{key}: {sa[key]} / {sb[key]}")
    same = fa == fb and ba == bb and all(sa[k] == sb[k] for k in STATS[:3])
    print("same roadmap" if same else
          "different: " + ", ".join(w for w, d in (("fingerprint", fa != fb),
                                                    ("milestones or edges", ba != bb)) if d))
    return 0 if same else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
