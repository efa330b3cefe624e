# APPENDAGE1 -- the solar array of Spacecraft3 (and Spacecraft4) in its own file
# (SDT user guide, section 3.5, remark). Data fitted by scripts/fit_spacecraft1.py,
# not the original toolbox's. A flexible body cannot be a hub: the array is its
# rigid root (the yoke and drive, 5 kg) carrying the flexible panel clamped at
# the hinge P, with the modal data of Spacecraft2's array; masses, centres of
# mass and inertias add up to that array's, so Spacecraft3 gives exactly the
# model of Spacecraft2. Positions in the array frame, from P.
hub:
  name: Yoke
  mass: 5.0
  cg: [0.1, 0.0, 0.0]
  inertia: {xx: 0.05, yy: 0.05, zz: 0.05}
appendages:
  - name: Panel
    anchor: [0.0, 0.0, 0.0]
    body:
      type: flexible
      mass: 45.0
      cg: [1.1, 0.0, 0.0]           # 45 kg at 1.1 m + 5 kg at 0.1 m = 50 kg at 1 m
      inertia: {xx: 11.9, yy: 18, zz: 17.83}
      modes:
        reference: anchor           # L_P (SDT flex = 2)
        participation:
          - [-1.063, -1.244, 2.996, 0.247, -4.698, -0.332] # out-of-plane bending
          - [0.74, 3.093, 1.357, 0.781, -3.384, 5.234] # in-plane bending
          - [0, 0, 0, 2.291, 0, 0]        # torsion about x_a
        frequencies: [8, 15, 20]    # rad/s
        damping: [0.005, 0.005, 0.005]
