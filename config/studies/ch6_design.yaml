description: >
  Chapter 6 design enhancement: case 1 raises the pinion bearing rotational stiffness 10x and the
  pinion bending inertia 2x; case 2 raises the pinion bearing translational (lateral and axial)
  and rotational stiffness 10x and the pinion bending inertia 3x. Gyroscopic moments and the
  propeller shaft are included in every case.
figures: [dynamics, acoustics]
common:
  system: {gyroscopic: true}
  propeller_shaft: {coupled: true}
  # the spec's sound power band: order 1 swept over 600-1200 Hz in 20 Hz steps; SPL maps at the
  # ~660 Hz (pinion bending) and ~1 kHz peaks
  acoustics:
    spectrum: {orders: [1], band_hz: [600.0, 1200.0], step_hz: 20.0, at_operating_speed: false}
    maps: {frequencies_hz: [660.0, 1020.0], n_polar: 18, n_azimuth: 36}
cases:
  baseline: {}
  case1:
    system: {pinion: {bending_inertia: 0.992, support: {bending: 3.1e+8}}}
  case2:
    system: {pinion: {bending_inertia: 1.488, support: {lateral: 8.8e+10, axial: 1.0e+10, bending: 3.1e+8}}}
