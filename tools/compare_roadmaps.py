#!/usr/bin/env python3
"""Whether two roadmap files (format version 3, include/rogue/roadmap/roadmap_io.hpp, or 5,
include/rogue/roadmap/mapped_format.hpp, in any pair) hold the same roadmap: fingerprint,
milestones and out-edges byte for byte (a version-5 file's in-edges and index follow from them). The build statistics (rollouts,
dynamics steps, controller calls) are reported but not compared: an updated roadmap
(`rogue roadmap update`) counts the update's own rollouts.

    tools/compare_roadmaps.py A.roadmap B.roadmap     # exit 0: same roadmap, 1: not, 2: unreadable
    tools/compare_roadmaps.py --v3 IN.roadmap OUT.roadmap   # IN (3 or 5) rewritten in format 3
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
    if version == 5:
        return mapped_parts(data)
    if version != 3:
        fail(f"{path}: format version {version}, this tool reads 3 and 5")
    pos = fingerprint_end(data, 24)
    fingerprint = data[24:pos]
    stats = dict(zip(STATS, struct.unpack_from("<6Q", data, pos)))
    pos += 48
    body = data[pos:-8]  # milestones and edges, without the checksum
    return fingerprint, stats, body


def fingerprint_end(data, pos):
    entries, = struct.unpack_from("<Q", data, pos)
    pos += 8
    for _ in range(entries):
        for _ in range(2):  # key, value
            length, = struct.unpack_from("<Q", data, pos)
            pos += 8 + length
    return pos


def mapped_parts(data):
    """A version-5 file's parts in version 3's layout: the body is what version 3 would store."""
    dim, = struct.unpack_from("<I", data, 12)
    n, m, at_q, at_rows, at_targets, at_durations = struct.unpack_from("<6Q", data, 24)
    end = fingerprint_end(data, 136)
    fingerprint = data[136:end]
    stats = dict(zip(STATS, struct.unpack_from("<6Q", data, end)))
    rows = struct.unpack_from(f"<{n + 1}Q", data, at_rows)
    degrees = struct.pack(f"<{n}I", *(rows[v + 1] - rows[v] for v in range(n)))
    body = (struct.pack("<Q", n) + data[at_q:at_q + 8 * dim * n] + struct.pack("<Q", m) + degrees +
            data[at_targets:at_targets + 4 * m] + data[at_durations:at_durations + 8 * m])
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


def fnv1a(data):
    h = 0xcbf29ce484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def write_v3(source, target):
    """`source` in format 3 (what older builds and other readers read)."""
    with open(source, "rb") as f:
        dim, = struct.unpack_from("<I", f.read(16), 12)
    fingerprint, stats, body = parts(source)
    rest = fingerprint + struct.pack("<6Q", *(stats[k] for k in STATS)) + body
    image = b"ROGUERMP" + struct.pack("<IIQ", 3, dim, 24 + len(rest) + 8) + rest
    with open(target, "wb") as f:
        f.write(image + struct.pack("<Q", fnv1a(image)))
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--v3":
        sys.exit(write_v3(sys.argv[2], sys.argv[3]))
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
