# effective config of experiments/fc_compare.yaml (graspbench 0.1.0); installed methods: borst, cascade, ellipsoid, l1_hull, linf_hull, lmi, lp, qp_distance, ray_shooting, socp
name: fc_compare
seed: 2026
dataset:
  kind: mixture
  parts:
  - kind: random
    n: 240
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
  - kind: boundary
    n: 30
    deltas:
    - 0.05
    shapes:
    - sphere
    - box
    - cylinder
    - capsule
    m:
    - 3
    - 4
    - 5
    - 6
    models:
    - point
    - soft
    mu_max: 2.0
    min_margin: 0.0001
    torsional_friction: 0.005
    size: 0.05
methods:
- name: linf_hull
  edges: 4
  max_points: 7000
  max_contacts: 3
- name: l1_hull
  edges: 4
  max_points: 1000
- name: l1_hull
  edges: 8
  max_points: 1000
- name: lp
  edges: 4
  solver: dense
- name: lp
  edges: 8
  solver: dense
- name: lp
  edges: 16
  solver: dense
- name: ellipsoid
  alpha: 0.5
  tangential: 0.7071067811865475
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.7071067811865476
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
- name: ellipsoid
  alpha: 0.7071067811865475
  tangential: 0.7071067811865475
  fmax: null
  threshold: 0.0
  wrench: null
  variant: two
  rule: any
- name: borst
  norm: l1
  tol: 0.001
  max_iter: 500
  edges: null
  max_time: null
- name: cascade
  tol: 1.0e-08
  max_iter: 100
- name: lmi
  form: direct
  solver: clarabel
  tol: 1.0e-08
  max_iter: 200
- name: qp_distance
  solver: clarabel
  edges: 8
  tol: 1.0e-07
- name: ray_shooting
  edges: 8
  t_max: 1000000000.0
- name: socp
  tol: 1.0e-08
  max_iter: 100
ground_truth:
  options: {}
  exact_epsilon: true
  epsilon_norms:
  - l1
timing:
  repeats: 3
  budget: 0.05
  warm: true
  time_limit: 10.0
  shift: 1.0e-05
executor:
  kind: processes
  workers: 2
  address: null
  chunk: 25
output:
  dir: results/fc_compare
  checkpoint_seconds: 5.0
  checkpoint_rows: 200
  parquet: true
  figures: true
