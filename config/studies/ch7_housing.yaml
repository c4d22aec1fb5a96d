description: >
  Chapter 7 housing flexibility on gear set B (Table 7.1, LTCA mesh at 350 N m and 3000 rpm, the
  shaft-bearing supports): the bearings grounded on a rigid housing, and the bearings on the
  Craig-Bampton model of the parametric housing (eq 7.14). Linear time-invariant response to the
  TE harmonics over mesh frequencies to 2 kHz, modes, dynamic mesh and bearing forces; TE and mesh stiffness over one mesh cycle; the
  housing's own modes; mesh stiffness, pairs in contact and the compliance split vs torque (the
  loaded TCA sweep of the rigid-housing case).
figures: [dynamics, mesh_cycle, torque_sweep, housing, acoustics]
common:
  gear_set: B
  mesh: {model: ltca}
  tooth_contact: {method: face_milled}
  operating: {torque: 350.0, speed_rpm: 3000.0}
  # chosen: the response basis to 1.5 x the 2 kHz band top (the baseline's 6 kHz serves ch3's
  # 4 kHz lines); the nose FRF over the study's band
  # chosen: a bowl 5 mm smaller in radius for set B's smaller ring gear (pitch radius 0.150 m
  # against set A's 0.168 m): at the baseline's 0.200 m and set B's zero offset, the bowl's outer
  # wall reaches y = 0.209 m along the pinion axis and would cover the first 2 mm of the head
  # bearing's seat (0.207-0.229 m at the identified layout)
  housing: {response_cutoff_hz: 3000.0, frf_max_hz: 2000.0, bowl_inner_radius: 0.195}
  system:
    support_model: shaft_bearing
    pinion: {polar_inertia: 0.06, bending_inertia: 0.5, shaft_torsional_stiffness: 1.24e+4}
    gear: {polar_inertia: 2.0, bending_inertia: 2.0, shaft_torsional_stiffness: 3.739e+5}
cases:
  rigid_housing:
    system: {housing: rigid}
  flexible_housing:
    system: {housing: flexible}
