# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 23_prism3_table048
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/23_prism3.obj, mass: 0.334, xy: [0.544, -0.055], yaw: 4.211, max_regions: 1}
environment: {kind: table, height: 0.485, distance: 0.324}
method: ellipsoid
