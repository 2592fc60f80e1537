# Seed sec. 4.2, Fig. 17: a PET bottle on a low fridge shelf. The arm alone (and the waist) find
# no posture; lowering the shoulder (the squat's virtual joint) finds one.
name: fridge_bottle
robot: talos_hdh
object: {name: pet_bottle, mass: 0.5, xy: [0.55, -0.12], max_regions: 3}
environment: {kind: fridge, shelf_height: 0.6, distance: 0.35, clearance: 0.3, depth: 0.45, width: 0.6}
method: ellipsoid
# the seed's own test, eq. (9)-(10) (one ellipsoid per contact, alpha = 1/sqrt 2 as in the
# authors' code); a grasp is accepted only if the exact socp test agrees
options: {ellipsoid: {variant: one, threshold: 0.01}}
planner: {accept: exact}
expect: {style: envelope4, fallback: squat}
