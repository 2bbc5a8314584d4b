"""The model: scenarios, the task graph and its priorities, the cost function and weight sets."""

import rescuebots._jitcache  # noqa: F401 - before anything compiled is imported: the cache folder

from rescuebots.model.cost import TERMS, cost, eq2, eq3, normalisation
from rescuebots.model.io import dump_scenario, load_scenario, save_scenario, scenario_from_data, scenario_schema
from rescuebots.model.scenario import Part, Robot, Scenario
from rescuebots.model.taskgraph import TaskGraph
from rescuebots.model.weights import NAMED, as_mapping, as_vector, load_weights

__all__ = [
    "TERMS", "NAMED", "Part", "Robot", "Scenario", "TaskGraph",
    "as_mapping", "as_vector", "cost", "dump_scenario", "eq2", "eq3", "load_scenario",
    "load_weights", "normalisation", "save_scenario", "scenario_from_data", "scenario_schema",
]
