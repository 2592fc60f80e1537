# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 00_sphere_shelf099
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/00_sphere.stl, mass: 0.063, xy: [0.536, 0.056], yaw: 0.966, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.986, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.329}
method: ellipsoid
