"""Cost of stepping from Python: a loop of world.step(1000) against the same
steps in one native call, in the same process, per bead-step; optionally
also against the `swirl` binary's own figure (summary.json's
ns_per_bead_step) for the same scenario.

    python python/bench/step_speed.py [--pairs 7] [--calls 20] [--swirl target/release/swirl]

The loop and the single call alternate (A/B pairs) so that load on a
shared machine hits both alike; the result is the median of the pairs'
ratios. With --callgrind it counts instructions instead (valgrind's
callgrind: load-independent): the same script in three processes, set-up
only, the loop, the single call; per bead-step after subtracting the
set-up. Numbers, not assertions: see docs/python.md.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import swirl


def timed(world: swirl.World, calls: int, per_call: int) -> float:
    t0 = time.perf_counter()
    for _ in range(calls):
        world.step(per_call)
    return time.perf_counter() - t0


def instructions(args: argparse.Namespace, mode: str) -> int:
    """Instructions callgrind counts for this script in `mode`."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
             sys.executable, __file__, "--preset", args.preset, "--scalar", args.scalar,
             "--calls", str(args.calls), "--only", mode],
            check=True, capture_output=True,
        )
        with open(out) as f:
            for line in f:
                if line.startswith(("summary:", "totals:")):
                    return int(line.split()[1])
    raise RuntimeError("no totals in the callgrind output")


def only(args: argparse.Namespace) -> None:
    """One mode, for --callgrind: set-up (and warm-up) alone, or with the steps."""
    w = swirl.World(swirl.Scenario(args.preset, scalar=args.scalar))
    w.step(2000)
    if args.only == "loop":
        for _ in range(args.calls):
            w.step(1000)
    elif args.only == "native":
        w.step(args.calls * 1000)


def callgrind(args: argparse.Namespace) -> None:
    beads = len(swirl.World(swirl.Scenario(args.preset, scalar=args.scalar)))
    base = instructions(args, "setup")
    work = args.calls * 1000 * beads
    loop = (instructions(args, "loop") - base) / work
    native = (instructions(args, "native") - base) / work
    print(f"{args.preset} ({beads} beads, {args.scalar}), {args.calls * 1000} steps, callgrind")
    print(f"python loop of step(1000): {loop:9.3f} instructions/bead-step")
    print(f"one native call:           {native:9.3f} instructions/bead-step")
    print(f"loop / native:             {loop / native:9.5f}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="fig1")
    ap.add_argument("--scalar", default="f32")
    ap.add_argument("--pairs", type=int, default=7)
    ap.add_argument("--calls", type=int, default=20, help="step(1000) calls per loop")
    ap.add_argument("--swirl", default=None, help="path of the swirl binary to compare with")
    ap.add_argument("--callgrind", action="store_true", help="count instructions (valgrind)")
    ap.add_argument("--only", choices=["setup", "loop", "native"], help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.only:
        return only(args)
    if args.callgrind:
        return callgrind(args)

    scenario = swirl.Scenario(args.preset, scalar=args.scalar)
    loop_w, one_w = swirl.World(scenario), swirl.World(scenario)
    beads = len(loop_w)
    loop_w.step(2000)  # warm up (caches, the neighbour grid)
    one_w.step(2000)
    steps = args.calls * 1000
    ratios, loops, ones = [], [], []
    for _ in range(args.pairs):
        a = timed(loop_w, args.calls, 1000)  # Python loop of step(1000)
        b = timed(one_w, 1, steps)  # one native call, same steps
        loops.append(a / (steps * beads) * 1e9)
        ones.append(b / (steps * beads) * 1e9)
        ratios.append(a / b)
    assert loop_w.state_digest() == one_w.state_digest(), "same steps, same bits"
    print(f"{args.preset} ({beads} beads, {args.scalar}), {args.pairs} pairs of {steps} steps")
    print(f"python loop of step(1000): {statistics.median(loops):7.2f} ns/bead-step (median)")
    print(f"one native call:           {statistics.median(ones):7.2f} ns/bead-step (median)")
    print(f"loop / native:             {statistics.median(ratios):7.4f} (median of pair ratios; "
          f"min {min(ratios):.4f}, max {max(ratios):.4f})")
    if args.swirl:
        periods = steps * loop_w.dt / scenario.period
        with tempfile.TemporaryDirectory() as d:
            subprocess.run(
                [args.swirl, "run", "--preset", args.preset, "--scalar", args.scalar,
                 "--periods", str(periods), "--out", d + "/run", "--quiet"],
                check=True,
            )
            with open(d + "/run/summary.json") as f:
                cli = json.load(f)["ns_per_bead_step"]
        print(f"swirl run (CLI, sampling): {cli:7.2f} ns/bead-step (one run)")


if __name__ == "__main__":
    main()
