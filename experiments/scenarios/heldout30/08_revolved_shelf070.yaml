# Held out (thirtieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 34) from the distributions stated in its docstring.
name: 08_revolved_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout30/meshes/08_revolved.stl, mass: 0.495, xy: [0.533, 0.058], yaw: 4.93, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.703, depth: 0.45, width: 0.6, clearance: 0.316, distance: 0.284}
method: ellipsoid
