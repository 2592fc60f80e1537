# Held out (forty-ninth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 53) from the distributions stated in its docstring.
name: 24_capsule_shelf092
robot: talos_hdh
object: {name: experiments/scenarios/heldout49/meshes/24_capsule.obj, mass: 0.182, xy: [0.449, -0.057], yaw: 0.106, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.924, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.367}
method: ellipsoid
