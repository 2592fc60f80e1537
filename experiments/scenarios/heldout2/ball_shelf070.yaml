# Held out (second set): written before any result of it was seen; judged on, never tuned on.
name: ball_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout2/meshes/ball.stl, mass: 0.1, xy: [0.52, -0.12], yaw: 0.0, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.7, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
