# Held out (twenty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 33) from the distributions stated in its docstring.
name: 09_prism6_table082
robot: talos_hdh
object: {name: experiments/scenarios/heldout29/meshes/09_prism6.stl, mass: 0.157, xy: [0.489, -0.262], yaw: 4.395, max_regions: 1}
environment: {kind: table, height: 0.818, distance: 0.288}
method: ellipsoid
