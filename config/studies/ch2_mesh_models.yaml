description: >
  Chapter 2 mesh formulations on gear set A (face-milled): the pitch-cone, unloaded-TCA and
  loaded-TCA mesh models at a light (100 N m) and a heavy (700 N m) pinion torque, well below and
  well above the rated 320 N m. The pitch-cone and unloaded-TCA models take the configured mesh
  stiffness and (pitch cone) TE; the LTCA computes both at each torque.
figures: [dynamics]
common:
  gear_set: A
  tooth_contact: {method: face_milled}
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
