"""graspbench.planner (under construction)."""
