# The twenty-eighth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 32) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout28/planner_heldout28.yaml
name: planner_heldout28
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_ring_shelf094.yaml
    - 01_prism8_shelf094.yaml
    - 02_revolved_table083.yaml
    - 03_box_shelf084.yaml
    - 04_can_table072.yaml
    - 05_box_table058.yaml
    - 06_prism7_shelf042.yaml
    - 07_capsule_table042.yaml
    - 08_can_shelf111.yaml
    - 09_prism8_shelf082.yaml
    - 10_revolved_shelf110.yaml
    - 11_revolved_table084.yaml
    - 12_box_shelf101.yaml
    - 13_capsule_table064.yaml
    - 14_ring_shelf085.yaml
    - 15_can_table048.yaml
    - 16_roll_shelf097.yaml
    - 17_ellipsoid_table102.yaml
    - 18_box_shelf102.yaml
    - 19_capsule_lying_shelf055.yaml
    - 20_revolved_shelf109.yaml
    - 21_capsule_lying_table058.yaml
    - 22_box_table097.yaml
    - 23_capsule_table055.yaml
    - 24_revolved_shelf052.yaml
    - 25_ellipsoid_table089.yaml
    - 26_can_shelf073.yaml
    - 27_ring_table093.yaml
    - 28_revolved_shelf079.yaml
    - 29_capsule_table103.yaml
    - 30_capsule_lying_table094.yaml
    - 31_can_table062.yaml
    - 32_prism6_shelf092.yaml
    - 33_box_shelf089.yaml
    - 34_box_shelf091.yaml
    - 35_box_table066.yaml
    - 36_ring_shelf084.yaml
    - 37_capsule_lying_table090.yaml
    - 38_prism6_table061.yaml
    - 39_roll_table059.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout28
