# The nineteenth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 23) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout19/planner_heldout19.yaml
name: planner_heldout19
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_can_table055.yaml
    - 01_prism7_table106.yaml
    - 02_can_table076.yaml
    - 03_revolved_table093.yaml
    - 04_roll_shelf094.yaml
    - 05_box_shelf070.yaml
    - 06_roll_shelf118.yaml
    - 07_box_table043.yaml
    - 08_roll_table102.yaml
    - 09_roll_shelf096.yaml
    - 10_roll_shelf083.yaml
    - 11_sphere_table082.yaml
    - 12_ellipsoid_shelf054.yaml
    - 13_capsule_lying_table092.yaml
    - 14_box_shelf109.yaml
    - 15_can_shelf047.yaml
    - 16_roll_table083.yaml
    - 17_prism4_shelf071.yaml
    - 18_prism3_table077.yaml
    - 19_revolved_table088.yaml
    - 20_ring_table069.yaml
    - 21_ellipsoid_shelf072.yaml
    - 22_prism6_shelf092.yaml
    - 23_box_shelf080.yaml
    - 24_sphere_shelf065.yaml
    - 25_prism3_table061.yaml
    - 26_ellipsoid_shelf112.yaml
    - 27_revolved_table098.yaml
    - 28_capsule_shelf055.yaml
    - 29_ellipsoid_shelf058.yaml
    - 30_revolved_shelf045.yaml
    - 31_roll_shelf063.yaml
    - 32_ring_table076.yaml
    - 33_prism4_shelf047.yaml
    - 34_ellipsoid_shelf082.yaml
    - 35_ring_table099.yaml
    - 36_prism6_table041.yaml
    - 37_capsule_shelf083.yaml
    - 38_capsule_shelf042.yaml
    - 39_ellipsoid_table109.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout19
