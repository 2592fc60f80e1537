# Accuracy and time of the polyhedral checks versus the number of cone edges k = 3..32.
# Run: graspbench run experiments/cones_sweep.yaml   (l1_hull at k = 32 dominates the time)
name: cones_sweep
seed: 7
dataset:
  kind: mixture
  parts:
    - {kind: random, n: 60, m: [3, 4, 5, 6], mu: [0.2, 0.5, 1.0]}
    - {kind: boundary, n: 10, deltas: [0.05], m: [3, 4, 5]}
methods:
  - {name: socp}
  - {name: l1_hull, edges: [3, 4, 5, 6, 8, 12, 16, 24, 32], optional: true}
  - {name: lp, edges: [3, 4, 5, 6, 8, 12, 16, 24, 32], optional: true}
  - {name: ray_shooting, edges: [3, 4, 5, 6, 8, 12, 16, 24, 32], optional: true}
  - {name: qp_distance, edges: [3, 4, 6, 8, 16, 32], optional: true}
  - {name: linf_hull, edges: [3, 4, 5, 6], max_contacts: 3, optional: true}
timing: {repeats: 3, budget: 0.05}
executor: {kind: processes}
# output: runs/cones_sweep/ by default (git ignores runs/); --output results/cones_sweep writes the
# committed folder instead
