#!/usr/bin/env python3
# native-profile.py — instructions per compiled procedure, from callgrind and ERGO_JIT_MAP.
#
#   ERGO_JIT_MAP=/tmp/map valgrind --tool=callgrind --dump-instr=yes \
#       --callgrind-out-file=/tmp/cg build/ergo -f prog.scm -e '(main)'
#   tools/native-profile.py /tmp/cg /tmp/map
#
# callgrind puts native code under "???"; with --dump-instr=yes it records the
# address of every instruction, which the map names.
import bisect
import sys


def main(cg_path, map_path):
    ranges = []
    for line in open(map_path):
        start, size, name = line.split(maxsplit=2)
        ranges.append((int(start, 16), int(size, 16), name.strip()))
    ranges.sort()
    starts = [r[0] for r in ranges]
    totals = {}
    in_unknown = False
    last_addr = 0
    npos = 1
    for line in open(cg_path, errors="replace"):
        if line.startswith("positions:"):
            npos = len(line.split()) - 1
            continue
        if line.startswith("fn="):
            in_unknown = "???" in line or "0x" in line
            continue
        if not in_unknown or not line[:1] in "0123456789+-*" or line.startswith(("calls=",)):
            continue
        parts = line.split()
        if len(parts) <= npos:
            continue
        a = parts[0]
        if a.startswith("0x"):
            addr = int(a, 16)
        elif a == "*":
            addr = last_addr
        else:
            addr = last_addr + int(a)
        last_addr = addr
        i = bisect.bisect_right(starts, addr) - 1
        name = "(outside compiled code)"
        if i >= 0 and addr < ranges[i][0] + ranges[i][1]:
            name = ranges[i][2]
        totals[name] = totals.get(name, 0) + int(parts[npos])
    total = sum(totals.values()) or 1
    for name, n in sorted(totals.items(), key=lambda kv: -kv[1])[:40]:
        print(f"{n:14,d} {100.0 * n / total:5.1f}%  {name}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
