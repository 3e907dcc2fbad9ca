#!/usr/bin/python3
"""Plan a short transition, fly it with a controller written in Python (and with the built-in TVLQR, for
comparison), and plot both flights against the plan into a PNG.

    /usr/bin/python3 examples/custom_controller.py [SCENARIO] [--out DIR]

After scripts/build.sh, `import tiltwing` works without PYTHONPATH (docs/python.md); without that set-up,
run it with PYTHONPATH=build/python. The other examples (examples/python/) import pd_controller, fly and
plot_flights from here.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import tiltwing  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_SCENARIO = ROOT / "scenarios" / "forward_ci.yaml"


def pd_controller(t, state, ref):
    """The controller: (t, state, reference) -> (T, M), called at the scenario's control rate (100 Hz).

    The plan's thrust and torque fed forward, plus PD feedback on the altitude error (thrust) and on the
    tiltwing-angle error (torque). SI units, angles in radians; the keys are listed in docs/python.md.
    """
    thrust = ref["T"] + 300 * (ref["alt"] - state["alt"]) + 600 * (ref["vz"] - state["vz"])
    torque = ref["M"] + 500 * (ref["iw"] - state["iw"]) + 300 * (ref["iw_rate"] - state["iw_rate"])
    return thrust, torque


def fly(scenario, plan, controller=pd_controller):
    """The plan flown by `controller` and by the built-in TVLQR: {name: SimResult}, printing a line each."""
    flights = {
        "python PD": tiltwing.simulate(scenario, plan, controller=controller),
        "tvlqr": tiltwing.simulate(scenario, plan, controller="tvlqr"),
    }
    for name, flight in flights.items():
        print(f"{name}: {flight.status}, max altitude deviation {flight.metrics['max_alt_dev_m']:.3f} m, "
              f"max speed error {flight.metrics['max_speed_err_mps']:.3f} m/s")
    return flights


def plot_flights(flights, plan, path):
    """Altitude error, airspeed and thrust of each flight (and the plan's), one panel each, into `path`."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for name, flight in flights.items():
        log = flight.log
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
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=str(DEFAULT_SCENARIO),
                        help="default: scenarios/forward_ci.yaml, a short forward transition")
    parser.add_argument("--out", default="out/custom_controller", help="folder of the plot")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    scenario = tiltwing.load_scenario(args.scenario)
    plan = tiltwing.plan(scenario)
    print(f"plan: {len(plan)} points, {plan.t[-1]:.1f} s, status {plan.summary['status']}")
    flights = fly(scenario, plan)
    path = out / "custom_controller.png"
    plot_flights(flights, plan, path)
    print(f"wrote {path.resolve()}")
    return 0 if all(f.ok for f in flights.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
