# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 31_ring_table079
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/31_ring.obj, mass: 0.03, xy: [0.451, -0.271], yaw: 1.851, max_regions: 1}
environment: {kind: table, height: 0.794, distance: 0.282}
method: ellipsoid
