# The sixteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 20) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout16/planner_heldout16.yaml
name: planner_heldout16
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_table109.yaml
    - 01_box_table052.yaml
    - 02_ring_table108.yaml
    - 03_ellipsoid_table110.yaml
    - 04_sphere_shelf080.yaml
    - 05_roll_table041.yaml
    - 06_ellipsoid_shelf114.yaml
    - 07_box_table100.yaml
    - 08_ellipsoid_shelf042.yaml
    - 09_ring_table087.yaml
    - 10_roll_shelf044.yaml
    - 11_prism4_table072.yaml
    - 12_sphere_shelf045.yaml
    - 13_revolved_shelf109.yaml
    - 14_ellipsoid_table044.yaml
    - 15_roll_table078.yaml
    - 16_capsule_lying_table056.yaml
    - 17_capsule_lying_shelf119.yaml
    - 18_roll_shelf054.yaml
    - 19_roll_shelf081.yaml
    - 20_can_shelf051.yaml
    - 21_capsule_table090.yaml
    - 22_ring_table085.yaml
    - 23_can_table101.yaml
    - 24_capsule_table068.yaml
    - 25_ring_table070.yaml
    - 26_revolved_table055.yaml
    - 27_capsule_lying_shelf067.yaml
    - 28_ring_shelf112.yaml
    - 29_revolved_shelf058.yaml
    - 30_ring_table069.yaml
    - 31_ring_shelf061.yaml
    - 32_can_table075.yaml
    - 33_roll_table082.yaml
    - 34_roll_table053.yaml
    - 35_ring_table086.yaml
    - 36_prism3_table080.yaml
    - 37_ring_shelf098.yaml
    - 38_box_shelf046.yaml
    - 39_roll_table065.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout16
