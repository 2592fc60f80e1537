# The ninth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 9) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout9/planner_heldout9.yaml
name: planner_heldout9
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_sphere_shelf106.yaml
    - 01_revolved_shelf067.yaml
    - 02_can_table048.yaml
    - 03_roll_shelf074.yaml
    - 04_ring_table096.yaml
    - 05_roll_table068.yaml
    - 06_box_table045.yaml
    - 07_capsule_shelf090.yaml
    - 08_revolved_shelf064.yaml
    - 09_box_shelf056.yaml
    - 10_revolved_shelf092.yaml
    - 11_ring_table043.yaml
    - 12_ellipsoid_table084.yaml
    - 13_can_shelf083.yaml
    - 14_ring_table072.yaml
    - 15_prism7_shelf098.yaml
    - 16_revolved_table048.yaml
    - 17_sphere_table108.yaml
    - 18_roll_table094.yaml
    - 19_ellipsoid_table074.yaml
    - 20_capsule_table062.yaml
    - 21_roll_shelf114.yaml
    - 22_can_shelf040.yaml
    - 23_ring_table069.yaml
    - 24_box_shelf047.yaml
    - 25_ring_table063.yaml
    - 26_can_shelf050.yaml
    - 27_can_table093.yaml
    - 28_sphere_table109.yaml
    - 29_prism8_shelf075.yaml
    - 30_prism6_table054.yaml
    - 31_revolved_table103.yaml
    - 32_box_table096.yaml
    - 33_revolved_shelf090.yaml
    - 34_prism8_shelf095.yaml
    - 35_capsule_lying_shelf108.yaml
    - 36_ellipsoid_table074.yaml
    - 37_box_table109.yaml
    - 38_can_shelf081.yaml
    - 39_prism7_shelf095.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout9
