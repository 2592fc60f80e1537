# The thirty-fifth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 39) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout35/planner_heldout35.yaml
name: planner_heldout35
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_table056.yaml
    - 01_ring_table070.yaml
    - 02_can_shelf062.yaml
    - 03_prism8_table075.yaml
    - 04_sphere_table086.yaml
    - 05_roll_table066.yaml
    - 06_revolved_shelf052.yaml
    - 07_roll_table067.yaml
    - 08_ellipsoid_table105.yaml
    - 09_ring_shelf057.yaml
    - 10_capsule_lying_shelf114.yaml
    - 11_capsule_table058.yaml
    - 12_ring_table070.yaml
    - 13_can_table093.yaml
    - 14_roll_table094.yaml
    - 15_prism5_table077.yaml
    - 16_revolved_shelf055.yaml
    - 17_revolved_table102.yaml
    - 18_sphere_shelf066.yaml
    - 19_prism8_shelf084.yaml
    - 20_roll_table052.yaml
    - 21_box_table097.yaml
    - 22_sphere_table054.yaml
    - 23_roll_table050.yaml
    - 24_can_table082.yaml
    - 25_capsule_lying_table098.yaml
    - 26_box_table043.yaml
    - 27_box_table109.yaml
    - 28_prism4_shelf046.yaml
    - 29_revolved_shelf091.yaml
    - 30_prism5_table108.yaml
    - 31_ellipsoid_shelf104.yaml
    - 32_capsule_lying_table100.yaml
    - 33_revolved_shelf109.yaml
    - 34_sphere_table044.yaml
    - 35_capsule_shelf065.yaml
    - 36_ring_table049.yaml
    - 37_ring_shelf116.yaml
    - 38_can_table048.yaml
    - 39_can_table091.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout35
