# Held out (ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 9) from the distributions stated in its docstring.
name: 11_ring_table043
robot: talos_hdh
object: {name: experiments/scenarios/heldout9/meshes/11_ring.stl, mass: 0.115, xy: [0.455, -0.223], yaw: 1.127, max_regions: 1}
environment: {kind: table, height: 0.434, distance: 0.34}
method: ellipsoid
