# Spacecraft1u -- Spacecraft2 with uncertain parameters (SDT user guide,
# section 3.9, "based on example 2"): the data of Spacecraft2 (section 3.5: the
# solar array on a revolute joint about z_a, tilted by 10 degrees) with nine
# uncertain masses, centre-of-mass and anchoring-point coordinates, written as
# inline uncertain numbers in place of the numbers. Data fitted by
# scripts/fit_spacecraft1.py, not the original toolbox's.
name: Spacecraft1u
hub:
  name: Platform
  mass: {name: MB_m, nominal: 100, percentage: 10}   # kg
  cg: [0.3245, 0.0645, 0.0]         # [OB] in the hub frame (m)
  inertia: {xx: 38.25, yy: 54.34, zz: 71.76, xy: -20.3, xz: -8.16, yz: 7.778} # at B (kg m^2)
appendages:
  - name: Solar Array
    anchor:                         # P in the hub frame (m)
      - {name: SA1_Px, nominal: 0, range: [-0.01, 0.01]}
      - {name: SA1_Py, nominal: 1, percentage: 10}
      - 0.0
    orientation: {axis: [0, 0, 1], angle: 90}   # x_a along +Y
    joint: {type: revolute, axis: [0, 0, 1], angle: 10}   # tilt 10 deg about z_a
    body:
      type: flexible
      mass: {name: SA1_m, nominal: 50, percentage: 10}
      cg: [{name: SA1_CGx, nominal: 1, percentage: 10}, 0.0, 0.0]   # [PA] in the appendage frame (m)
      inertia: {xx: 11.95, yy: 22.55, zz: 22.38}
      modes:
        reference: anchor           # L_P (SDT flex = 2)
        participation:
          - [-1.063, -1.244, 2.996, 0.247, -4.698, -0.332] # out-of-plane bending
          - [0.74, 3.093, 1.357, 0.781, -3.384, 5.234] # in-plane bending
          - [0, 0, 0, 2.291, 0, 0]        # torsion about x_a
        frequencies: [8, 15, 20]    # rad/s
        damping: [0.005, 0.005, 0.005]
  - name: Antenna
    anchor:
      - 0.0
      - {name: SA2_Py, nominal: -1, percentage: 10}   # -1.1 to -0.9
      - {name: SA2_Pz, nominal: 0, range: [-0.01, 0.01]}
    orientation: {axis: [0, 0, 1], angle: 180}  # y_a along -Y
    body:
      type: flexible
      mass: {name: SA2_m, nominal: 20, percentage: 10}
      cg: [0.0, {name: SA2_CGy, nominal: 1, percentage: 10}, 0.0]
      inertia: {xx: 8.896, yy: 11.72, zz: 15.8}
      modes:
        reference: anchor
        participation:
          - [-0.349, 0.013, -0.287, 2.078, 0.392, -1.619] # bending in z_a
          - [2.064, 0.225, -1.198, -1.984, -1.406, -4.394] # bending in x_a
          - [0, 0, 0, 0, 0.806, 0]        # torsion about y_a
        frequencies: [8, 15, 20]
        damping: [0.005, 0.005, 0.005]
