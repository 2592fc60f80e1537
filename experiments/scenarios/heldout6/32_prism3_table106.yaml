# Held out (sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 6) from the distributions stated in its docstring.
name: 32_prism3_table106
robot: talos_hdh
object: {name: experiments/scenarios/heldout6/meshes/32_prism3.stl, mass: 0.091, xy: [0.487, -0.153], yaw: 0.776, max_regions: 1}
environment: {kind: table, height: 1.057, distance: 0.371}
method: ellipsoid
