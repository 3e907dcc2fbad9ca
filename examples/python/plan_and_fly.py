"""Plan a transition, fly it with a controller written in Python and with the built-in TVLQR, and plot both.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_and_fly.py [SCENARIO] [--out DIR]
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt
import numpy as np

import tiltwing

ROOT = pathlib.Path(__file__).resolve().parents[2]


def pd_controller(t, state, ref):
    """The plan's thrust and torque fed forward, PD on the altitude and tiltwing-angle errors."""
    thrust = ref["T"] + 300 * (ref["alt"] - state["alt"]) + 600 * (ref["vz"] - state["vz"])
    torque = ref["M"] + 500 * (ref["iw"] - state["iw"]) + 300 * (ref["iw_rate"] - state["iw_rate"])
    return thrust, torque


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=str(ROOT / "scenarios" / "forward_ci.yaml"))
    parser.add_argument("--out", default="out/python_example")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    scenario = tiltwing.load_scenario(args.scenario)
    plan = tiltwing.plan(scenario)
    print(f"plan: {len(plan)} points, {plan.t[-1]:.1f} s, status {plan.summary['status']}")

    flights = {
        "python PD": tiltwing.simulate(scenario, plan, controller=pd_controller),
        "tvlqr": tiltwing.simulate(scenario, plan, controller="tvlqr"),
    }
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for name, flight in flights.items():
        log = flight.log
        print(f"{name}: {flight.status}, max altitude deviation {flight.metrics['max_alt_dev_m']:.3f} m")
        axes[0].plot(log.t, log.alt - log.alt_ref, label=name)
        axes[1].plot(log.t, log.v, label=name)
        axes[2].plot(log.t, log.thrust, label=name)
    axes[1].plot(plan.t, plan.v, "k--", label="plan")
    axes[2].plot(plan.t, plan.thrust, "k--", label="plan")
    axes[0].set_ylabel("alt - alt_ref [m]")
    axes[1].set_ylabel("V [m/s]")
    axes[2].set_ylabel("T [N]")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "tracking.png", dpi=100)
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
