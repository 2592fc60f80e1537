# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 27_box_table055
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/27_box.stl, mass: 0.258, xy: [0.501, -0.169], yaw: 1.511, max_regions: 1}
environment: {kind: table, height: 0.548, distance: 0.376}
method: ellipsoid
