# Held out (thirty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 43) from the distributions stated in its docstring.
name: 23_ring_table097
robot: talos_hdh
object: {name: experiments/scenarios/heldout39/meshes/23_ring.obj, mass: 0.03, xy: [0.529, -0.05], yaw: 3.204, max_regions: 1}
environment: {kind: table, height: 0.972, distance: 0.309}
method: ellipsoid
