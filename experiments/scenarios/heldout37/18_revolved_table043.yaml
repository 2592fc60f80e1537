# Held out (thirty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 41) from the distributions stated in its docstring.
name: 18_revolved_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout37/meshes/18_revolved.stl, mass: 0.07, xy: [0.471, -0.138], yaw: 3.335, max_regions: 3}
environment: {kind: table, height: 0.433, distance: 0.281}
method: ellipsoid
