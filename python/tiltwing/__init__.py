"""tiltwing: plan, simulate and evaluate tiltwing VTOL transitions from Python.

The work is done by the C++ core (the same code as the ``tiltwing`` command); see docs/python.md.
"""

from ._tiltwing import (
    ModelError,
    OutputError,
    Plan,
    PlanFileError,
    PlanningError,
    PluginError,
    Scenario,
    ScenarioError,
    SimLog,
    SimResult,
    SimulationError,
    Simulator,
    load_scenario,
    parse_scenario,
    plan,
    read_plan,
    simulate,
)

__all__ = [
    "ModelError",
    "OutputError",
    "Plan",
    "PlanFileError",
    "PlanningError",
    "PluginError",
    "Scenario",
    "ScenarioError",
    "SimLog",
    "SimResult",
    "SimulationError",
    "Simulator",
    "load_scenario",
    "parse_scenario",
    "plan",
    "read_plan",
    "simulate",
]
