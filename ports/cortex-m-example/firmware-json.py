#!/usr/bin/env python3
"""Writes docs/data/firmware.json from the example firmware's output.

Usage: firmware-json.py --qemu 'QEMU emulator version ...' --log DIR OUT.json
           NAME=TEXT_BYTES [NAME=TEXT_BYTES ...]

NAME is a firmware (m4f-text, m4f-defmt, m3-text, m3-defmt) and TEXT_BYTES
its llvm-size text. DIR holds what the firmwares printed under QEMU
(ports/cortex-m-example/numbers.sh): NAME-1000.txt for each (set-up, 1000
steps), m4f-text-periods.txt (two drive periods) and m3-text-period.txt
(one). Each must have its start line, its step lines and its end line, or
nothing is written (exit 1). Written atomically (a temporary file renamed
over OUT).
"""

import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in ports/
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from datafile import write_json  # noqa: E402 (ports/datafile.py)

FIRMWARE = {
    "m4f-text": ("thumbv7em-none-eabihf", "Cortex-M4F (single-precision FPU)", "text"),
    "m4f-defmt": ("thumbv7em-none-eabihf", "Cortex-M4F (single-precision FPU)", "defmt"),
    "m3-text": ("thumbv7m-none-eabi", "Cortex-M3 (no FPU)", "text"),
    "m3-defmt": ("thumbv7m-none-eabi", "Cortex-M3 (no FPU)", "defmt"),
}

RUNS = {
    "m4f-text-periods": "m4f-text",
    "m3-text-period": "m3-text",
    **{f"{name}-1000": name for name in FIRMWARE},
}

UNITS = {
    "text_bytes": "bytes, llvm-size's text (code and read-only data) of the "
    "release firmware as shipped (no SWIRL_* variables at build time)",
    "beads": "beads in the world (its capacity N)",
    "world_bytes": "bytes, size_of::<World<S, N>>()",
    "dt_s": "s, the time step",
    "steps": "time steps the run took",
    "lines": "report lines after the one at step 0",
    "instructions_per_step": "instructions executed per time step under QEMU "
    "-icount shift=0 (SysTick calibrated against a loop of known length, "
    "src/cycles.rs), the mean over the run's report lines; a lower bound of "
    "a real core's cycles",
    "instructions_per_bead_step": "instructions_per_step per bead",
    "observe_instructions": "instructions of the run's last World::observe",
    "stack_peak_bytes": "bytes of stack used at most by the whole firmware "
    "(painted stack), the world being a static",
    "printed": "the lines the firmware printed (runs over whole drive periods)",
}

START = re.compile(
    r"^swirl fig1 on (\S+): (\d+) beads in (\S+), world (\d+) bytes, "
    r"dt ([0-9.e-]+) s, a line every (\d+) steps$",
    re.M,
)
STEP = re.compile(
    r"^step (\d+) t .*, ([0-9.]+) cycles/step, ([0-9.]+) cycles/bead-step$", re.M
)
END = re.compile(
    r"^intruder-CM \S+ -> \S+ cm, observe (\d+) cycles, stack peak (\d+) bytes$", re.M
)


def parse(path, keep_output):
    text = open(path, encoding="utf-8").read()
    start, end = START.search(text), END.search(text)
    steps = [(int(s), float(a), float(b)) for s, a, b in STEP.findall(text)]
    if not start or not end or len(steps) < 2 or steps[0][0] != 0:
        raise ValueError(f"{path}: incomplete output")
    board, beads, scalar, world, dt, _ = start.groups()
    lines = steps[1:]
    return {
        "board": board,
        "scalar": scalar,
        "beads": int(beads),
        "world_bytes": int(world),
        "dt_s": float(dt),
        "steps": lines[-1][0],
        "lines": len(lines),
        "instructions_per_step": round(sum(a for _, a, _ in lines) / len(lines), 1),
        "instructions_per_bead_step": round(sum(b for _, _, b in lines) / len(lines), 2),
        "observe_instructions": int(end.group(1)),
        "stack_peak_bytes": int(end.group(2)),
        **({"printed": text.splitlines()} if keep_output else {}),
    }


def main(argv):
    if len(argv) < 7 or argv[1] != "--qemu" or argv[3] != "--log":
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    qemu, log, out, sizes = argv[2], argv[4], argv[5], argv[6:]
    try:
        firmware = {}
        for item in sizes:
            name, _, text = item.partition("=")
            if name not in FIRMWARE or not text.isdigit():
                raise ValueError(f"{item}: expected NAME=TEXT_BYTES")
            target, core, output = FIRMWARE[name]
            firmware[name] = {
                "target": target,
                "core": core,
                "output": output,
                "text_bytes": int(text),
            }
        if sorted(firmware) != sorted(FIRMWARE):
            raise ValueError(f"sizes of {sorted(firmware)}, expected {sorted(FIRMWARE)}")
        runs = {
            run: {
                "firmware": name,
                **parse(os.path.join(log, f"{run}.txt"), not run.endswith("-1000")),
            }
            for run, name in RUNS.items()
        }
    except (OSError, ValueError) as e:
        print(f"firmware-json: {e}", file=sys.stderr)
        return 1
    data = {
        "what": "the example firmware (ports/cortex-m-example: the Fig. 1 plate, "
        "375 beads and the intruder, release, opt-level s, LTO) under QEMU",
        "command": "bash ports/cortex-m-example/numbers.sh",
        "qemu": qemu,
        "units": UNITS,
        "firmware": firmware,
        "runs": runs,
    }
    write_json(out, data)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
