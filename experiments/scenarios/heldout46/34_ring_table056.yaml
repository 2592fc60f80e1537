# Held out (forty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 50) from the distributions stated in its docstring.
name: 34_ring_table056
robot: talos_hdh
object: {name: experiments/scenarios/heldout46/meshes/34_ring.obj, mass: 0.03, xy: [0.516, 0.078], yaw: 2.292, max_regions: 1}
environment: {kind: table, height: 0.56, distance: 0.317}
method: ellipsoid
