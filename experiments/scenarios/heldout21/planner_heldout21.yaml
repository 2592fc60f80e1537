# The twenty-first held-out set: 40 scenes drawn at random by make_heldout4.py (seed 25) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout21/planner_heldout21.yaml
name: planner_heldout21
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_capsule_shelf050.yaml
    - 01_sphere_shelf094.yaml
    - 02_capsule_lying_shelf112.yaml
    - 03_revolved_table093.yaml
    - 04_roll_shelf111.yaml
    - 05_sphere_table097.yaml
    - 06_revolved_shelf053.yaml
    - 07_sphere_table091.yaml
    - 08_ring_table101.yaml
    - 09_capsule_shelf069.yaml
    - 10_revolved_table107.yaml
    - 11_box_table093.yaml
    - 12_box_shelf054.yaml
    - 13_revolved_shelf050.yaml
    - 14_prism3_table105.yaml
    - 15_box_shelf046.yaml
    - 16_capsule_shelf088.yaml
    - 17_ellipsoid_table071.yaml
    - 18_capsule_lying_shelf092.yaml
    - 19_can_shelf090.yaml
    - 20_box_shelf070.yaml
    - 21_capsule_lying_table051.yaml
    - 22_ellipsoid_shelf044.yaml
    - 23_revolved_table056.yaml
    - 24_sphere_shelf095.yaml
    - 25_can_table046.yaml
    - 26_box_shelf054.yaml
    - 27_ellipsoid_table085.yaml
    - 28_revolved_shelf104.yaml
    - 29_ring_shelf118.yaml
    - 30_roll_shelf114.yaml
    - 31_capsule_shelf051.yaml
    - 32_roll_shelf069.yaml
    - 33_box_table080.yaml
    - 34_box_shelf043.yaml
    - 35_sphere_shelf060.yaml
    - 36_revolved_table061.yaml
    - 37_capsule_lying_shelf076.yaml
    - 38_revolved_shelf105.yaml
    - 39_ellipsoid_table108.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout21
