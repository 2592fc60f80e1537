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
# the seed's styles find no grasp (envelope4's three fingers do not all reach the waist, nor fit
# on the 50 mm top); the planner's second round takes envelope3 (docs/planner.md)
expect: {regions: 3, style: envelope3, fallback: arm}
