# Held out (third set): written before any result of it was seen; judged on, never tuned on.
name: penta_table046
robot: talos_hdh
object: {name: experiments/scenarios/heldout3/meshes/penta.stl, mass: 0.25, xy: [0.44, -0.28], yaw: 0.4, max_regions: 1}
environment: {kind: table, height: 0.46, distance: 0.3}
method: ellipsoid
