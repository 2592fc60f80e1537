# The twenty-seventh held-out set: 40 scenes drawn at random by make_heldout4.py (seed 31) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout27/planner_heldout27.yaml
name: planner_heldout27
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_table108.yaml
    - 01_revolved_shelf047.yaml
    - 02_revolved_table043.yaml
    - 03_ellipsoid_table048.yaml
    - 04_can_shelf061.yaml
    - 05_ring_shelf073.yaml
    - 06_ring_table092.yaml
    - 07_box_table103.yaml
    - 08_prism4_shelf093.yaml
    - 09_ring_table104.yaml
    - 10_ring_table058.yaml
    - 11_revolved_shelf118.yaml
    - 12_box_table040.yaml
    - 13_ring_shelf047.yaml
    - 14_revolved_table068.yaml
    - 15_can_table071.yaml
    - 16_roll_table102.yaml
    - 17_prism6_table042.yaml
    - 18_can_shelf053.yaml
    - 19_can_shelf056.yaml
    - 20_box_shelf047.yaml
    - 21_roll_table070.yaml
    - 22_revolved_shelf106.yaml
    - 23_roll_table073.yaml
    - 24_sphere_table093.yaml
    - 25_ring_shelf101.yaml
    - 26_revolved_shelf055.yaml
    - 27_ring_shelf062.yaml
    - 28_capsule_shelf092.yaml
    - 29_prism6_shelf097.yaml
    - 30_capsule_table067.yaml
    - 31_ring_table079.yaml
    - 32_revolved_table072.yaml
    - 33_box_table086.yaml
    - 34_can_table076.yaml
    - 35_ring_shelf047.yaml
    - 36_capsule_lying_table055.yaml
    - 37_capsule_shelf047.yaml
    - 38_can_table096.yaml
    - 39_sphere_shelf077.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout27
