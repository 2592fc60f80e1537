# The forty-seventh held-out set: 40 scenes drawn at random by make_heldout4.py (seed 51) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout47/planner_heldout47.yaml
name: planner_heldout47
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_sphere_shelf099.yaml
    - 01_capsule_lying_shelf060.yaml
    - 02_ring_shelf068.yaml
    - 03_ellipsoid_shelf073.yaml
    - 04_can_shelf070.yaml
    - 05_revolved_shelf080.yaml
    - 06_prism8_table059.yaml
    - 07_capsule_lying_shelf065.yaml
    - 08_revolved_table098.yaml
    - 09_can_table083.yaml
    - 10_sphere_table047.yaml
    - 11_sphere_shelf098.yaml
    - 12_box_shelf053.yaml
    - 13_box_shelf104.yaml
    - 14_revolved_table091.yaml
    - 15_can_shelf082.yaml
    - 16_can_table062.yaml
    - 17_roll_table080.yaml
    - 18_ellipsoid_table098.yaml
    - 19_roll_table058.yaml
    - 20_can_shelf080.yaml
    - 21_prism3_shelf041.yaml
    - 22_capsule_shelf111.yaml
    - 23_revolved_table088.yaml
    - 24_box_table100.yaml
    - 25_roll_shelf101.yaml
    - 26_box_shelf042.yaml
    - 27_prism8_shelf094.yaml
    - 28_roll_table057.yaml
    - 29_roll_table060.yaml
    - 30_prism5_shelf055.yaml
    - 31_roll_table106.yaml
    - 32_can_shelf069.yaml
    - 33_can_shelf114.yaml
    - 34_roll_table084.yaml
    - 35_capsule_lying_table089.yaml
    - 36_box_table049.yaml
    - 37_prism3_shelf070.yaml
    - 38_revolved_table062.yaml
    - 39_capsule_table076.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout47
