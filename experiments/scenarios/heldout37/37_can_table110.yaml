# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 37_can_table110
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/37_can.stl, mass: 0.467, xy: [0.533, -0.145], yaw: 5.596, max_regions: 1}
environment: {kind: table, height: 1.098, distance: 0.359}
method: ellipsoid
