# Force-closure checks inside the planner: every installed check plans the same seeded object
# poses (pose 0 is the scenario's own; the others move the object by up to 3 cm and turn it).
# Run: graspbench plan --experiment experiments/planner_methods.yaml   (about 3 minutes)
name: planner_methods
seed: 0
methods: all
options:
  ellipsoid: {variant: one, threshold: 0.01}  # the seed's eq. (9)-(10), as the scenarios use it
  linf_hull: {edges: 4}  # 4^m Minkowski points; 7 envelope contacts exceed its guard
dataset:
  scenarios:
    - scenarios/can_breast.yaml
    - scenarios/can_waist.yaml
    - scenarios/can_heavy.yaml
    - scenarios/fridge_bottle.yaml
    # the vase plans in the second round of styles (envelope3), after the seed's styles' failed
    # attempts (about 220 attempts, 5 s a plan on an idle machine)
    - scenarios/vase.yaml
  poses: 5
  jitter_xy: 0.03
  jitter_yaw: 3.14159
  # each check's own acceptance (the scenarios' `accept: exact` would hide its false accepts)
  set: {planner: {accept: check}}
out: results/planner/planner_methods
