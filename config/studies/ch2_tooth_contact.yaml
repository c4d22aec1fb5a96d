description: >
  Chapter 2 tooth surfaces and unloaded tooth contact: gear sets A and B, face-milled and
  face-hobbed, each with its flanks, contact path and pattern, and unloaded TE; plus the
  dynamics on the unloaded-TCA mesh model (gear set B with its Table 7.1 inertias and shafts).
  The source has no unloaded TCA of face-hobbed gears; the open model has.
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
  b_face_milled:
    gear_set: B
    system:
      pinion: {polar_inertia: 0.06, bending_inertia: 0.5, shaft_torsional_stiffness: 1.24e+4}
      gear: {polar_inertia: 2.0, bending_inertia: 2.0, shaft_torsional_stiffness: 3.739e+5}
    tooth_contact: {method: face_milled}
  b_face_hobbed:
    gear_set: B
    system:
      pinion: {polar_inertia: 0.06, bending_inertia: 0.5, shaft_torsional_stiffness: 1.24e+4}
      gear: {polar_inertia: 2.0, bending_inertia: 2.0, shaft_torsional_stiffness: 3.739e+5}
    tooth_contact: {method: face_hobbed}
  # Gleason's layout of gear set A (pitch apexes near the crossing point, tooth_contact.pitch_apexes):
  # both flanks regular, so the coast (pinion convex) flank runs too; eq 2.2's branch refuses it.
  a_gleason_drive:
    gear_set: A
    tooth_contact: {method: face_milled, pitch_apexes: crossing}
  a_gleason_coast:
    gear_set: A
    operating: {direction: coast}
    tooth_contact: {method: face_milled, pitch_apexes: crossing}
  a_gleason_coast_hobbed:
    gear_set: A
    operating: {direction: coast}
    tooth_contact: {method: face_hobbed, pitch_apexes: crossing}
