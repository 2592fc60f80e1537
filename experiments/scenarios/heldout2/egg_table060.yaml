# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: egg_table060
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/egg.stl, mass: 0.06, xy: [0.46, -0.18], yaw: 0.7, max_regions: 1}
environment: {kind: table, height: 0.6, distance: 0.3}
method: ellipsoid
