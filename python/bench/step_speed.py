"""Cost of stepping from Python: a loop of world.step(1000) against the same
steps in one native call, in the same process, per bead-step; optionally
also against the `swirl` binary's own figure (summary.json's
ns_per_bead_step) for the same scenario.

    python python/bench/step_speed.py [--pairs 7] [--calls 20] [--swirl target/release/swirl]

The loop and the single call alternate (A/B pairs) so that load on a
shared machine hits both alike; the result is the median of the pairs'
ratios. Numbers, not assertions: see docs/python.md.
"""

import argparse
import json
import statistics
import subprocess
import tempfile
import time

import swirl


def timed(world: swirl.World, calls: int, per_call: int) -> float:
    t0 = time.perf_counter()
    for _ in range(calls):
        world.step(per_call)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--preset", default="fig1")
    ap.add_argument("--scalar", default="f32")
    ap.add_argument("--pairs", type=int, default=7)
    ap.add_argument("--calls", type=int, default=20, help="step(1000) calls per loop")
    ap.add_argument("--swirl", default=None, help="path of the swirl binary to compare with")
    args = ap.parse_args()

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
