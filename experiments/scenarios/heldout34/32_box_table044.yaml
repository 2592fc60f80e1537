# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 32_box_table044
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/32_box.obj, mass: 0.322, xy: [0.486, 0.119], yaw: 5.985, max_regions: 1}
environment: {kind: table, height: 0.435, distance: 0.283}
method: ellipsoid
