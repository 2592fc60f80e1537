"""graspbench.robots (under construction)."""
