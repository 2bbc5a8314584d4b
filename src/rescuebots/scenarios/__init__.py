"""Scenario generation and the shipped suites (``paper50``, ``smoke``, ``cart``)."""

from rescuebots.scenarios.generator import GeneratorConfig, generate_scenario, generate_suite, make_cart
from rescuebots.scenarios.library import Suite, load_named_scenario, load_suite, shipped_suites

__all__ = ["GeneratorConfig", "Suite", "generate_scenario", "generate_suite", "load_named_scenario", "load_suite", "make_cart", "shipped_suites"]
