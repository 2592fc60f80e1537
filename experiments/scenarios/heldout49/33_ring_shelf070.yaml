# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 33_ring_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/33_ring.stl, mass: 0.03, xy: [0.5, -0.107], yaw: 2.439, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.696, depth: 0.45, width: 0.6, clearance: 0.302, distance: 0.324}
method: ellipsoid
