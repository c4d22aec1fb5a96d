description: >
  Chapter 3 integrated analysis of gear set A at 320 N m and 3000 rpm on the shaft-bearing
  supports: modes, DTE/DMF, nonlinear mesh and bearing forces, and the housing's FE modes. The
  housing forced response, pinion-nose FRF and sound power join when those stages are wired in.
figures: [dynamics, nonlinear_bearings, housing]
common:
  gear_set: A
  operating: {torque: 320.0, speed_rpm: 3000.0}
  system: {support_model: shaft_bearing}
cases:
  baseline: {}
