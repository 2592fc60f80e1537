# A user mesh (a hexagonal pencil box, OBJ) on a 0.85 m table.
name: hex_table085
robot: talos_hdh
object: {name: experiments/scenarios/meshes/hex_prism.obj, mass: 0.15, xy: [0.45, -0.25], yaw: 0.0, max_regions: 1}
environment: {kind: table, height: 0.85, distance: 0.3}
method: ellipsoid
