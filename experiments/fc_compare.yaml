# Which force-closure check should I trust, and what does it cost?
# Every installed check on random grasps (primitives and meshes, m = 2..8, mu 0.2/0.5/1.0, point
# and soft fingers) and on hard cases just either side of the exact boundary in mu.
# Run: graspbench run experiments/fc_compare.yaml   (about 5 minutes on a 2-core machine)
name: fc_compare
seed: 2026
dataset:
  kind: mixture
  parts:
    - kind: random
      n: 240
      m: [2, 3, 4, 5, 6, 7, 8]
      mu: [0.2, 0.5, 1.0]
      models: [point, soft]
      shapes: [sphere, box, cylinder, capsule, torus, annulus, icosphere, cone]
    - kind: boundary
      n: 30
      deltas: [0.05]
      m: [3, 4, 5, 6]
methods:
  # the L-inf hull is a Minkowski sum of (k+1)^m points: 4 edges, at most 3 contacts (125 points;
  # m = 4 costs 0.6 s a call, m = 5 about 4 s: see contacts_scaling.yaml)
  - {name: linf_hull, edges: 4, max_contacts: 3}
  - {name: l1_hull, edges: [4, 8]}
  - {name: lp, edges: [4, 8, 16]}
  # the seed's eq. (10), one ellipsoid per contact, at the authors' alpha (1/sqrt 2, the default)
  # and at 0.5; the authors' plugin (two ellipsoids per contact) as written (rule: all) and the
  # union reading of "multiple ellipsoids" (rule: any) side by side
  - {name: ellipsoid, variant: one, alpha: [0.5, 0.7071067811865476]}
  - {name: ellipsoid, variant: two, rule: [all, any]}
  - {name: all}            # every other installed check, with its defaults
ground_truth:
  exact_epsilon: auto      # exact-cone epsilon from borst when it is installed
  epsilon_norms: [l1]      # (L-inf too costs about 1 s a case)
timing:
  repeats: 3
  budget: 0.05             # a warm call slower than 50 ms is not repeated
executor:
  kind: processes          # labelling in 2 worker processes; timing stays sequential
  workers: 2
# output: runs/fc_compare/ by default (git ignores runs/); --output results/fc_compare writes the
# committed folder instead
