"""Fig. 1 of the paper from Python: the steel intruder (p = 0.12 < 1) in the
375-bead swirled plate migrates inward; plot its distance to the background
beads' centre of mass against time and write a PNG.

    pip install ./python matplotlib
    python python/examples/fig1.py [--periods 6] [--out fig1.png]

The preset's 6 periods take a few seconds; the paper's figure covers longer
runs (--periods 60).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swirl  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--periods", type=float, default=None, help="drive periods (default: the preset's)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="fig1.png", help="PNG to write")
    args = ap.parse_args()

    scenario = swirl.Scenario("fig1", seed=args.seed)
    ts = swirl.run(scenario, periods=args.periods, frame=False)
    t, r = ts["time"], ts["r_intruder_0"]

    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=120)
    ax.plot(t, r, lw=1.2, color="C3", label="steel intruder, p = 0.12")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance to the CM (cm)")
    ax.set_title(f"Fig. 1 set-up: N = {scenario.n_beads}, R = 6.9 cm, A = 1.8 cm, 1.2 Hz")
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"{args.out}: distance {r[0]:.2f} cm -> {r[-1]:.2f} cm over {t[-1]:.2f} s")


if __name__ == "__main__":
    main()
