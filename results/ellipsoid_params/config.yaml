# effective config of experiments/ellipsoid_params.yaml (graspbench 0.1.0); installed methods: borst, cascade, ellipsoid, l1_hull, linf_hull, lmi, lp, qp_distance, ray_shooting, socp
name: ellipsoid_params
seed: 3
dataset:
  kind: mixture
  parts:
  - kind: random
    n: 300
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
    n: 40
    deltas:
    - 0.05
    - 0.2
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
- name: socp
  tol: 1.0e-08
  max_iter: 100
- name: ellipsoid
  alpha: 0.2
  tangential: 0.5
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.2
  tangential: 0.7071067811865476
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.2
  tangential: 1.0
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.3
  tangential: 0.5
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.3
  tangential: 0.7071067811865476
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.3
  tangential: 1.0
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.5
  tangential: 0.5
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.5
  tangential: 0.7071067811865476
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.5
  tangential: 1.0
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.7071067811865476
  tangential: 0.5
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.7071067811865476
  tangential: 0.7071067811865476
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 0.7071067811865476
  tangential: 1.0
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 1.0
  tangential: 0.5
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 1.0
  tangential: 0.7071067811865476
  fmax: null
  threshold: 0.0
  wrench: null
  variant: one
  rule: all
- name: ellipsoid
  alpha: 1.0
  tangential: 1.0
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
ground_truth:
  options: {}
  exact_epsilon: false
  epsilon_norms:
  - l1
  - linf
timing:
  repeats: 3
  budget: 0.25
  time_limit: 10.0
  shift: 1.0e-05
executor:
  kind: local
  workers: 2
  address: null
  chunk: 25
output:
  dir: results/ellipsoid_params
  checkpoint_seconds: 5.0
  checkpoint_rows: 200
  parquet: true
  figures: true
