# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: pear_table108
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/pear.stl, mass: 0.18, xy: [0.42, -0.22], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 1.08, distance: 0.3}
method: ellipsoid
