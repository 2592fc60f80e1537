# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 32_prism6_table081
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/32_prism6.stl, mass: 0.182, xy: [0.516, -0.156], yaw: 5.297, max_regions: 1}
environment: {kind: table, height: 0.812, distance: 0.321}
method: ellipsoid
