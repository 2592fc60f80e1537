# Held out (sixteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 20) from the distributions stated in its docstring.
name: 11_prism4_table072
robot: talos_hdh
object: {name: experiments/scenarios/heldout16/meshes/11_prism4.stl, mass: 0.166, xy: [0.416, -0.089], yaw: 5.581, max_regions: 1}
environment: {kind: table, height: 0.717, distance: 0.303}
method: ellipsoid
