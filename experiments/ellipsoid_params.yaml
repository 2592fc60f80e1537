# The seed's ellipsoidal approximation (eq. 9-10): normal semi-axis alpha and tangential factor
# c_t swept, against the exact test. Shows the false-positive / false-negative trade-off.
# Run: graspbench run experiments/ellipsoid_params.yaml   (writes runs/ellipsoid_params/)
# The committed reference: graspbench run experiments/ellipsoid_params.yaml --output results/ellipsoid_params --rerun
name: ellipsoid_params
seed: 3
dataset:
  kind: mixture
  parts:
    - {kind: random, n: 300, m: [3, 4, 5, 6, 7, 8]}
    - {kind: boundary, n: 40, deltas: [0.05, 0.2]}
methods:
  - {name: socp}
  - {name: ellipsoid, alpha: [0.2, 0.3, 0.5, 0.7071067811865476, 1.0], tangential: [0.5, 0.7071067811865476, 1.0]}
  - {name: ellipsoid, variant: two, rule: [all, any]}   # the plugin as written; the union reading
ground_truth: {exact_epsilon: false}
timing: {repeats: 3}
