# The twelfth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 15) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout12/planner_heldout12.yaml
name: planner_heldout12
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_shelf068.yaml
    - 01_prism5_shelf040.yaml
    - 02_ring_table060.yaml
    - 03_roll_shelf044.yaml
    - 04_capsule_lying_table107.yaml
    - 05_box_table045.yaml
    - 06_prism4_shelf075.yaml
    - 07_capsule_lying_table106.yaml
    - 08_revolved_table085.yaml
    - 09_capsule_table060.yaml
    - 10_box_shelf113.yaml
    - 11_box_shelf043.yaml
    - 12_capsule_lying_shelf076.yaml
    - 13_revolved_shelf116.yaml
    - 14_sphere_table087.yaml
    - 15_roll_table058.yaml
    - 16_box_shelf052.yaml
    - 17_revolved_table071.yaml
    - 18_can_table091.yaml
    - 19_can_table054.yaml
    - 20_ring_shelf100.yaml
    - 21_capsule_shelf043.yaml
    - 22_revolved_table095.yaml
    - 23_revolved_table043.yaml
    - 24_can_table069.yaml
    - 25_ring_shelf084.yaml
    - 26_box_shelf118.yaml
    - 27_box_table086.yaml
    - 28_capsule_table042.yaml
    - 29_prism4_shelf060.yaml
    - 30_prism5_table049.yaml
    - 31_prism5_table068.yaml
    - 32_prism3_shelf096.yaml
    - 33_prism6_table086.yaml
    - 34_ellipsoid_table073.yaml
    - 35_roll_table042.yaml
    - 36_ring_shelf098.yaml
    - 37_can_shelf058.yaml
    - 38_roll_table058.yaml
    - 39_revolved_shelf046.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout12
