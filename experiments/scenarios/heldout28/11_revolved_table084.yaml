# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 11_revolved_table084
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/11_revolved.obj, mass: 0.69, xy: [0.521, 0.017], yaw: 0.392, max_regions: 3}
environment: {kind: table, height: 0.838, distance: 0.332}
method: ellipsoid
