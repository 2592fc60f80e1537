# The thirty-ninth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 43) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout39/planner_heldout39.yaml
name: planner_heldout39
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_lying_table069.yaml
    - 01_ring_shelf101.yaml
    - 02_ellipsoid_shelf096.yaml
    - 03_capsule_table064.yaml
    - 04_can_table108.yaml
    - 05_revolved_shelf111.yaml
    - 06_can_table059.yaml
    - 07_ellipsoid_table062.yaml
    - 08_can_table109.yaml
    - 09_capsule_lying_shelf101.yaml
    - 10_box_table069.yaml
    - 11_ring_shelf054.yaml
    - 12_can_shelf094.yaml
    - 13_sphere_shelf051.yaml
    - 14_sphere_table086.yaml
    - 15_roll_table108.yaml
    - 16_capsule_table108.yaml
    - 17_capsule_lying_shelf040.yaml
    - 18_ring_table061.yaml
    - 19_ellipsoid_table110.yaml
    - 20_box_shelf111.yaml
    - 21_box_shelf102.yaml
    - 22_ellipsoid_table055.yaml
    - 23_ring_table097.yaml
    - 24_can_table108.yaml
    - 25_ellipsoid_shelf104.yaml
    - 26_can_shelf049.yaml
    - 27_revolved_table084.yaml
    - 28_capsule_lying_shelf056.yaml
    - 29_revolved_shelf086.yaml
    - 30_can_shelf093.yaml
    - 31_ring_table087.yaml
    - 32_prism6_shelf050.yaml
    - 33_capsule_lying_table094.yaml
    - 34_can_table101.yaml
    - 35_box_shelf108.yaml
    - 36_sphere_table099.yaml
    - 37_prism5_shelf069.yaml
    - 38_prism7_table067.yaml
    - 39_capsule_lying_table077.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout39
