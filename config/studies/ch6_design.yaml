description: >
  Chapter 6 design enhancement: case 1 raises the pinion bearing rotational stiffness 10x and the
  pinion bending inertia 2x; case 2 raises the pinion bearing translational (lateral and axial)
  and rotational stiffness 10x and the pinion bending inertia 3x. Gyroscopic moments and the
  propeller shaft are included in every case.
common:
  system: {gyroscopic: true}
  propeller_shaft: {coupled: true}
cases:
  baseline: {}
  case1:
    system: {pinion: {bending_inertia: 0.992, support: {bending: 3.1e+8}}}
  case2:
    system: {pinion: {bending_inertia: 1.488, support: {lateral: 8.8e+10, axial: 1.0e+10, bending: 3.1e+8}}}
