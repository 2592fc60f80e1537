# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 19_can_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/19_can.obj, mass: 0.643, xy: [0.432, -0.06], yaw: 5.32, max_regions: 1}
environment: {kind: table, height: 0.537, distance: 0.287}
method: ellipsoid
