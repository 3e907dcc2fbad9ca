"""Plan a transition, fly it with the Python PD controller and with the built-in TVLQR, and plot both,
with the plan's angles: examples/custom_controller.py (whose controller and plot this imports) plus a
figure of the plan's tiltwing angle and effective angle of attack.

    /usr/bin/python3 examples/python/plan_and_fly.py [SCENARIO] [--out DIR]
"""

import argparse
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import custom_controller  # noqa: E402  (examples/ is not a package)
import tiltwing  # noqa: E402
from custom_controller import plt  # noqa: E402  (matplotlib with the Agg backend)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=str(custom_controller.DEFAULT_SCENARIO))
    parser.add_argument("--out", default="out/python_example")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    scenario = tiltwing.load_scenario(args.scenario)
    plan = tiltwing.plan(scenario)
    print(f"plan: {len(plan)} points, {plan.t[-1]:.1f} s, status {plan.summary['status']}")
    flights = custom_controller.fly(scenario, plan)
    custom_controller.plot_flights(flights, plan, out / "tracking.png")
    print(f"wrote {out / 'tracking.png'}")

    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(plan.t, np.degrees(plan.iw), label="i_w")
    ax.plot(plan.t, np.degrees(plan.alpha_e), label="alpha_e")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[deg]")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "plan_angles.png", dpi=100)
    print(f"wrote {out / 'plan_angles.png'}")


if __name__ == "__main__":
    main()
