# FOUR_CMGs -- a platform with a pyramid of four identical CMGs (SDT user
# guide, section 3.7). Each CMG is dataCMG.yaml: its fork turns on a revolute
# joint (the gimbal, about z_a) tilted 60 degrees from the platform's Z axis;
# the spin axes are horizontal and cancel at the nominal angles (joint angle 0).
# CMGs 1-2 face each other on X, 3-4 on Y; within each pair the gimbal axes
# have opposite senses (one points up, the other down).
# Data fitted to the guide's listing of section 3.7 by
# scripts/fit_four_cmgs.py (not the original SDT data, which are not public);
# see docs/examples.md for what each printed number fixes.
# YAML has no global variables: this is the nominal configuration of
# FOUR_CMGs.m (angles = [0;0;0;0]); change the four joint angles for another.
name: FOUR_CMGs
hub:
  name: Platform
  mass: 20
  inertia: {xx: 4.996369, yy: 4.996369, zz: 9.97964, xz: -0.005014809, yz: -0.005014809}
appendages:
  - name: "CMG #1"
    anchor: [0.25, 0, 0]
    orientation: [[0, 0.5, 0.866025403784439], [-1, 0, 0], [0, -0.866025403784439, 0.5]]
    joint: {type: revolute, axis: [0, 0, 1], angle: 0.0}
    body: {type: assembly, file: dataCMG.yaml}
  - name: "CMG #2"
    anchor: [-0.25, 0, 0]
    orientation: [[0, 0.5, 0.866025403784439], [1, 0, 0], [0, 0.866025403784439, -0.5]]
    joint: {type: revolute, axis: [0, 0, 1], angle: 0.0}
    body: {type: assembly, file: dataCMG.yaml}
  - name: "CMG #3"
    anchor: [0, 0.25, 0]
    orientation: [[1, 0, 0], [0, 0.5, 0.866025403784439], [0, -0.866025403784439, 0.5]]
    joint: {type: revolute, axis: [0, 0, 1], angle: 0.0}
    body: {type: assembly, file: dataCMG.yaml}
  - name: "CMG #4"
    anchor: [0, -0.25, 0]
    orientation: [[-1, 0, 0], [0, 0.5, 0.866025403784439], [0, 0.866025403784439, -0.5]]
    joint: {type: revolute, axis: [0, 0, 1], angle: 0.0}
    body: {type: assembly, file: dataCMG.yaml}
