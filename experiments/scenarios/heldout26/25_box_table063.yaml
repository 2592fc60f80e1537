# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 25_box_table063
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/25_box.obj, mass: 0.695, xy: [0.444, -0.068], yaw: 0.34, max_regions: 1}
environment: {kind: table, height: 0.628, distance: 0.308}
method: ellipsoid
