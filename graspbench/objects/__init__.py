"""graspbench.objects (under construction)."""
