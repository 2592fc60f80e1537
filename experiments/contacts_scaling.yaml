# How each check's time grows with the number of contacts m = 2..8. The L-inf hull grows as
# (k+1)^m points: at k = 4 it is refused (ProblemTooLarge) above its max_points guard.
# Run: graspbench run experiments/contacts_scaling.yaml
name: contacts_scaling
seed: 11
dataset:
  kind: mixture
  parts:
    - {kind: random, n: 10, m: [2], models: [point, soft]}
    - {kind: random, n: 10, m: [3], models: [point, soft]}
    - {kind: random, n: 10, m: [4], models: [point, soft]}
    - {kind: random, n: 10, m: [5], models: [point, soft]}
    - {kind: random, n: 10, m: [6], models: [point, soft]}
    - {kind: random, n: 10, m: [7], models: [point, soft]}
    - {kind: random, n: 10, m: [8], models: [point, soft]}
methods:
  - {name: linf_hull, edges: [3, 4]}
  - {name: all}
timing: {repeats: 5, budget: 0.05}
executor: {kind: processes}
# output: runs/contacts_scaling/ by default (git ignores runs/); --output results/contacts_scaling writes the
# committed folder instead
