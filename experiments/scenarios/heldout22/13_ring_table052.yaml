# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 13_ring_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/13_ring.stl, mass: 0.052, xy: [0.483, -0.045], yaw: 1.494, max_regions: 1}
environment: {kind: table, height: 0.523, distance: 0.349}
method: ellipsoid
