# Spacecraft5 -- Spacecraft1 plus three reaction wheels spinning about the
# platform's X, Y and Z axes (SDT user guide, section 3.6). Data fitted by scripts/fit_spacecraft1.py, not the
# original toolbox's: a torsion mode of each appendage has the same frequency
# and acts about the same platform axis, so one flexible mode is uncontrollable.
name: Spacecraft5
hub:
  name: Platform
  mass: 100.0                       # kg
  cg: [0.3245, 0.0645, 0.0]         # [OB] in the hub frame (m)
  inertia: {xx: 38.25, yy: 54.34, zz: 71.76, xy: -20.3, xz: -8.16, yz: 7.778} # at B (kg m^2)
appendages:
  - name: Solar Array
    anchor: [0.0, 1.0, 0.0]         # P in the hub frame (m)
    orientation: {axis: [0, 0, 1], angle: 90}   # x_a along +Y
    body:
      type: flexible
      mass: 50.0
      cg: [1.0, 0.0, 0.0]           # [PA] in the appendage frame (m)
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
    anchor: [0.0, -1.0, 0.0]
    orientation: {axis: [0, 0, 1], angle: 180}  # y_a along -Y
    body:
      type: flexible
      mass: 20.0
      cg: [0.0, 1.0, 0.0]
      inertia: {xx: 8.896, yy: 11.72, zz: 15.8}
      modes:
        reference: anchor
        participation:
          - [-0.349, 0.013, -0.287, 2.078, 0.392, -1.619] # bending in z_a
          - [2.064, 0.225, -1.198, -1.984, -1.406, -4.394] # bending in x_a
          - [0, 0, 0, 0, 0.806, 0]        # torsion about y_a
        frequencies: [8, 15, 20]
        damping: [0.005, 0.005, 0.005]
  - name: Wheel X
    anchor: [0.1643, 0, 0]
    orientation: {axis: [0, 1, 0], angle: 90}    # z_a along +X
    body: &wheel
      type: spinner
      mass: 1.5
      spin_rate: 233.53             # rad/s about z_a
      spin_inertia: 0.045           # I_w (kg m^2)
      radial_inertia: 0.025         # I_r (kg m^2)
  - name: Wheel Y
    anchor: [0, 0.1643, 0]
    orientation: {axis: [1, 0, 0], angle: -90}   # z_a along +Y
    body: *wheel
  - name: Wheel Z
    anchor: [0, 0, 0.1643]
    body: *wheel
