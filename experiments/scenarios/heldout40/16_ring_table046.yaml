# Held out (fortieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 44) from the distributions stated in its docstring.
name: 16_ring_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout40/meshes/16_ring.obj, mass: 0.047, xy: [0.527, 0.105], yaw: 4.854, max_regions: 1}
environment: {kind: table, height: 0.462, distance: 0.341}
method: ellipsoid
