# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 24_ring_shelf040
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/24_ring.stl, mass: 0.073, xy: [0.449, -0.031], yaw: 4.771, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.405, depth: 0.45, width: 0.6, clearance: 0.315, distance: 0.307}
method: ellipsoid
