# dataCMG -- one control moment gyro: a fork (the gimbal) carrying a spinning
# top whose spin axis is the fork's x axis (SDT guide, Figure 2.9).
# Used four times by FOUR_CMGs.yaml. The inertia about the gimbal axis is
# J_g = hub zz + radial_inertia = 0.001000949 kg m^2, the momentum
# h = spin_inertia * spin_rate = 5.000027 N m s.
# Data fitted to the guide's listing of section 3.7 by
# scripts/fit_four_cmgs.py (not the original SDT data, which are not public);
# see docs/examples.md for what each printed number fixes.
hub:
  name: Gimbal
  mass: 1.5
  inertia: {xx: 0.0006, yy: 0.0006, zz: 0.0003002847}
appendages:
  - name: Wheel
    anchor: [0, 0, 0]
    orientation: {axis: [0, 1, 0], angle: 90}   # z_w along the fork's x axis
    body:
      type: spinner
      mass: 1
      spin_rate: 3964.513           # rad/s
      spin_inertia: 0.001261196          # I_w (kg m^2)
      radial_inertia: 0.0007006643        # I_r (kg m^2)
