$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the axle-whine pipeline. SI units unless the key names its unit. Every key has
  a description, a unit ("-" for dimensionless) and a range. A study case is a set of overrides of
  this baseline; the merged parameters of every case are validated against this schema too.
type: object
additionalProperties: false
required: [run, gear_set, gear_sets, operating, system, layout, tooth_contact, loaded_contact, mesh,
           dynamics, bearings,
           shaft_bearing, propeller_shaft, housing, acoustics]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  angle: {type: number, minimum: -3.1416, maximum: 3.1416}
  harmonic:
    type: object
    additionalProperties: false
    required: [order, amplitude, phase]
    properties:
      order: {type: integer, minimum: 1, maximum: 20, description: harmonic order of the mesh frequency, unit: "-"}
      amplitude: {type: number, minimum: 0, description: peak amplitude, unit: "m (TE) or - (relative stiffness)"}
      phase: {$ref: "#/$defs/angle", description: phase of the harmonic, unit: rad}
  gear_member:
    type: object
    additionalProperties: false
    required: [teeth, spiral_angle, pitch_angle, pitch_radius, face_width, hand]
    properties:
      teeth: {type: integer, minimum: 3, maximum: 200, description: number of teeth, unit: "-"}
      spiral_angle: {type: number, minimum: 0, maximum: 1.2, description: mean spiral angle, unit: rad}
      pitch_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5708, description: pitch cone angle, unit: rad}
      pitch_radius: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: mean pitch radius, unit: m}
      face_width: {type: number, exclusiveMinimum: 0, maximum: 0.3, description: face width, unit: m}
      hand: {enum: [left, right], description: hand of spiral, unit: "-"}
  gear_set:
    type: object
    additionalProperties: false
    required: [offset, backlash_mm, pressure_angle_concave_deg, pressure_angle_convex_deg, pinion, gear]
    properties:
      offset: {type: number, minimum: 0, maximum: 0.2, description: "hypoid offset E (gear axis above the pinion axis)", unit: m}
      backlash_mm: {type: number, minimum: 0, maximum: 2, description: "total circumferential backlash; the model uses half of it (b_c of eq 3.5)", unit: mm}
      pressure_angle_concave_deg: {type: number, exclusiveMinimum: 0, maximum: 40, description: pressure angle of the pinion concave flank, unit: deg}
      pressure_angle_convex_deg: {type: number, exclusiveMinimum: 0, maximum: 40, description: pressure angle of the pinion convex flank, unit: deg}
      pinion: {$ref: "#/$defs/gear_member", description: pinion blank data}
      gear: {$ref: "#/$defs/gear_member", description: gear (ring gear) blank data}
  support:
    type: object
    additionalProperties: false
    required: [lateral, axial, bending]
    properties:
      lateral: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: lumped support stiffness in the body x and z directions, unit: N/m}
      axial: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: lumped support stiffness along the spin axis, unit: N/m}
      bending: {type: number, exclusiveMinimum: 0, maximum: 1.0e+11, description: lumped tilt (bending) support stiffness about x and z, unit: N m/rad}
  support_scale:
    type: object
    additionalProperties: false
    required: [lateral, axial, bending]
    properties:
      lateral: {type: number, exclusiveMinimum: 0, maximum: 1000, description: factor on the support's x and z terms, unit: "-"}
      axial: {type: number, exclusiveMinimum: 0, maximum: 1000, description: factor on the support's axial (y) terms, unit: "-"}
      bending: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "factor on the support's tilt (th_x, th_z) terms", unit: "-"}
  body:
    type: object
    additionalProperties: false
    required: [mass, polar_inertia, bending_inertia, shaft_torsional_stiffness, support, support_scale]
    properties:
      mass: {type: number, exclusiveMinimum: 0, maximum: 1000, description: body mass, unit: kg}
      polar_inertia: {type: number, exclusiveMinimum: 0, maximum: 100, description: moment of inertia about the spin axis, unit: kg m^2}
      bending_inertia: {type: number, exclusiveMinimum: 0, maximum: 100, description: diametral moment of inertia, unit: kg m^2}
      shaft_torsional_stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9, description: "torsional shaft spring to the driver (pinion, k_pyr) or the load (gear, k_gyr)", unit: N m/rad}
      support: {$ref: "#/$defs/support", description: diagonal lumped support stiffness (Table 6.1)}
      support_scale: {$ref: "#/$defs/support_scale", description: "factors on the blocks of the lumped support (either model), K' = S K S with S = diag(sqrt(factor)): a study's scaling of the bearing stiffness"}
  bearing:
    type: object
    additionalProperties: false
    required: [rollers, roller_length, roller_large_diameter, cup_angle_deg, width,
               outer_raceway_diameter, inner_raceway_diameter, cup_inner_diameter, thrust_centre_distance]
    properties:
      rollers: {type: integer, minimum: 3, maximum: 200, description: number of rollers, unit: "-"}
      roller_length: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: roller length, unit: m}
      roller_large_diameter: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: roller large-end diameter, unit: m}
      cup_angle_deg: {type: number, minimum: 0, maximum: 45, description: cup (contact) angle, unit: deg}
      width: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: bearing width, unit: m}
      outer_raceway_diameter: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: outer diameter of the cup, unit: m}
      inner_raceway_diameter: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: bore diameter of the cone, unit: m}
      cup_inner_diameter: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: inner (raceway) diameter of the cup, unit: m}
      thrust_centre_distance: {type: number, minimum: 0, maximum: 0.2, description: distance of the effective load (thrust) centre, unit: m}
  fit_bound:
    type: array
    items: {type: number, minimum: -2, maximum: 2}
    minItems: 2
    maxItems: 2
  shaft_segment:
    type: array
    items: {type: number, minimum: -1, maximum: 1}
    minItems: 4
    maxItems: 4
    description: "[start, end, outer diameter, bore] along the body axis in fixed-frame coordinates"
    unit: m
  shaft_section:
    type: object
    additionalProperties: false
    required: [length, outer_radius, wall_thickness, density, youngs_modulus, poisson_ratio]
    properties:
      length: {type: number, exclusiveMinimum: 0, maximum: 5, description: section length, unit: m}
      outer_radius: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: tube outer radius, unit: m}
      wall_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: tube wall thickness, unit: m}
      density: {type: number, exclusiveMinimum: 0, maximum: 20000, description: density, unit: kg/m^3}
      youngs_modulus: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: Young's modulus, unit: Pa}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: Poisson's ratio, unit: "-"}

properties:
  run:
    type: object
    additionalProperties: false
    required: [studies]
    description: what `rule all` runs
    properties:
      studies:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string, pattern: "^[a-z0-9_]+$"}
        description: studies to expand, each config/studies/<name>.yaml
        unit: "-"
      results:
        type: string
        pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]*(/[A-Za-z0-9_][A-Za-z0-9_.-]*)*$"
        description: "folder of every output, log and benchmark, relative to the working directory (default results); the test configuration writes to its own. The tooth-compliance cache stays in results/cache, shared by every folder"
        unit: "-"
      local_memory_mb:
        type: integer
        minimum: 1000
        description: "memory the jobs running at once on this machine may declare together (their resources mem_mb; a job declaring more runs alone); Snakemake's --resources mem_mb overrides it; not applied on a cluster"
        unit: MB
      study_dir:
        type: string
        minLength: 1
        description: "folder of the study files (relative to the working directory); default the workflow's own config/studies (a project using the workflow as a module keeps its studies here)"
        unit: "-"
  gear_set: {enum: [A, B], description: gear set of the system (key of gear_sets), unit: "-"}
  gear_sets:
    type: object
    additionalProperties: false
    required: [A, B]
    description: blank data of the gear sets (parameters.md)
    properties:
      A: {$ref: "#/$defs/gear_set", description: "10x43 hypoid, Tables 3.1, 4.1, 6.1"}
      B: {$ref: "#/$defs/gear_set", description: "14x45 hypoid, Table 7.1"}
  operating:
    type: object
    additionalProperties: false
    required: [torque, speed_rpm, direction]
    description: operating point
    properties:
      torque: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: pinion input torque, unit: N m}
      speed_rpm: {type: number, exclusiveMinimum: 0, maximum: 20000, description: pinion speed, unit: rpm}
      direction: {enum: [drive, coast], description: forward (drive) or reverse (coast) loading, unit: "-"}
  system:
    type: object
    additionalProperties: false
    required: [driver_inertia, load_inertia, pinion, gear, mesh_damping_ratio, support_damping_ratio, gyroscopic, support_model, housing]
    description: lumped system parameters (Table 6.1)
    properties:
      driver_inertia: {type: number, exclusiveMinimum: 0, maximum: 1000, description: torsional inertia of the driver (engine side), unit: kg m^2}
      load_inertia: {type: number, exclusiveMinimum: 0, maximum: 1000, description: torsional inertia of the load (wheels), unit: kg m^2}
      pinion: {$ref: "#/$defs/body", description: pinion body}
      gear: {$ref: "#/$defs/body", description: gear body}
      mesh_damping_ratio: {type: number, minimum: 0, maximum: 1, description: "mesh damping ratio xi (eq 6.20)", unit: "-"}
      support_damping_ratio: {type: number, minimum: 0, maximum: 1, description: damping ratio of supports and torsional shafts, unit: "-"}
      gyroscopic: {type: boolean, description: include the gyroscopic matrix (eq 6.14), unit: "-"}
      support_model: {enum: [table, shaft_bearing, simply_supported], description: "lumped support stiffness: diagonal Table 6.1 values, the full 5x5 K_SB of the shaft-bearing model, or simply supported: the bearings' translational stiffness alone (no moment or coupling terms) at their real positions on the shaft-bearing model", unit: "-"}
      housing: {enum: [rigid, flexible], description: "bearings grounded on a rigid housing, or joined through the shaft-bearing two-port to the Craig-Bampton housing (eq 7.14; needs support_model shaft_bearing)", unit: "-"}
  layout:
    type: object
    additionalProperties: false
    required: [pinion_body_centre_y, pinion_bearing_y, gear_body_centre_x, gear_bearing_x,
               bearing_spacing_scale]
    description: positions in the fixed frame (Y along the pinion axis, gear axis parallel to X at z = offset)
    properties:
      pinion_body_centre_y: {type: number, minimum: -1, maximum: 1, description: pinion body centre on the pinion axis, unit: m}
      pinion_bearing_y:
        type: array
        items: {type: number, minimum: -1, maximum: 2}
        minItems: 2
        maxItems: 2
        description: "centres of bearing 1 (head) and 2 (tail) on the pinion axis, both behind the pinion head"
        unit: m
      gear_body_centre_x: {type: number, minimum: -1, maximum: 1, description: gear body centre on the gear axis, unit: m}
      gear_bearing_x:
        type: array
        items: {type: number, minimum: -1, maximum: 1}
        minItems: 2
        maxItems: 2
        description: centres of bearings 3 and 4 on the gear axis, either side of the gear
        unit: m
      bearing_spacing_scale:
        type: object
        additionalProperties: false
        required: [pinion, gear]
        description: scale of each pair's bearing spacing about its centre in the shaft-bearing model (the housing seats stay)
        properties:
          pinion: {type: number, exclusiveMinimum: 0, maximum: 3, description: "scale of the bearing 1-2 spacing", unit: "-"}
          gear: {type: number, exclusiveMinimum: 0, maximum: 3, description: "scale of the bearing 3-4 spacing", unit: "-"}
  tooth_contact:
    type: object
    additionalProperties: false
    required: [method, working_depth_factor, gear_addendum_fraction, cutter_radius, blade_groups,
               pitch_apexes, grid, roll_angles, pairs, marking_compound, ease_off, misalignment,
               mounting, system]
    description: hypoid tooth surfaces and tooth contact analysis
    properties:
      method: {enum: [face_milled, face_hobbed], description: gear cutting method, unit: "-"}
      working_depth_factor: {type: number, minimum: 1.0, maximum: 2.5, description: working depth in mean normal modules, unit: "-"}
      gear_addendum_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: gear addendum over working depth, unit: "-"}
      cutter_radius:
        type: object
        additionalProperties: false
        required: [face_milled, face_hobbed]
        description: cutter blade radius at the mean point, per method
        properties:
          face_milled: {type: number, minimum: 0.02, maximum: 0.5, description: face-milling cutter radius, unit: m}
          face_hobbed: {type: number, minimum: 0.02, maximum: 0.5, description: face-hobbing cutter radius, unit: m}
      blade_groups: {type: integer, minimum: 1, maximum: 30, description: face-hobbing blade groups, unit: "-"}
      pitch_apexes: {enum: [beyond, crossing], description: "tangency branch of the pitch cones of an offset pair: eq 2.2 (apexes beyond the mean point) or Gleason's layout (apexes near the crossing point)", unit: "-"}
      grid:
        type: object
        additionalProperties: false
        required: [lengthwise, profile]
        description: pinion contact-cell grid
        properties:
          lengthwise: {type: integer, minimum: 5, maximum: 101, description: cells along the face, unit: "-"}
          profile: {type: integer, minimum: 5, maximum: 51, description: cells in profile, unit: "-"}
      roll_angles: {type: integer, minimum: 3, maximum: 256, description: roll angles per mesh cycle, unit: "-"}
      pairs: {type: array, items: {type: integer, minimum: -5, maximum: 5}, minItems: 1, uniqueItems: true, description: tooth-pair indices in reach, unit: "-"}
      marking_compound: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: marking-compound film thickness of the bearing pattern, unit: m}
      ease_off:
        type: object
        additionalProperties: false
        required: [lengthwise, profile, bias]
        description: "pinion ease-off delta = c_l xi^2 + c_p eta^2 + c_b xi eta"
        properties:
          lengthwise: {type: number, minimum: 0, maximum: 10, description: lengthwise crowning c_l, unit: 1/m}
          profile: {type: number, minimum: 0, maximum: 50, description: profile crowning c_p, unit: 1/m}
          bias: {type: number, minimum: -10, maximum: 10, description: bias c_b, unit: 1/m}
      misalignment:
        type: object
        additionalProperties: false
        required: [offset, pinion_axial, gear_axial, shaft_angle]
        description: assembly errors of the gear pair
        properties:
          offset: {type: number, minimum: -1.0e-3, maximum: 1.0e-3, description: "Delta E along +Z_f", unit: m}
          pinion_axial: {type: number, minimum: -1.0e-3, maximum: 1.0e-3, description: "Delta H along +Y_f", unit: m}
          gear_axial: {type: number, minimum: -1.0e-3, maximum: 1.0e-3, description: "Delta Q along the gear axis", unit: m}
          shaft_angle: {type: number, minimum: -0.01, maximum: 0.01, description: "Delta Sigma", unit: rad}
      mounting: {type: string, enum: [rigid, system], description: "mounting of the loaded contact: rigid, or at the position the axle's deflections under the mesh load give (shafts, bearings and, for system.housing flexible, the housing seats; a fixed point in the loaded_tca job)", unit: "-"}
      system:
        type: object
        additionalProperties: false
        required: [tolerance_misalignment, tolerance_force, max_iterations, iteration_roll_angles]
        description: "the mounting fixed point of tooth_contact.mounting: system"
        properties:
          tolerance_misalignment: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4, description: "largest change of Delta E, Delta H, Delta Q (and Delta Sigma times 0.1 m) between loaded contacts at convergence", unit: m}
          tolerance_force: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: largest relative change of the mesh force and moment between loaded contacts at convergence, unit: "-"}
          max_iterations: {type: integer, minimum: 2, maximum: 50, description: loaded contacts allowed in the loop, unit: "-"}
          iteration_roll_angles: {type: integer, minimum: 2, maximum: 101, description: roll angles per mesh cycle of the loop's loaded contacts (the final one uses tooth_contact.roll_angles), unit: "-"}
  loaded_contact:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, grid, refine, reach, fe, sweep_torques, compliance, solid]
    description: loaded tooth contact analysis by influence coefficients
    properties:
      sweep_torques: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}, minItems: 2, maxItems: 50, description: pinion torques of the mesh-stiffness-vs-torque sweep (ltca_torque_sweep rule), unit: N m}
      youngs_modulus: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: gear Young's modulus, unit: Pa}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: gear Poisson's ratio, unit: "-"}
      grid:
        type: object
        additionalProperties: false
        required: [lengthwise, profile]
        description: pinion cells of the TCA that feeds the LTCA
        properties:
          lengthwise: {type: integer, minimum: 5, maximum: 201, description: cells along the face, unit: "-"}
          profile: {type: integer, minimum: 5, maximum: 101, description: cells in profile, unit: "-"}
      refine: {type: array, items: {type: integer, minimum: 1, maximum: 10}, minItems: 2, maxItems: 2, description: "spline refinement of the separation field (lengthwise, profile)", unit: "-"}
      reach: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: largest unloaded separation of a potential contact cell, unit: m}
      fe:
        type: object
        additionalProperties: false
        required: [n_arc, n_face, mesh_size, flank_mesh_size, rim_depth, clearance]
        description: FE model of the tooth with its rim segment
        properties:
          n_arc: {type: integer, minimum: 1, maximum: 20, description: flank load patches along the profile, unit: "-"}
          n_face: {type: integer, minimum: 1, maximum: 40, description: flank load patches along the face, unit: "-"}
          mesh_size: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: tooth element size, unit: m}
          flank_mesh_size: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: element size on the loaded flank, unit: m}
          rim_depth: {type: number, exclusiveMinimum: 0, maximum: 10, description: rim depth below the root circle, unit: normal modules}
          clearance: {type: number, minimum: 0, maximum: 1, description: root clearance of the virtual teeth, unit: normal modules}
      compliance: {enum: [solid, virtual_spur], description: "tooth compliance model: solid sector of the generated teeth with rim and blank, or virtual spur teeth", unit: "-"}
      solid:
        type: object
        additionalProperties: false
        required: [teeth, stations, profile, across, gap, fillet, rim, rim_depth, web, gear_web_depth, pinion_web_depth, cuts, flare, n_arc, n_face, opposite_flank]
        description: solid sector of the generated teeth, rim and blank (gears/solid_sector.py)
        properties:
          teeth: {type: integer, minimum: 5, maximum: 15, description: teeth in the sector (odd), unit: "-"}
          stations: {type: integer, minimum: 5, maximum: 60, description: flank grid stations toe to heel, unit: "-"}
          profile: {type: integer, minimum: 3, maximum: 30, description: flank grid rows over the active profile, unit: "-"}
          across: {type: integer, minimum: 2, maximum: 20, description: cells across a tooth (even), unit: "-"}
          gap: {type: integer, minimum: 2, maximum: 20, description: cells across a tooth space (even), unit: "-"}
          fillet: {type: integer, minimum: 1, maximum: 10, description: cell layers from the root to the active flank, unit: "-"}
          rim: {type: integer, minimum: 1, maximum: 20, description: cell layers of the rim, unit: "-"}
          rim_depth: {type: number, exclusiveMinimum: 0, maximum: 20, description: "rim depth below the root (the rim region; the mounting when there is no web)", unit: normal modules}
          web: {type: integer, minimum: 0, maximum: 20, description: cell layers of the web/blank from the rim to the mounting (0 = no web), unit: "-"}
          gear_web_depth: {type: number, minimum: 0, maximum: 20, description: "smallest web depth below the rim to the ring gear's back face, clamped on the case flange (0 = no web)", unit: normal modules}
          pinion_web_depth: {type: number, minimum: 0, maximum: 20, description: "smallest web depth below the rim to the pinion's clamped core cylinder (0 = no web: the rim's bottom clamped)", unit: normal modules}
          cuts: {enum: [cyclic, free], description: "the sector's cut faces: tied by the sector's rotation or free", unit: "-"}
          flare: {type: number, minimum: 0, exclusiveMaximum: 1, description: fillet flare at the root, unit: fraction of the half tooth space}
          n_arc: {type: integer, minimum: 1, maximum: 20, description: load patches per flank along the profile, unit: "-"}
          n_face: {type: integer, minimum: 1, maximum: 40, description: load patches per flank along the face, unit: "-"}
          opposite_flank: {enum: [generated, mirrored], description: "the teeth's other flanks: the members' other generated flanks (mirrored where the pinion's conjugate does not exist) or the loaded flank mirrored", unit: "-"}
  mesh:
    type: object
    additionalProperties: false
    required: [model, excitation, stiffness, te_harmonics, stiffness_harmonics]
    description: mesh model and its excitation
    properties:
      excitation: {enum: [config, ltca], description: "where the pitch_cone and unloaded_tca models take k_m(phi) (and the pitch cone eps0(phi)): the keys below (config) or the loaded TCA of the case at its torque (ltca)", unit: "-"}
      model: {enum: [pitch_cone, unloaded_tca, ltca], description: "mesh model: pitch_cone (eq 2.1-2.4), unloaded_tca (eq 2.5) or ltca (eq 2.6-2.10)", unit: "-"}
      stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+11, description: mean mesh stiffness k_m, unit: N/m}
      te_harmonics:
        type: array
        items: {$ref: "#/$defs/harmonic"}
        maxItems: 20
        description: unloaded translational TE along the line of action, by mesh harmonic
        unit: m
      stiffness_harmonics:
        type: array
        items: {$ref: "#/$defs/harmonic"}
        maxItems: 20
        description: "relative mesh-stiffness variation by mesh harmonic, k_m (1 + sum a_n cos(n theta + phi_n))"
        unit: "-"
  dynamics:
    type: object
    additionalProperties: false
    required: [frequency_max_hz, n_frequencies, gyro_speed, lti_excitation, spectrum_max_hz, modes_max_hz, nonlinear]
    description: numerical settings of the dynamics stage
    properties:
      frequency_max_hz: {type: number, exclusiveMinimum: 0, maximum: 20000, description: upper end of the mesh-frequency sweep, unit: Hz}
      modes_max_hz: {type: number, minimum: 0, maximum: 100000, description: "highest system mode written (with substructures) when above 1.5 x frequency_max_hz; 0 for that", unit: Hz}
      spectrum_max_hz: {type: number, exclusiveMinimum: 0, maximum: 100000, description: "upper end of the spectra of the nonlinear response and its bearing forces (files and figures)", unit: Hz}
      n_frequencies: {type: integer, minimum: 10, maximum: 100000, description: number of frequencies of the sweep, unit: "-"}
      gyro_speed: {enum: [fixed, tracking], description: "gyroscopic matrix at the operating speed (fixed) or at the speed of each mesh frequency (tracking)", unit: "-"}
      lti_excitation: {enum: [loaded_te, unloaded_te], description: "TE driving the LTI model: the static loaded TE e_L of the mesh table (linearisation of eq 5.13 about the static loaded state) or the unloaded eps0", unit: "-"}
      nonlinear:
        type: object
        additionalProperties: false
        required: [mesh_cycles, settle_cycles, steps_per_cycle, mesh_points, bearing_stiffness, steady_state]
        description: time integration of eq 3.5 at the operating speed
        properties:
          bearing_stiffness: {enum: [mean, time_varying], description: "bearing supports: the mean K_SB at the static state, or with the bearings' K(t) over their roller passes about it (needs system.support_model shaft_bearing, system.housing rigid)", unit: "-"}
          mesh_points: {enum: [single, multi], description: "mesh springs: one at the mean mesh point (single) or one per tooth pair from the loaded-TCA multi-point condensation (multi, eq 5.1-5.5)", unit: "-"}
          mesh_cycles: {type: integer, minimum: 2, maximum: 100000, description: mesh cycles integrated, unit: "-"}
          settle_cycles: {type: integer, minimum: 0, maximum: 100000, description: leading mesh cycles discarded as transient (fewer than mesh_cycles), unit: "-"}
          steps_per_cycle: {type: integer, minimum: 16, maximum: 100000, description: time steps per mesh cycle, unit: "-"}
          steady_state: {enum: [time_integration, shooting], description: "periodic steady state: time integration of mesh_cycles past settle_cycles, or shooting for the mesh-periodic orbit (repeated over the kept cycles; falls back to time integration, logged, with bearing K(t) or without a stable periodic orbit)", unit: "-"}
  bearings:
    type: object
    additionalProperties: false
    required: [model, axial_clearance_mm, pair_axial_clearance_mm, youngs_modulus, poisson_ratio, crown_drop_mm, slices,
               time_variation, pinion_head, pinion_tail, gear]
    description: tapered roller bearings (Tables 4.2-4.3)
    properties:
      model: {enum: [rigid_ring, flexible_ring], description: bearing load-deflection model, unit: "-"}
      axial_clearance_mm: {type: number, minimum: -1, maximum: 1, description: "axial internal clearance (negative = preload)", unit: mm}
      pair_axial_clearance_mm:
        type: object
        additionalProperties: false
        required: [pinion, gear]
        description: per-pair overrides of axial_clearance_mm
        properties:
          pinion: {type: [number, "null"], minimum: -1, maximum: 1, description: "axial clearance of the pinion pair (null = axial_clearance_mm)", unit: mm}
          gear: {type: [number, "null"], minimum: -1, maximum: 1, description: "axial clearance of the gear pair (null = axial_clearance_mm)", unit: mm}
      youngs_modulus: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: Young's modulus of rollers and rings, unit: Pa}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: Poisson's ratio of rollers and rings, unit: "-"}
      crown_drop_mm: {type: number, minimum: 0, maximum: 0.05, description: circular roller crown drop at each roller end, unit: mm}
      slices: {type: integer, minimum: 1, maximum: 100, description: slices per roller along its contact line, unit: "-"}
      time_variation:
        type: object
        additionalProperties: false
        required: [models, periods, steps_per_period]
        description: bearing stiffness over the cage rotation (ch4)
        properties:
          models: {type: array, items: {enum: [rigid_ring, flexible_ring]}, minItems: 1, uniqueItems: true, description: bearing models run side by side, unit: "-"}
          periods: {type: integer, minimum: 1, maximum: 20, description: roller-pass periods of the pinion head bearing, unit: "-"}
          steps_per_period: {type: integer, minimum: 1, maximum: 500, description: cage steps per roller-pass period, unit: "-"}
      pinion_head: {$ref: "#/$defs/bearing", description: "pinion head bearing (bearing 1)"}
      pinion_tail: {$ref: "#/$defs/bearing", description: "pinion tail bearing (bearing 2)"}
      gear: {$ref: "#/$defs/bearing", description: "each differential bearing (bearings 3 and 4)"}
  shaft_bearing:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, pinion_shaft, gear_carrier, tolerance, max_iterations]
    description: static beam model of the pinion shaft and the differential carrier on their bearings (eq 6.23-6.24)
    properties:
      youngs_modulus: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: shaft Young's modulus, unit: Pa}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: shaft Poisson's ratio, unit: "-"}
      pinion_shaft: {type: array, items: {$ref: "#/$defs/shaft_segment"}, minItems: 1, maxItems: 30, description: "contiguous pinion shaft segments along Y_f covering the mesh point, the body centre and both bearings", unit: m}
      gear_carrier: {type: array, items: {$ref: "#/$defs/shaft_segment"}, minItems: 1, maxItems: 30, description: contiguous carrier segments along X_f, unit: m}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6, description: relative residual of the load-stiffness iteration, unit: "-"}
      max_iterations: {type: integer, minimum: 1, maximum: 1000, description: iteration limit, unit: "-"}
  support_fit:
    type: object
    additionalProperties: false
    required: [pinion_head, pinion_seat_half_length, pinion_flange_y, pinion_spline_diameter,
               gear_hub_overhang, gear_hub_inboard, gear_hub_bore, gear_case_bore_ratio, bounds]
    description: "identification of the shaft and bearing layout from the diagonal supports (Table 6.1): kept geometry and the bounds of the fitted parameters"
    properties:
      pinion_head: {$ref: "#/$defs/shaft_segment", description: "pinion head segment on Y_f (start, end, outer diameter, bore)", unit: m}
      pinion_seat_half_length: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: half length of each pinion bearing seat about its load centre, unit: m}
      pinion_flange_y: {type: number, minimum: -1, maximum: 2, description: "companion-flange end of the pinion spline on Y_f, where the torque is held", unit: m}
      pinion_spline_diameter: {type: number, exclusiveMinimum: 0, maximum: 0.3, description: pinion spline diameter, unit: m}
      gear_hub_overhang: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: carrier hub length outboard of each differential bearing load centre, unit: m}
      gear_hub_inboard: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: carrier hub length inboard of each differential bearing load centre, unit: m}
      gear_hub_bore: {type: number, minimum: 0, maximum: 0.3, description: carrier hub bore (axle shafts), unit: m}
      gear_case_bore_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, description: differential case bore over its outer diameter, unit: "-"}
      bounds:
        type: object
        additionalProperties: false
        required: [pinion_body_centre_y, gear_body_centre_x, pinion_head_bearing_y, pinion_bearing_spacing, pinion_seat_diameter, pinion_spacer_diameter, gear_bearing_3_x, gear_bearing_4_x, gear_hub_diameter, gear_case_diameter, axial_clearance]
        description: "(lower, upper) of each fitted parameter; lower == upper holds it"
        unit: m
        properties:
          pinion_body_centre_y: {$ref: "#/$defs/fit_bound", description: "pinion body centre on Y_f", unit: m}
          gear_body_centre_x: {$ref: "#/$defs/fit_bound", description: "gear body centre on X_f", unit: m}
          pinion_head_bearing_y: {$ref: "#/$defs/fit_bound", description: "load centre of pinion bearing 1 (head) on Y_f", unit: m}
          pinion_bearing_spacing: {$ref: "#/$defs/fit_bound", description: "distance between the load centres of pinion bearings 1 and 2", unit: m}
          pinion_seat_diameter: {$ref: "#/$defs/fit_bound", description: "diameter of both pinion bearing seats", unit: m}
          pinion_spacer_diameter: {$ref: "#/$defs/fit_bound", description: "pinion shaft diameter between the seats", unit: m}
          gear_bearing_3_x: {$ref: "#/$defs/fit_bound", description: "load centre of gear bearing 3 on X_f", unit: m}
          gear_bearing_4_x: {$ref: "#/$defs/fit_bound", description: "load centre of gear bearing 4 on X_f", unit: m}
          gear_hub_diameter: {$ref: "#/$defs/fit_bound", description: "outer diameter of the carrier hubs (bearing seats)", unit: m}
          gear_case_diameter: {$ref: "#/$defs/fit_bound", description: "outer diameter of the differential case", unit: m}
          axial_clearance: {$ref: "#/$defs/fit_bound", description: "end play of each bearing pair (negative: preload)", unit: m}
  propeller_shaft:
    type: object
    additionalProperties: false
    required: [coupled, sections, coupling_stiffness, coupling_lever, cutoff_hz, far_end_stiffness,
               element_length, modal_damping_ratio, campbell_speeds_rpm]
    description: propeller shaft (Table 6.2)
    properties:
      sections:
        type: array
        items: {$ref: "#/$defs/shaft_section"}
        minItems: 1
        maxItems: 10
        description: hollow sections from the pinion end
        unit: "-"
      coupling_stiffness: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: "universal-joint radial coupling stiffness K_coup (eq 6.26)", unit: N/m}
      coupling_lever: {type: number, minimum: 0, maximum: 2, description: "distance L from the pinion shaft end to the pinion mass centre (eq 6.26)", unit: m}
      cutoff_hz: {type: number, exclusiveMinimum: 0, maximum: 100000, description: Craig-Bampton cut-off of fixed-interface modes, unit: Hz}
      coupled: {type: boolean, description: couple the propeller shaft to the pinion through the universal joint, unit: "-"}
      far_end_stiffness: {type: number, minimum: 0, maximum: 1.0e+12, description: lateral universal-joint spring at the transmission end, unit: N/m}
      element_length: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: largest shaft element length, unit: m}
      modal_damping_ratio: {type: number, minimum: 0, exclusiveMaximum: 1, description: damping ratio of the shaft's Craig-Bampton modes, unit: "-"}
      campbell_speeds_rpm: {type: array, items: {type: number, minimum: 0, maximum: 50000}, minItems: 1, maxItems: 100, description: spin speeds of the Campbell diagram, unit: rpm}
  housing:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, density, bowl_inner_radius, bowl_length, bowl_centre_x,
               wall_thickness, nose_outer_radius, nose_length, tube_outer_radius, tube_length,
               mesh_size, end_wall_thickness, fillet_radius, seat_relief, shoulder_depth,
               boss_thickness, flange_radius, flange_thickness, modal_damping_ratio, cutoff_hz,
               response_cutoff_hz, frf_max_hz, frf_step_hz, source, import, geometry, mounting, carrier,
               convergence]
    description: parametric axle housing (parameters.md "Housing")
    properties:
      source: {enum: [parametric, step, mesh], description: "the housing: the parametric CAD of the keys below, or the user's own from housing.import.file (a STEP solid meshed at mesh_size, or a volume mesh used as it is)", unit: "-"}
      import:
        type: object
        additionalProperties: false
        required: [file, length_unit, seats, fixed_group, fixed_boxes, nose_point]
        description: "the user's housing (housing.source step or mesh): its file, units, bearing seats, fixed interface and nose point"
        properties:
          file: {type: string, minLength: 1, description: "STEP (.step, .stp) or volume mesh (.msh, .inp, .bdf, .nas, .vtu) of tetrahedra, relative to the project directory", unit: "-"}
          length_unit: {type: number, exclusiveMinimum: 0, maximum: 1, description: "metres per length unit of the file's coordinates (1e-3 for millimetres); a STEP is read in OpenCASCADE's millimetres (1e-3 for CAD files), except one of housing.geometry.write_step, whose coordinates are metres (1)", unit: m}
          seats:
            type: array
            minItems: 4
            maxItems: 4
            description: "bearing seat bores of bearings 1-4 (pinion head, pinion tail, gear 3, gear 4): the boundary faces on each cylinder"
            unit: m
            items:
              type: object
              additionalProperties: false
              required: [centre, axis, radius, width]
              properties:
                centre: {type: array, items: {type: number, minimum: -10, maximum: 10}, minItems: 3, maxItems: 3, description: bearing-sleeve centre on the bore axis, unit: m}
                axis: {type: array, items: {type: number, minimum: -1, maximum: 1}, minItems: 3, maxItems: 3, description: bore axis direction, unit: "-"}
                radius: {type: number, exclusiveMinimum: 0, maximum: 1, description: bore radius (bearing outer-raceway radius), unit: m}
                width: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: seat width along the axis, unit: m}
          fixed_group: {type: string, description: "node or element group of the file holding the fixed interface ('' to name it by fixed_boxes)", unit: "-"}
          fixed_boxes:
            type: array
            description: "boxes [[x, y, z]_min, [x, y, z]_max] holding the fixed interface faces (used when fixed_group is '')"
            items:
              type: array
              minItems: 2
              maxItems: 2
              items: {type: array, items: {type: number, minimum: -10, maximum: 10}, minItems: 3, maxItems: 3}
            unit: m
          nose_point: {type: array, items: {type: number, minimum: -10, maximum: 10}, minItems: 3, maxItems: 3, description: pinion-nose response point (the nearest skin node), unit: m}
      youngs_modulus: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: Young's modulus, unit: Pa}
      poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: Poisson's ratio, unit: "-"}
      density: {type: number, exclusiveMinimum: 0, maximum: 20000, description: density, unit: kg/m^3}
      bowl_inner_radius: {type: number, exclusiveMinimum: 0, maximum: 1, description: inner radius of the ring-gear bowl, unit: m}
      bowl_length: {type: number, exclusiveMinimum: 0, maximum: 1, description: axial length of the bowl, unit: m}
      bowl_centre_x: {type: number, minimum: -1, maximum: 1, description: bowl centre on the gear axis, unit: m}
      wall_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: wall thickness, unit: m}
      nose_outer_radius: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: outer radius of the pinion nose, unit: m}
      nose_length: {type: number, exclusiveMinimum: 0, maximum: 1, description: pinion nose length from the bowl, unit: m}
      tube_outer_radius: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: outer radius of the axle-tube stubs, unit: m}
      tube_length: {type: number, exclusiveMinimum: 0, maximum: 1, description: length of each axle-tube stub, unit: m}
      mesh_size: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: target element size of the solid mesh, unit: m}
      end_wall_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: thickness of the bowl end walls, unit: m}
      fillet_radius: {type: number, minimum: 0, maximum: 0.05, description: "nose-to-bowl outer fillet radius (0 for none)", unit: m}
      seat_relief: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: radial bore relief beside a bearing seat, unit: m}
      shoulder_depth: {type: number, exclusiveMinimum: 0, maximum: 0.03, description: depth of the shoulder between the pinion seats, unit: m}
      boss_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: radial thickness of the gear bearing bosses, unit: m}
      flange_radius: {type: number, exclusiveMinimum: 0, maximum: 0.3, description: radius of the nose end flange, unit: m}
      flange_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: thickness of the nose end flange, unit: m}
      modal_damping_ratio: {type: number, minimum: 0, maximum: 1, description: modal damping ratio of the housing, unit: "-"}
      cutoff_hz: {type: number, exclusiveMinimum: 0, maximum: 100000, description: highest housing mode kept, unit: Hz}
      response_cutoff_hz: {type: number, exclusiveMinimum: 0, maximum: 100000, description: highest housing mode of the forced-response basis (above the highest spectrum line with margin; residual flexibility covers the rest), unit: Hz}
      frf_max_hz: {type: number, exclusiveMinimum: 0, maximum: 100000, description: highest frequency of the pinion-nose accelerance FRF (at most response_cutoff_hz), unit: Hz}
      frf_step_hz: {type: number, exclusiveMinimum: 0, maximum: 100, description: frequency step of the pinion-nose accelerance FRF, unit: Hz}
      convergence:
        type: object
        additionalProperties: false
        required: [mesh_size_ratio, n_modes]
        description: the modal convergence check of the housing (rule housing_convergence)
        properties:
          mesh_size_ratio: {type: number, exclusiveMinimum: 1, maximum: 4, description: "the coarse mesh's element size over mesh_size", unit: "-"}
          n_modes: {type: integer, minimum: 1, maximum: 200, description: "modes compared (at most those of the response basis, to response_cutoff_hz)", unit: "-"}
      geometry: {enum: [carrier, bowl], description: "the parametric shape: the differential carrier of housing.carrier, or the plain bowl and nose", unit: "-"}
      mounting: {enum: [faces, tubes], description: "the carrier's fixed interface: the bolting faces of its axle-tube flanges, or the ends of tube_length stubs", unit: "-"}
      carrier:
        type: object
        additionalProperties: false
        required: [cover_plane_y, cover_flange_width, cover_flange_thickness, cover_depth, cover_thickness, rib_thickness, rib_height, nose_boss_thickness, tube_flange_radius, tube_flange_thickness]
        description: "the differential carrier (housing.geometry carrier): rear cover, ribs, nose bosses, axle-tube flanges"
        properties:
          cover_plane_y: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: distance of the rear cover flange's joint plane behind the gear axis, unit: m}
          cover_flange_width: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: width of the cover flange beyond the bowl's outline, unit: m}
          cover_flange_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: thickness of the cover flange, unit: m}
          cover_depth: {type: number, exclusiveMinimum: 0, maximum: 0.3, description: depth of the dished rear cover behind its flange, unit: m}
          cover_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: wall thickness of the rear cover, unit: m}
          rib_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: thickness of the nose and end-wall ribs, unit: m}
          rib_height: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: height of the ribs above the surface they stiffen, unit: m}
          nose_boss_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.05, description: radial thickening of the nose over each pinion bearing seat, unit: m}
          tube_flange_radius: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: outer radius of each axle-tube flange (mounting faces), unit: m}
          tube_flange_thickness: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: thickness of each axle-tube flange; its outer face is fixed (mounting faces), unit: m}
  acoustics:
    type: object
    additionalProperties: false
    required: [density, sound_speed, pressure, temperature_c, sphere_radius, elements_per_wavelength, spectrum, bem, maps]
    description: air and the ISO 3745 measurement sphere
    properties:
      density: {type: number, exclusiveMinimum: 0, maximum: 10, description: air density, unit: kg/m^3}
      sound_speed: {type: number, exclusiveMinimum: 0, maximum: 2000, description: speed of sound, unit: m/s}
      pressure: {type: number, exclusiveMinimum: 0, maximum: 2.0e+5, description: barometric pressure B, unit: Pa}
      temperature_c: {type: number, minimum: -50, maximum: 60, description: air temperature, unit: degC}
      sphere_radius: {type: number, exclusiveMinimum: 0, maximum: 20, description: "smallest radius of the ISO 3745 microphone sphere; the sphere is centred on the housing's reference box with radius max(this, 2 d0, lambda/4 at the lowest line)", unit: m}
      elements_per_wavelength: {type: number, minimum: 6, maximum: 50, description: minimum BEM elements per acoustic wavelength, unit: "-"}
      spectrum:
        type: object
        additionalProperties: false
        required: [orders, band_hz, step_hz, at_operating_speed]
        description: "lines of the sound-power spectrum: TE orders over a band, as a sweep or at the operating speed"
        properties:
          orders:
            type: array
            minItems: 1
            items: {type: integer, minimum: 1, maximum: 20}
            description: TE harmonic orders whose responses radiate
            unit: "-"
          band_hz:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, minimum: 0, maximum: 2.0e+4}
            description: "lowest and highest physical frequency of the spectrum"
            unit: Hz
          step_hz: {type: number, exclusiveMinimum: 0, maximum: 1000, description: frequency step of a sweep (ignored at the operating speed), unit: Hz}
          at_operating_speed: {type: boolean, description: "true: the harmonics of the operating mesh frequency; false: a sweep over the band", unit: "-"}
          speeds_rpm:
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 5.0e+4}
            description: "pinion speeds of an order map (set by a study's map block): every order at each speed's mesh frequency; empty: the band settings apply"
            unit: rpm
      bem:
        type: object
        additionalProperties: false
        required: [max_element_size, band_ratio, interpolation]
        description: "frequency bands of the BEM skin meshes (one mesh, one job per band)"
        properties:
          interpolation:
            type: object
            additionalProperties: false
            required: [node_spacing_hz, tolerance]
            description: "frequency interpolation of the microphone ATVs within a band: the BEM is solved at nodes (and every map frequency), the other lines are splined after removing the propagation delay; nodes are added until each node is predicted from the others within the tolerance"
            properties:
              node_spacing_hz: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: initial spacing of the BEM nodes in a band, unit: Hz}
              tolerance: {type: number, minimum: 0, maximum: 1, description: "largest leave-one-out relative error (Frobenius norm over microphones and basis shapes) of a node's ATVs; 0 solves the BEM at every line", unit: "-"}
          max_element_size: {type: number, exclusiveMinimum: 0, maximum: 1, description: "largest BEM element size (geometric fidelity of the coarse low-frequency mesh; finer meshes follow elements_per_wavelength)", unit: m}
          band_ratio: {type: number, exclusiveMinimum: 1, maximum: 4, description: "top-to-bottom frequency ratio of a band above the coarse mesh's range; each band is meshed for its highest line", unit: "-"}
      maps:
        type: object
        additionalProperties: false
        required: [frequencies_hz, n_polar, n_azimuth]
        description: "SPL maps on the measurement sphere and surface pressure fields, with the intensity cross-check of the ISO level"
        properties:
          frequencies_hz:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 2.0e+4}
            description: "map frequencies; each must be a line of the spectrum"
            unit: Hz
          n_polar: {type: integer, minimum: 2, maximum: 200, description: Gauss-Legendre polar angles of the sphere grid, unit: "-"}
          n_azimuth: {type: integer, minimum: 3, maximum: 400, description: uniform azimuths of the sphere grid, unit: "-"}
