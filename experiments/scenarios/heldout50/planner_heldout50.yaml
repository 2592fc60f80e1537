# The fiftieth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 54) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout50/planner_heldout50.yaml
name: planner_heldout50
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_revolved_shelf052.yaml
    - 01_can_table078.yaml
    - 02_roll_table095.yaml
    - 03_box_table091.yaml
    - 04_roll_table073.yaml
    - 05_box_shelf060.yaml
    - 06_capsule_table066.yaml
    - 07_ring_table080.yaml
    - 08_prism4_shelf118.yaml
    - 09_ellipsoid_shelf058.yaml
    - 10_sphere_shelf041.yaml
    - 11_revolved_table107.yaml
    - 12_box_table075.yaml
    - 13_sphere_table082.yaml
    - 14_revolved_table082.yaml
    - 15_box_table105.yaml
    - 16_ring_table058.yaml
    - 17_prism3_table083.yaml
    - 18_capsule_lying_table082.yaml
    - 19_roll_shelf065.yaml
    - 20_sphere_shelf085.yaml
    - 21_prism6_shelf090.yaml
    - 22_ring_shelf096.yaml
    - 23_revolved_table073.yaml
    - 24_prism5_table102.yaml
    - 25_can_shelf048.yaml
    - 26_can_table066.yaml
    - 27_revolved_shelf113.yaml
    - 28_can_table063.yaml
    - 29_revolved_shelf088.yaml
    - 30_roll_table044.yaml
    - 31_prism8_shelf079.yaml
    - 32_sphere_shelf076.yaml
    - 33_prism7_table093.yaml
    - 34_box_table106.yaml
    - 35_box_shelf097.yaml
    - 36_ring_shelf104.yaml
    - 37_ring_shelf040.yaml
    - 38_ring_table057.yaml
    - 39_prism5_table069.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout50
