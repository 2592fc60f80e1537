# Held out (forty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 52) from the distributions stated in its docstring.
name: 02_prism3_table089
robot: talos_hdh
object: {name: experiments/scenarios/heldout48/meshes/02_prism3.obj, mass: 0.146, xy: [0.533, 0.144], yaw: 3.379, max_regions: 1}
environment: {kind: table, height: 0.894, distance: 0.284}
method: ellipsoid
