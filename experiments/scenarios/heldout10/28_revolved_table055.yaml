# Held out (tenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 12) from the distributions stated in its docstring.
name: 28_revolved_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout10/meshes/28_revolved.stl, mass: 0.434, xy: [0.487, 0.029], yaw: 5.612, max_regions: 3}
environment: {kind: table, height: 0.549, distance: 0.325}
method: ellipsoid
