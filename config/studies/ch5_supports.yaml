description: >
  Chapter 5: component flexibility. The gear pair on rigid supports (support stiffness raised
  to 1e12 N/m and 1e10 N m/rad, i.e. simply supported bodies) against the axle system with
  flexible shafts and tapered roller bearings (the full K_SB of the shaft-bearing model).
common:
  operating: {torque: 320.0}
cases:
  rigid_supports:
    system:
      pinion: {support: {lateral: 1.0e+12, axial: 1.0e+12, bending: 1.0e+10}}
      gear: {support: {lateral: 1.0e+12, axial: 1.0e+12, bending: 1.0e+10}}
  flexible_supports:
    system: {support_model: shaft_bearing}
