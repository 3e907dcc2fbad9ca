# %% [markdown]
# # tiltwing from Python: a walkthrough
#
# Run cell by cell in an editor that knows `# %%` cells, or whole:
#
#     /usr/bin/python3 examples/python/walkthrough.py
#
# (after scripts/build.sh; else with PYTHONPATH=build/python). It writes its figures to
# `out/python_walkthrough/`; the tracking plot is examples/custom_controller.py's.

# %%
import pathlib
import sys

import numpy as np

import tiltwing

ROOT = pathlib.Path(__file__).resolve().parents[2] if "__file__" in globals() else pathlib.Path.cwd()
sys.path.insert(0, str(ROOT / "examples"))
import custom_controller  # noqa: E402  (the plot; examples/ is not a package)
from custom_controller import plt  # noqa: E402  (matplotlib with the Agg backend)

OUT = pathlib.Path("out/python_walkthrough")
OUT.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## 1. A scenario
# Strict YAML, read by the same code as the `tiltwing` command: a mistake raises `tiltwing.ScenarioError`
# (a `ValueError`) whose message names the file, the line and the key.

# %%
scenario = tiltwing.load_scenario(str(ROOT / "scenarios" / "forward_ci.yaml"))
print(scenario, scenario.boundary, scenario.controller, scenario.control_rate_hz)
try:
    tiltwing.parse_scenario("aircraft: x.xml\nbogus: 1\n", "inline.yaml")
except tiltwing.ScenarioError as e:
    print("ScenarioError:", e)

# %% [markdown]
# ## 2. A plan
# The columns are read-only NumPy views of the plan (SI units, radians); `summary` is the planner object
# of `summary.json`.

# %%
plan = tiltwing.plan(scenario)
print(len(plan), "points;", {k: plan.summary[k] for k in ("status", "objective", "duration_s")})
fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
axes[0].plot(plan.t, plan.v)
axes[0].set_ylabel("V [m/s]")
axes[1].plot(plan.t, np.degrees(plan.iw), label="i_w")
axes[1].plot(plan.t, np.degrees(plan.gamma), label="gamma")
axes[1].set_ylabel("[deg]")
axes[1].set_xlabel("t [s]")
axes[1].legend()
fig.savefig(OUT / "plan.png", dpi=100)

# %% [markdown]
# ## 3. A controller in Python
# Any callable `(t, state, reference) -> (T, M)`, called at the control rate. Here the plan's inputs
# fed forward, with a PD law on the altitude and on the tiltwing angle whose altitude gain is scheduled
# on the speed (the wing carries more of the weight as V grows).

# %%
def scheduled_pd(t, state, ref):
    kp_alt = 300 + 5 * ref["V"]
    thrust = ref["T"] + kp_alt * (ref["alt"] - state["alt"]) + 600 * (ref["vz"] - state["vz"])
    torque = ref["M"] + 500 * (ref["iw"] - state["iw"]) + 300 * (ref["iw_rate"] - state["iw_rate"])
    return thrust, torque


mine = tiltwing.simulate(scenario, plan, controller=scheduled_pd)
builtin = tiltwing.simulate(scenario, plan, controller="tvlqr")
for name, r in (("scheduled PD", mine), ("tvlqr", builtin)):
    print(f"{name}: {r.status}, max alt dev {r.metrics['max_alt_dev_m']:.3f} m, "
          f"max speed err {r.metrics['max_speed_err_mps']:.3f} m/s")

# %% [markdown]
# ## 4. Step by step
# `Simulator` follows the reset/step convention of Gymnasium environments: `reset(seed)` returns
# `(state, info)`, `step(T, M)` holds the command for one control period and returns
# `(state, reward, terminated, truncated, info)`; the reward is minus the distance to the planned position.

# %%
sim = tiltwing.Simulator(scenario, plan)
state, info = sim.reset(seed=1)
rewards = []
done = False
while not done:
    state, reward, terminated, truncated, info = sim.step(*scheduled_pd(state["t"], state, info["reference"]))
    rewards.append(reward)
    done = terminated or truncated
print("stepped flight:", info["status"], f"{len(rewards)} steps, sum of rewards {sum(rewards):.2f} m")
assert np.array_equal(sim.result.log.alt, mine.log.alt)  # the same flight as simulate() flew

# %%
custom_controller.plot_flights({"scheduled PD": mine, "tvlqr": builtin}, plan, OUT / "tracking.png")
print("figures in", OUT)
