# The twenty-second held-out set: 40 scenes drawn at random by make_heldout4.py (seed 26) from the
# distributions stated in its docstring (eight families of everyday one-hand objects made
# from trimesh primitives, tables and fridge shelves) and committed before any of them was
# planned. Each is planned with the exact check at 2 seeded poses (the scenario's own, then the
# object moved by up to 3 cm and turned about the vertical). Run once, at the end:
# graspbench plan --experiment experiments/scenarios/heldout22/planner_heldout22.yaml
name: planner_heldout22
seed: 0
methods: [socp]
dataset:
  scenarios:
    - 00_roll_shelf054.yaml
    - 01_prism6_table042.yaml
    - 02_sphere_table088.yaml
    - 03_ellipsoid_shelf103.yaml
    - 04_ring_table099.yaml
    - 05_ring_table087.yaml
    - 06_can_shelf074.yaml
    - 07_capsule_lying_table096.yaml
    - 08_revolved_table070.yaml
    - 09_ellipsoid_table073.yaml
    - 10_can_shelf056.yaml
    - 11_roll_table041.yaml
    - 12_can_table050.yaml
    - 13_ring_table052.yaml
    - 14_revolved_table090.yaml
    - 15_ring_table084.yaml
    - 16_capsule_table053.yaml
    - 17_capsule_lying_table058.yaml
    - 18_capsule_table088.yaml
    - 19_ring_table086.yaml
    - 20_sphere_table072.yaml
    - 21_capsule_lying_table101.yaml
    - 22_box_shelf106.yaml
    - 23_box_table100.yaml
    - 24_box_table106.yaml
    - 25_sphere_table096.yaml
    - 26_box_table074.yaml
    - 27_box_shelf094.yaml
    - 28_revolved_shelf080.yaml
    - 29_can_table046.yaml
    - 30_prism7_shelf075.yaml
    - 31_revolved_shelf119.yaml
    - 32_prism4_table062.yaml
    - 33_ring_shelf103.yaml
    - 34_roll_table102.yaml
    - 35_can_table079.yaml
    - 36_roll_table098.yaml
    - 37_revolved_shelf062.yaml
    - 38_revolved_table094.yaml
    - 39_can_shelf093.yaml
  poses: 2
  jitter_xy: 0.03
  jitter_yaw: 3.14159
out: results/planner/planner_heldout22
