# Seed sec. 3.1, Fig. 6: a vase split into three regions (belly, waist, flared top), each with its
# own OCP; faces between regions and the face on the table are not offered to the palm.
name: vase
robot: talos_hdh
object: {name: vase, mass: 0.6, xy: [0.45, -0.25], max_regions: 3}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
# the seed's own test, eq. (9)-(10) (one ellipsoid per contact, alpha = 1/sqrt 2 as in the
# authors' code); a grasp is accepted only if the exact socp test agrees
options: {ellipsoid: {variant: one, threshold: 0.01}}
planner: {accept: exact}
expect: {regions: 3}
