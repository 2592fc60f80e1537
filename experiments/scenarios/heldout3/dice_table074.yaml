# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: dice_table074
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/dice.stl, mass: 0.05, xy: [0.5, -0.3], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.74, distance: 0.3}
method: ellipsoid
