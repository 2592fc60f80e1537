# Held out (twenty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 28) from the distributions stated in its docstring.
name: 06_can_table069
robot: talos_hdh
object: {name: experiments/scenarios/heldout24/meshes/06_can.stl, mass: 0.194, xy: [0.547, -0.064], yaw: 0.706, max_regions: 1}
environment: {kind: table, height: 0.693, distance: 0.36}
method: ellipsoid
