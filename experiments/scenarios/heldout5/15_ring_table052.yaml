# Held out (fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 5) from the distributions stated in its docstring.
name: 15_ring_table052
robot: talos_hdh
object: {name: experiments/scenarios/heldout5/meshes/15_ring.obj, mass: 0.122, xy: [0.469, -0.083], yaw: 3.72, max_regions: 1}
environment: {kind: table, height: 0.525, distance: 0.307}
method: ellipsoid
