# Seed sec. 4.1, Fig. 13: the same can at waist height -> three-finger fingertip grasp of the top.
name: can_waist
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.25], max_regions: 1}
environment: {kind: table, height: 0.75, distance: 0.3}
method: ellipsoid
# the seed's own test, eq. (9)-(10) (one ellipsoid per contact, alpha = 1/sqrt 2 as in the
# authors' code); a grasp is accepted only if the exact socp test agrees
options: {ellipsoid: {variant: one, threshold: 0.01}}
planner: {accept: exact}
expect: {style: fingertip3, fallback: arm}
