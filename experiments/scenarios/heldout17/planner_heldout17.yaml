# The seventeenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 21) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout17/planner_heldout17.yaml
name: planner_heldout17
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_revolved_shelf075.yaml
    - 01_prism7_table072.yaml
    - 02_ring_table091.yaml
    - 03_box_table082.yaml
    - 04_ellipsoid_table090.yaml
    - 05_ring_table073.yaml
    - 06_sphere_table097.yaml
    - 07_ring_shelf088.yaml
    - 08_roll_table091.yaml
    - 09_prism5_table043.yaml
    - 10_box_table097.yaml
    - 11_ring_shelf059.yaml
    - 12_box_shelf116.yaml
    - 13_can_table076.yaml
    - 14_box_shelf107.yaml
    - 15_prism5_table044.yaml
    - 16_ring_table062.yaml
    - 17_capsule_table047.yaml
    - 18_ring_shelf069.yaml
    - 19_revolved_table043.yaml
    - 20_sphere_shelf050.yaml
    - 21_prism7_shelf049.yaml
    - 22_ring_table055.yaml
    - 23_ring_shelf076.yaml
    - 24_ellipsoid_shelf056.yaml
    - 25_revolved_shelf048.yaml
    - 26_sphere_shelf070.yaml
    - 27_ellipsoid_table043.yaml
    - 28_prism4_shelf048.yaml
    - 29_roll_shelf095.yaml
    - 30_ellipsoid_table071.yaml
    - 31_capsule_shelf092.yaml
    - 32_roll_table068.yaml
    - 33_box_table090.yaml
    - 34_roll_shelf080.yaml
    - 35_prism5_shelf070.yaml
    - 36_prism4_table097.yaml
    - 37_ellipsoid_table045.yaml
    - 38_roll_shelf090.yaml
    - 39_revolved_table109.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout17
