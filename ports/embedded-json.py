#!/usr/bin/env python3
"""Writes docs/data/embedded.json from the golden-scene firmware's output.

Usage: embedded-json.py --qemu 'QEMU emulator version ...' OUT.json
           PROFILE=FILE [PROFILE=FILE ...] [flash=FILE ...] [host=FILE]

Each FILE is what `ports/cortex-m` printed under QEMU (`-icount shift=0`)
in build profile PROFILE (`release` or `debug`): its first line names the
target and board, then `digest`, `ram`, `ipbs` (instructions per
bead-step) and `stack peak` lines (see ports/cortex-m/src/main.rs). Refuses
(exit 1, nothing written) a file with a digest mismatch or a missing
line, so the data file only ever holds counts of runs that reproduced the
golden digests.

A `flash=FILE` holds one target's release firmware sizes, as
ports/embedded-counts.sh writes them: a line `flash TARGET text BYTES`
(llvm-size) and the lines of `ports/check-no-float.py --sizes`. A
`host=FILE` is the output of kernel/examples/world_bytes.rs (the world's
size_of on the host). Written atomically (ports/datafile.py).
"""

import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in ports/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from datafile import write_json  # noqa: E402 (ports/datafile.py)

CORES = {
    "thumbv7em-none-eabihf": "Cortex-M4F (single-precision FPU)",
    "thumbv7m-none-eabi": "Cortex-M3 (no FPU)",
    "thumbv6m-none-eabi": "Cortex-M0 (no FPU)",
}

# check-no-float.py's symbol suffixes and the scalars' names.
SCALARS = {"f32": "f32", "f64": "f64", "i16f48": "I16F48", "i32f32": "I32F32"}

UNITS = {
    "instructions_per_bead_step": "instructions executed per bead per time step, "
    "counted by SysTick under QEMU -icount shift=0 (one instruction per ns of "
    "virtual time), calibrated against a loop of known length",
    "instructions_per_tick": "instructions per SysTick tick (calibration)",
    "ram_bytes": "bytes, size_of::<World<S, N>>() for N = 64 and N = 375",
    "text_bytes": "bytes, llvm-size's text (code and read-only data) of the "
    "whole release firmware (all four scalars, opt-level s, LTO)",
    "step_code_bytes": "bytes of code reachable from the scalar's "
    "swirl_step_* symbol over direct branches (ports/check-no-float.py --sizes)",
    "scene_code_bytes": "bytes of code reachable from the scalar's "
    "swirl_scene_* symbol (set-up, placement, steps, digest)",
    "pointer_bits": "bits of the host's pointers (usize::BITS)",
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
    tick = re.search(r"^instructions per SysTick tick ([0-9.]+)$", text, re.M)
    stack = re.search(r"^stack peak (\d+) bytes$", text, re.M)
    if len(digests) != 4 or len(ipbs) != 4 or not tick or not stack:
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
        "ram_bytes": parse_ram(text, path),
        "stack_peak_bytes": int(stack.group(1)),
        "digests": {n: d for n, d, _ in digests},
    }


def parse_ram(text, path):
    ram = re.findall(r"^ram (\S+) 64 (\d+) 375 (\d+)$", text, re.M)
    if len(ram) != 4:
        raise ValueError(f"{path}: not four ram lines")
    return {n: {"64": int(a), "375": int(b)} for n, a, b in ram}


def parse_flash(path):
    text = open(path, encoding="utf-8").read()
    head = re.search(r"^flash (\S+) text (\d+)$", text, re.M)
    code = re.findall(r"^swirl_(step|scene)_(\w+): (\d+) bytes of code", text, re.M)
    if not head or len(code) != 8 or any(s not in SCALARS for _, s, _ in code):
        raise ValueError(f"{path}: incomplete sizes")
    target = head.group(1)
    row = {"core": CORES.get(target, target), "text_bytes": int(head.group(2))}
    for part in ("step", "scene"):
        row[f"{part}_code_bytes"] = {SCALARS[s]: int(b) for p, s, b in code if p == part}
    return target, row


def parse_host(path):
    text = open(path, encoding="utf-8").read()
    head = re.search(r"^world sizes on (\S+) \((\d+)-bit pointers\)$", text, re.M)
    if not head:
        raise ValueError(f"{path}: no start line")
    return {
        "arch": head.group(1),
        "pointer_bits": int(head.group(2)),
        "ram_bytes": parse_ram(text, path),
    }


def main(argv):
    if len(argv) < 5 or argv[1] != "--qemu":
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    qemu, out, runs = argv[2], argv[3], argv[4:]
    rows, flash, host = [], {}, None
    try:
        for run in runs:
            kind, _, path = run.partition("=")
            if kind == "flash" and path:
                target, row = parse_flash(path)
                flash[target] = row
            elif kind == "host" and path:
                host = parse_host(path)
            elif kind in ("release", "debug") and path:
                rows.append({"profile": kind, **parse(path)})
            else:
                raise ValueError(f"{run}: expected release=, debug=, flash= or host=FILE")
    except (OSError, ValueError) as e:
        print(f"embedded-json: {e}", file=sys.stderr)
        return 1
    data = {
        "what": "swirl-kernel's golden scene stepped on Cortex-M under QEMU, the "
        "firmware's flash sizes and size_of::<World<S, N>>() on the host",
        "command": "bash ports/embedded-counts.sh",
        "qemu": qemu,
        "units": UNITS,
        "runs": rows,
        **({"flash": flash} if flash else {}),
        **({"host": host} if host else {}),
    }
    write_json(out, data)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
