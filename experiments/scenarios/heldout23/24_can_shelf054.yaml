# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 24_can_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/24_can.obj, mass: 0.135, xy: [0.443, -0.073], yaw: 0.242, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.542, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.324}
method: ellipsoid
