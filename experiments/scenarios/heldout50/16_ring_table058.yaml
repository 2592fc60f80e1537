# Held out (fiftieth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 54) from the distributions stated in its docstring.
name: 16_ring_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout50/meshes/16_ring.stl, mass: 0.039, xy: [0.547, -0.254], yaw: 2.125, max_regions: 1}
environment: {kind: table, height: 0.577, distance: 0.376}
method: ellipsoid
