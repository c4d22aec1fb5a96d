description: >
  Chapter 2 tooth surfaces and unloaded tooth contact of gear set A, face-milled and
  face-hobbed: flanks, contact path and pattern, unloaded TE, and the dynamics on the
  unloaded-TCA mesh model. The source has no unloaded TCA of face-hobbed gears. Gear set B is
  left out for now: its unloaded TCA contact refinement does not converge yet (issue 4).
figures: [contact, dynamics]
common:
  mesh: {model: unloaded_tca}
cases:
  a_face_milled:
    gear_set: A
    tooth_contact: {method: face_milled}
  a_face_hobbed:
    gear_set: A
    tooth_contact: {method: face_hobbed}
