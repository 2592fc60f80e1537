# The seventh held-out set: 40 scenes drawn at random by make_heldout4.py (seed 7) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout7/planner_heldout7.yaml
name: planner_heldout7
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_table098.yaml
    - 01_roll_shelf113.yaml
    - 02_revolved_table094.yaml
    - 03_prism8_shelf053.yaml
    - 04_capsule_lying_shelf082.yaml
    - 05_capsule_table076.yaml
    - 06_ring_table042.yaml
    - 07_can_table078.yaml
    - 08_ring_shelf046.yaml
    - 09_ring_shelf071.yaml
    - 10_ring_shelf106.yaml
    - 11_ring_table083.yaml
    - 12_ring_table048.yaml
    - 13_can_table044.yaml
    - 14_capsule_lying_table099.yaml
    - 15_ring_table047.yaml
    - 16_capsule_lying_shelf054.yaml
    - 17_box_shelf044.yaml
    - 18_prism8_table071.yaml
    - 19_sphere_table070.yaml
    - 20_ring_table062.yaml
    - 21_prism3_table079.yaml
    - 22_sphere_table094.yaml
    - 23_can_table054.yaml
    - 24_can_shelf086.yaml
    - 25_box_shelf064.yaml
    - 26_ring_shelf059.yaml
    - 27_revolved_shelf059.yaml
    - 28_box_table052.yaml
    - 29_ring_table053.yaml
    - 30_ellipsoid_shelf116.yaml
    - 31_box_shelf063.yaml
    - 32_revolved_table104.yaml
    - 33_roll_table101.yaml
    - 34_ring_table053.yaml
    - 35_ellipsoid_table084.yaml
    - 36_box_shelf044.yaml
    - 37_capsule_table109.yaml
    - 38_ellipsoid_shelf109.yaml
    - 39_sphere_table072.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout7
