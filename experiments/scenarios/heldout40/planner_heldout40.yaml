# The fortieth held-out set: 40 scenes drawn at random by make_heldout4.py (seed 44) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout40/planner_heldout40.yaml
name: planner_heldout40
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_prism3_table064.yaml
    - 01_ring_table087.yaml
    - 02_revolved_table108.yaml
    - 03_prism3_table103.yaml
    - 04_ring_shelf060.yaml
    - 05_box_table048.yaml
    - 06_revolved_table062.yaml
    - 07_ring_shelf070.yaml
    - 08_box_table095.yaml
    - 09_prism4_table067.yaml
    - 10_roll_table088.yaml
    - 11_prism5_shelf093.yaml
    - 12_roll_table059.yaml
    - 13_sphere_table064.yaml
    - 14_capsule_table043.yaml
    - 15_ring_table067.yaml
    - 16_ring_table046.yaml
    - 17_revolved_shelf109.yaml
    - 18_capsule_table080.yaml
    - 19_can_table078.yaml
    - 20_revolved_table066.yaml
    - 21_can_table084.yaml
    - 22_can_table071.yaml
    - 23_box_shelf055.yaml
    - 24_ellipsoid_table096.yaml
    - 25_ellipsoid_shelf051.yaml
    - 26_ring_table047.yaml
    - 27_capsule_lying_table061.yaml
    - 28_capsule_lying_table098.yaml
    - 29_roll_table088.yaml
    - 30_prism6_shelf093.yaml
    - 31_sphere_table062.yaml
    - 32_ring_shelf062.yaml
    - 33_revolved_table082.yaml
    - 34_prism4_table075.yaml
    - 35_ring_table048.yaml
    - 36_ring_shelf111.yaml
    - 37_prism6_table100.yaml
    - 38_revolved_table103.yaml
    - 39_ring_table095.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout40
