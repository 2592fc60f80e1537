# The twentieth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 24) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout20/planner_heldout20.yaml
name: planner_heldout20
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_sphere_shelf047.yaml
    - 01_box_table099.yaml
    - 02_capsule_lying_table091.yaml
    - 03_capsule_table086.yaml
    - 04_prism5_table055.yaml
    - 05_roll_shelf050.yaml
    - 06_capsule_table109.yaml
    - 07_prism3_shelf043.yaml
    - 08_can_table098.yaml
    - 09_roll_shelf116.yaml
    - 10_revolved_shelf088.yaml
    - 11_ring_table042.yaml
    - 12_prism5_shelf053.yaml
    - 13_roll_table046.yaml
    - 14_prism8_table049.yaml
    - 15_revolved_table076.yaml
    - 16_capsule_lying_shelf062.yaml
    - 17_revolved_shelf063.yaml
    - 18_ring_shelf045.yaml
    - 19_prism7_shelf067.yaml
    - 20_prism5_shelf068.yaml
    - 21_prism3_shelf082.yaml
    - 22_roll_table083.yaml
    - 23_can_table069.yaml
    - 24_capsule_lying_table102.yaml
    - 25_revolved_shelf060.yaml
    - 26_sphere_table042.yaml
    - 27_revolved_shelf086.yaml
    - 28_roll_shelf070.yaml
    - 29_capsule_lying_table045.yaml
    - 30_capsule_table075.yaml
    - 31_box_table060.yaml
    - 32_revolved_shelf078.yaml
    - 33_ring_table046.yaml
    - 34_sphere_table043.yaml
    - 35_revolved_shelf079.yaml
    - 36_can_table073.yaml
    - 37_box_table061.yaml
    - 38_revolved_shelf056.yaml
    - 39_box_table097.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout20
