# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 02_box_table054
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/02_box.obj, mass: 0.309, xy: [0.448, 0.029], yaw: 1.453, max_regions: 1}
environment: {kind: table, height: 0.537, distance: 0.307}
method: ellipsoid
