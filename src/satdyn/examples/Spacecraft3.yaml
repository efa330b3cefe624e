# Spacecraft3 -- the assembly of Spacecraft2, with the solar array described in
# its own file, APPENDAGE1.yaml (SDT user guide, section 3.5, remark).
# Data fitted by scripts/fit_spacecraft1.py, not the original toolbox's; the model
# is exactly that of Spacecraft2.
name: Spacecraft3
hub:
  name: Platform
  mass: 100.0                       # kg
  cg: [0.3245, 0.0645, 0.0]         # [OB] in the hub frame (m)
  inertia: {xx: 38.25, yy: 54.34, zz: 71.76, xy: -20.3, xz: -8.16, yz: 7.778} # at B (kg m^2)
appendages:
  - name: Solar Array
    anchor: [0.0, 1.0, 0.0]         # P in the hub frame (m)
    orientation: {axis: [0, 0, 1], angle: 90}   # x_a along +Y
    joint: {type: revolute, axis: [0, 0, 1], angle: 10}   # tilt 10 deg about z_a
    body: {type: assembly, file: APPENDAGE1.yaml}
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
