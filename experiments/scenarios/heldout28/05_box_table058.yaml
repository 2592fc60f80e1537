# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 05_box_table058
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/05_box.stl, mass: 0.528, xy: [0.547, -0.056], yaw: 3.678, max_regions: 1}
environment: {kind: table, height: 0.582, distance: 0.292}
method: ellipsoid
