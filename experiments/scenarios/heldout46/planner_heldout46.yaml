# The forty-sixth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 50) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout46/planner_heldout46.yaml
name: planner_heldout46
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_roll_table063.yaml
    - 01_roll_shelf102.yaml
    - 02_box_shelf105.yaml
    - 03_revolved_table106.yaml
    - 04_revolved_table098.yaml
    - 05_roll_table090.yaml
    - 06_prism5_table107.yaml
    - 07_capsule_lying_table062.yaml
    - 08_can_shelf075.yaml
    - 09_roll_table067.yaml
    - 10_ring_table060.yaml
    - 11_can_table084.yaml
    - 12_ellipsoid_table067.yaml
    - 13_capsule_lying_shelf046.yaml
    - 14_roll_shelf062.yaml
    - 15_revolved_shelf065.yaml
    - 16_revolved_table073.yaml
    - 17_box_shelf097.yaml
    - 18_capsule_table096.yaml
    - 19_prism5_shelf116.yaml
    - 20_roll_shelf116.yaml
    - 21_can_table045.yaml
    - 22_ellipsoid_shelf082.yaml
    - 23_box_shelf074.yaml
    - 24_ring_table078.yaml
    - 25_ellipsoid_shelf052.yaml
    - 26_sphere_table107.yaml
    - 27_prism8_shelf052.yaml
    - 28_revolved_shelf090.yaml
    - 29_box_shelf078.yaml
    - 30_ring_shelf046.yaml
    - 31_sphere_table072.yaml
    - 32_ring_table109.yaml
    - 33_box_shelf086.yaml
    - 34_ring_table056.yaml
    - 35_roll_table106.yaml
    - 36_revolved_shelf095.yaml
    - 37_can_shelf118.yaml
    - 38_capsule_lying_table100.yaml
    - 39_roll_shelf042.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout46
