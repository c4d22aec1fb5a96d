description: >
  Chapter 3 integrated analysis of gear set A at 320 N m and 3000 rpm on the shaft-bearing
  supports: modes, DTE/DMF, nonlinear mesh and bearing forces, the housing's FE modes, the
  pinion-nose accelerance FRF to 4 kHz and the housing forced response at the mesh harmonics
  (TE orders 2-8 of the 500 Hz mesh frequency fall in the 1-4 kHz band).
figures: [dynamics, nonlinear_bearings, housing, acoustics]
common:
  gear_set: A
  operating: {torque: 320.0, speed_rpm: 3000.0}
  system: {support_model: shaft_bearing}
  # chosen: the loaded-TCA mesh (k_m, TE and mesh geometry at 320 N m): its TE carries all 8
  # harmonics, where the configured pitch-cone TE stops at order 3 and leaves the 4x-6x mesh
  # harmonics, where the housing modes cluster, unexcited
  mesh: {model: ltca}
  # chosen: the mesh harmonics at the operating speed in the spec's 1-4 kHz sound-power band;
  # the LTI grid (dynamics.frequency_max_hz 2 kHz, 1 Hz steps) holds the 500 Hz mesh frequency
  acoustics:
    spectrum: {orders: [1, 2, 3, 4, 5, 6, 7, 8], band_hz: [1000.0, 4000.0], step_hz: 20.0,
               at_operating_speed: true}
    # the spec's far-field SPL map at 6x the mesh frequency
    maps: {frequencies_hz: [3000.0], n_polar: 18, n_azimuth: 36}
cases:
  baseline: {}
