# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 38_ring_table057
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/38_ring.stl, mass: 0.03, xy: [0.508, -0.087], yaw: 0.339, max_regions: 1}
environment: {kind: table, height: 0.574, distance: 0.336}
method: ellipsoid
