# Seed sec. 4.1, Fig. 14: a 0.35 kg can (too heavy for the fingertip styles, eq. 4) on a low
# table -> four-finger envelope grasp, reached by squatting (the virtual shoulder-height joint).
name: can_heavy
robot: talos_hdh
object: {name: can_350ml, mass: 0.35, xy: [0.45, -0.25], max_regions: 1}
environment: {kind: table, height: 0.65, distance: 0.3}
method: ellipsoid
# the seed's own test, eq. (9)-(10) (one ellipsoid per contact, alpha = 1/sqrt 2 as in the
# authors' code); a grasp is accepted only if the exact socp test agrees
options: {ellipsoid: {variant: one, threshold: 0.01}}
planner: {accept: exact}
expect: {style: envelope4, fallback: squat}
