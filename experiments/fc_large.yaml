# The fast checks on 20,000 seeded random grasps: rates with intervals a few hundred cases cannot
# give (a "0.0 %" FP rate from 300 cases only says "below 1.3 %"; from 20,000, below 0.02 %).
# Same runner, same random grasps as fc_compare's first part (primitives and meshes, m = 2..8,
# mu 0.2/0.5/1.0, point and soft fingers), another seed.
# Run: graspbench run experiments/fc_large.yaml        (into runs/fc_large/; see docs/harness.md)
name: fc_large
seed: 2027
dataset:
  kind: random
  n: 20000
  m: [2, 3, 4, 5, 6, 7, 8]
  mu: [0.2, 0.5, 1.0]
  models: [point, soft]
  shapes: [sphere, box, cylinder, capsule, torus, annulus, icosphere, cone]
methods:
  - {name: socp}
  - {name: ellipsoid, variant: one}
  - {name: ellipsoid, variant: two}    # the authors' plugin
  - {name: lp}
  - {name: ray_shooting}
  - {name: cascade, optional: true}    # skipped where it is not installed
ground_truth:
  exact_epsilon: false     # socp labels only (borst's epsilon would cost ~8 ms a case)
timing:                    # the point here is the rates: one timed call per row, no warm call
  repeats: 1               # (times of first calls; fc_compare has the warm, repeated ones)
  warm: false
  budget: 0.05
executor:
  kind: processes          # labelling in 2 worker processes; timing stays sequential
  workers: 2
  chunk: 500
output:
  checkpoint_seconds: 60   # the whole table is rewritten at each checkpoint: not too often
  checkpoint_rows: 100000
