"""graspbench.harness (under construction)."""
