#!/usr/bin/env python3
"""Writes docs/data/embedded.json from the golden-scene firmware's output.

Usage: embedded-json.py --qemu 'QEMU emulator version ...' OUT.json
           PROFILE=FILE [PROFILE=FILE ...]

Each FILE is what `ports/cortex-m` printed under QEMU (`-icount shift=0`)
in build profile PROFILE (`release` or `debug`): its first line names the
target and board, then `digest`, `ram`, `ipbs` (instructions per
bead-step) and `stack peak` lines (see ports/cortex-m/src/main.rs). Refuses
(exit 1, nothing written) a file with a digest mismatch or a missing
line, so the data file only ever holds counts of runs that reproduced the
golden digests. Written atomically (a temporary file renamed over OUT).
"""

import json
import os
import re
import sys

CORES = {
    "thumbv7em-none-eabihf": "Cortex-M4F (single-precision FPU)",
    "thumbv7m-none-eabi": "Cortex-M3 (no FPU)",
}

UNITS = {
    "instructions_per_bead_step": "instructions executed per bead per time step, "
    "counted by SysTick under QEMU -icount shift=0 (one instruction per ns of "
    "virtual time), calibrated against a loop of known length",
    "instructions_per_tick": "instructions per SysTick tick (calibration)",
    "ram_bytes": "bytes, size_of::<World<S, N>>() for N = 64 and N = 375",
    "stack_peak_bytes": "bytes of stack used at most by the whole firmware "
    "(painted stack)",
    "beads": "beads in the golden scene",
    "steps": "time steps of the golden scene",
}


def parse(path):
    text = open(path, encoding="utf-8").read()
    head = re.search(
        r"^swirl golden scene on (\S+) \((\S+)\): (\d+) beads, (\d+) steps$", text, re.M
    )
    if not head:
        raise ValueError(f"{path}: no start line")
    target, board, beads, steps = head.groups()
    digests = re.findall(r"^digest (\S+) (0x[0-9a-f]+) (\S+)$", text, re.M)
    ipbs = re.findall(r"^ipbs (\S+) (\d+) \(digest (\S+)\)$", text, re.M)
    ram = re.findall(r"^ram (\S+) 64 (\d+) 375 (\d+)$", text, re.M)
    tick = re.search(r"^instructions per SysTick tick ([0-9.]+)$", text, re.M)
    stack = re.search(r"^stack peak (\d+) bytes$", text, re.M)
    if len(digests) != 4 or len(ipbs) != 4 or len(ram) != 4 or not tick or not stack:
        raise ValueError(f"{path}: incomplete output")
    bad = [n for n, _, ok in digests if ok != "ok"] + [n for n, _, ok in ipbs if ok != "ok"]
    if bad or "all digests match" not in text:
        raise ValueError(f"{path}: digest mismatch ({', '.join(bad) or 'summary'})")
    return {
        "target": target,
        "core": CORES.get(target, target),
        "board": board,
        "beads": int(beads),
        "steps": int(steps),
        "instructions_per_tick": float(tick.group(1)),
        "instructions_per_bead_step": {n: int(x) for n, x, _ in ipbs},
        "ram_bytes": {n: {"64": int(a), "375": int(b)} for n, a, b in ram},
        "stack_peak_bytes": int(stack.group(1)),
        "digests": {n: d for n, d, _ in digests},
    }


def main(argv):
    if len(argv) < 5 or argv[1] != "--qemu":
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    qemu, out, runs = argv[2], argv[3], argv[4:]
    rows = []
    try:
        for run in runs:
            profile, _, path = run.partition("=")
            if profile not in ("release", "debug") or not path:
                raise ValueError(f"{run}: expected release=FILE or debug=FILE")
            rows.append({"profile": profile, **parse(path)})
    except (OSError, ValueError) as e:
        print(f"embedded-json: {e}", file=sys.stderr)
        return 1
    data = {
        "what": "swirl-kernel's golden scene stepped on Cortex-M under QEMU",
        "command": "bash ports/embedded-counts.sh",
        "qemu": qemu,
        "units": UNITS,
        "runs": rows,
    }
    tmp = f"{out}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
