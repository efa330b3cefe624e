# A spacecraft whose two solar array wings come from finite-element results.
#
# solar_array_wing.f06 is the SOL 103 result (MYSTRAN 18.0.0) of solar_array_wing.bdf:
# a 4 m wing of 27 kg modelled as 20 CBAR elements along x, clamped at its root grid 1,
# with MEFFMASS, MPFACTOR and PARAM,GRDPNT,1 (docs/fe-import.md). Its basic frame is the
# wing's frame: each wing below is turned so that its x axis points away from the hub.
name: Spacecraft with FE solar arrays
hub:
  name: Platform
  mass: 800
  cg: [0, 0, 0.2]
  inertia: {xx: 600, yy: 650, zz: 500}
appendages:
  - name: Wing +Y
    anchor: [0, 1.0, 0]
    orientation: {axis: [0, 0, 1], angle: 90}      # x_a along +y
    body:
      type: flexible
      modes: {file: solar_array_wing.f06, max_frequency_hz: 30, damping: 0.005}
  - name: Wing -Y
    anchor: [0, -1.0, 0]
    orientation: {axis: [0, 0, 1], angle: -90}     # x_a along -y
    body:
      type: flexible
      modes: {file: solar_array_wing.f06, max_frequency_hz: 30, damping: 0.005}
