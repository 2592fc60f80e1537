# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 11_box_table093
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/11_box.stl, mass: 0.267, xy: [0.5, -0.189], yaw: 6.125, max_regions: 1}
environment: {kind: table, height: 0.927, distance: 0.347}
method: ellipsoid
