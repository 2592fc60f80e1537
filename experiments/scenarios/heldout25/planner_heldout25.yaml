# The twenty-fifth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 29) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout25/planner_heldout25.yaml
name: planner_heldout25
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_table067.yaml
    - 01_ring_shelf097.yaml
    - 02_roll_table049.yaml
    - 03_ellipsoid_shelf065.yaml
    - 04_box_table078.yaml
    - 05_capsule_lying_table074.yaml
    - 06_box_shelf117.yaml
    - 07_roll_table053.yaml
    - 08_revolved_shelf070.yaml
    - 09_revolved_shelf108.yaml
    - 10_can_shelf099.yaml
    - 11_revolved_table054.yaml
    - 12_ellipsoid_table080.yaml
    - 13_box_table093.yaml
    - 14_can_table081.yaml
    - 15_revolved_table072.yaml
    - 16_can_table095.yaml
    - 17_revolved_table041.yaml
    - 18_roll_table058.yaml
    - 19_prism7_table109.yaml
    - 20_ring_table072.yaml
    - 21_roll_table102.yaml
    - 22_box_table040.yaml
    - 23_capsule_lying_shelf097.yaml
    - 24_prism3_table068.yaml
    - 25_box_table044.yaml
    - 26_prism3_table069.yaml
    - 27_can_table078.yaml
    - 28_sphere_shelf094.yaml
    - 29_capsule_table078.yaml
    - 30_revolved_table068.yaml
    - 31_capsule_lying_table092.yaml
    - 32_box_shelf107.yaml
    - 33_prism3_table054.yaml
    - 34_ring_shelf097.yaml
    - 35_capsule_shelf097.yaml
    - 36_ring_shelf076.yaml
    - 37_revolved_table060.yaml
    - 38_revolved_shelf096.yaml
    - 39_can_table091.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout25
