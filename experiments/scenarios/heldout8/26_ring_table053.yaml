# Held out (eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 8) from the distributions stated in its docstring.
name: 26_ring_table053
robot: talos_hdh
object: {name: experiments/scenarios/heldout8/meshes/26_ring.obj, mass: 0.03, xy: [0.437, -0.164], yaw: 5.322, max_regions: 1}
environment: {kind: table, height: 0.533, distance: 0.33}
method: ellipsoid
