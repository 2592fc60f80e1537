# Seed sec. 4.1, Fig. 12: a 0.15 kg can at breast height -> four-finger fingertip grasp of the side.
name: can_breast
robot: talos_hdh
object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.25], max_regions: 1}
environment: {kind: table, height: 1.0, distance: 0.3}
method: ellipsoid
# the seed's own test, eq. (9)-(10) (one ellipsoid per contact, alpha = 1/sqrt 2 as in the
# authors' code); a grasp is accepted only if the exact socp test agrees
options: {ellipsoid: {variant: one, threshold: 0.01}}
planner: {accept: exact}
expect: {style: fingertip4, fallback: arm}
