# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: ring_table062
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/ring.stl, mass: 0.1, xy: [0.46, -0.2], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.62, distance: 0.3}
method: ellipsoid
