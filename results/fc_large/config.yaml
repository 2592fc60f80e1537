# effective config of experiments/fc_large.yaml (graspbench 0.1.0); installed methods: borst, cascade, ellipsoid, l1_hull, linf_hull, lmi, lp, qp_distance, ray_shooting, socp
name: fc_large
seed: 2027
dataset:
  kind: random
  n: 20000
  shapes:
  - sphere
  - box
  - cylinder
  - capsule
  - torus
  - annulus
  - icosphere
  - cone
  m:
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  - 8
  mu:
  - 0.2
  - 0.5
  - 1.0
  models:
  - point
  - soft
  torsional_friction: 0.005
  size: 0.05
methods:
- name: socp
  tol: 1.0e-08
  max_iter: 100
- name: ellipsoid
  alpha: 0.7071067811865475
  tangential: 0.7071067811865475
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.7071067811865475
  tangential: 0.7071067811865475
  fmax: null
  threshold: 0.0
  wrench: null
  variant: two
  rule: all
- name: lp
  edges: 8
- name: ray_shooting
  edges: 8
  t_max: 1000000000.0
- name: cascade
  tol: 1.0e-08
  max_iter: 100
ground_truth:
  options: {}
  exact_epsilon: false
  epsilon_norms:
  - l1
  - linf
timing:
  repeats: 1
  budget: 0.05
  warm: false
  time_limit: 10.0
  shift: 1.0e-05
executor:
  kind: processes
  workers: 2
  address: null
  chunk: 500
output:
  dir: runs/fc_large
  checkpoint_seconds: 60.0
  checkpoint_rows: 100000
  parquet: true
  figures: true
