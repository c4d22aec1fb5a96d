description: >
  Chapter 2 mesh formulations on gear set A (face-milled): the pitch-cone, unloaded-TCA and
  loaded-TCA mesh models at a light (100 N m) and a heavy (700 N m) pinion torque, well below and
  well above the rated 320 N m, and the multi-point (one spring per tooth pair) loaded-TCA mesh in
  the nonlinear dynamics. The pitch-cone and unloaded-TCA models take the mesh stiffness (and the
  pitch cone its TE) from the loaded TCA at the same torque (mesh.excitation: ltca), so the
  comparison differs only in the mesh point and line of action (fixed vs moving with the roll
  angle and the load). The k_m(T) sweep runs on the ltca_light case.
figures: [dynamics, mesh, torque_sweep]
common:
  gear_set: A
  tooth_contact: {method: face_milled}
  # chosen: k_m and TE of every model from the LTCA at the case's torque (see description);
  # mesh.excitation: config would give the light and heavy pitch-cone cases the same k_m.
  mesh: {excitation: ltca}
  # chosen: mesh frequencies to 4 kHz (the DMF spectra of the source reach 4 kHz)
  dynamics: {frequency_max_hz: 4000.0}
cases:
  pitch_cone_light:
    mesh: {model: pitch_cone}
    operating: {torque: 100.0}
  pitch_cone_heavy:
    mesh: {model: pitch_cone}
    operating: {torque: 700.0}
  unloaded_tca_light:
    mesh: {model: unloaded_tca}
    operating: {torque: 100.0}
  unloaded_tca_heavy:
    mesh: {model: unloaded_tca}
    operating: {torque: 700.0}
  ltca_light:
    mesh: {model: ltca}
    operating: {torque: 100.0}
  ltca_heavy:
    mesh: {model: ltca}
    operating: {torque: 700.0}
  ltca_multi_light:
    mesh: {model: ltca}
    operating: {torque: 100.0}
    dynamics: {nonlinear: {mesh_points: multi}}
  ltca_multi_heavy:
    mesh: {model: ltca}
    operating: {torque: 700.0}
    dynamics: {nonlinear: {mesh_points: multi}}
  # the loaded-TCA cases on face-hobbed teeth of the same set (tooth_contact.method overridden)
  ltca_light_face_hobbed:
    mesh: {model: ltca}
    operating: {torque: 100.0}
    tooth_contact: {method: face_hobbed}
  ltca_heavy_face_hobbed:
    mesh: {model: ltca}
    operating: {torque: 700.0}
    tooth_contact: {method: face_hobbed}
  ltca_multi_heavy_face_hobbed:
    mesh: {model: ltca}
    operating: {torque: 700.0}
    tooth_contact: {method: face_hobbed}
    dynamics: {nonlinear: {mesh_points: multi}}
