# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 15_ring_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/15_ring.stl, mass: 0.139, xy: [0.463, -0.184], yaw: 3.387, max_regions: 1}
environment: {kind: table, height: 0.841, distance: 0.322}
method: ellipsoid
