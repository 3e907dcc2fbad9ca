"""tiltwing: plan, simulate and evaluate tiltwing VTOL transitions from Python.

The work is done by the C++ core (the same code as the ``tiltwing`` command); see docs/python.md.
"""

from ._tiltwing import (
    Batch,
    ModelError,
    OutputError,
    Plan,
    PlanFileError,
    PlanningError,
    PluginError,
    RenderError,
    Scenario,
    ScenarioError,
    SimLog,
    SimResult,
    SimulationError,
    Simulator,
    batch,
    figures,
    load_scenario,
    parse_scenario,
    plan,
    read_plan,
    render,
    simulate,
)

__all__ = [
    "Batch",
    "ModelError",
    "OutputError",
    "Plan",
    "PlanFileError",
    "PlanningError",
    "PluginError",
    "RenderError",
    "Scenario",
    "ScenarioError",
    "SimLog",
    "SimResult",
    "SimulationError",
    "Simulator",
    "batch",
    "figures",
    "load_scenario",
    "parse_scenario",
    "plan",
    "read_plan",
    "render",
    "simulate",
]
