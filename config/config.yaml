# Baseline science parameters of the axle-whine pipeline (SI units unless the key says otherwise).
# Values are from the source's tables (see ../shared/spec/parameters.md); where the source gives
# none, the comment says "chosen" and why. Study files in config/studies/ override this baseline.
# Every key is described, with its unit and range, in workflow/schemas/config.schema.yaml.

run:
  # Studies expanded by `rule all`; each names config/studies/<study>.yaml.
  studies: [ch2_tooth_contact, ch2_mesh_models, ch3_integrated, ch4_preload, ch5_supports, ch6_gyroscopic, ch6_pinion_inertia, ch6_bearing_rotational,
            ch6_shaft_stiffness, ch6_design, ch7_housing, map_gear_set_a, ch8_sensitivity, ch8_robustness]
  # Folder of every result of the run (config/test/config.yaml gives the tiny run its own).
  results: results
  # chosen: memory the jobs running at once on this machine may declare together [MB] (an 8 GB
  # machine; the largest job, the housing reanalysis, peaks at 6.0 GB); not used on a cluster.
  local_memory_mb: 8000

# Gear set driving the system (key of gear_sets).
gear_set: A

gear_sets:
  A:  # 10x43 hypoid, Tables 3.1, 4.1, 6.1
    offset: 0.0318
    backlash_mm: 0.1
    # chosen: asymmetric hypoid pressure angles, 20 deg on the drive (pinion concave) side and
    # 23 deg on the coast (pinion convex) side, typical of automotive hypoid sets.
    pressure_angle_concave_deg: 20.0
    pressure_angle_convex_deg: 23.0
    pinion:
      teeth: 10
      spiral_angle: 0.803
      pitch_angle: 0.295
      pitch_radius: 0.048
      face_width: 0.0522
      hand: left
    gear:
      teeth: 43
      spiral_angle: 0.591
      pitch_angle: 1.269
      pitch_radius: 0.168
      face_width: 0.0478
      hand: right
  B:  # 14x45 hypoid, Table 7.1
    # chosen: Table 7.1 gives equal spiral angles (0.48 rad) and pitch angles 0.3 + 1.3 rad whose
    # sum exceeds pi/2 by the table's rounding; both hold only at (near-)zero offset, so the offset
    # is 0 and the pitch angles are those of the 14/45 ratio, atan(14/45) and pi/2 - atan(14/45).
    offset: 0.0
    backlash_mm: 0.1
    pressure_angle_concave_deg: 20.0
    pressure_angle_convex_deg: 23.0
    pinion:
      teeth: 14
      spiral_angle: 0.48
      pitch_angle: 0.301580
      # chosen: gear pitch radius 0.150 m, pinion radius from the ratio 14/45
      pitch_radius: 0.046667
      face_width: 0.06
      hand: left
    gear:
      teeth: 45
      spiral_angle: 0.48
      pitch_angle: 1.269216
      pitch_radius: 0.150
      face_width: 0.04
      hand: right

# Operating point (Table 6.1): pinion torque and speed, drive (forward) or coast (reverse).
operating:
  torque: 350.0
  speed_rpm: 3000.0
  direction: drive

# Lumped system, Table 6.1 (gear set A baseline).
system:
  driver_inertia: 2.613
  load_inertia: 5.16
  pinion:
    mass: 24.71
    polar_inertia: 0.0585
    bending_inertia: 0.496
    shaft_torsional_stiffness: 1.2e+4
    support:
      # Diagonal lumped support stiffness of Table 6.1; the shaft-bearing stage replaces it by a
      # full 5x5 matrix when system.support_model is shaft_bearing (the ch6 studies), whose
      # layout is identified from these values (support_fit).
      lateral: 8.8e+9
      axial: 1.0e+9
      # Table 6.1 value; section 6.4.2.4 of the source quotes 3.878e+6 N m/rad for the same term
      # (garbled unit label). The table value is the baseline and the target of the layout fit
      # (support_fit); the ch6 bearing study scales the support through support_scale.
      bending: 3.1e+7
    # Factors on the lateral, axial and bending blocks of the support (table or K_SB),
    # K' = S K S with S = diag(sqrt(factor)); the ch6 bearing studies scale them.
    support_scale: {lateral: 1.0, axial: 1.0, bending: 1.0}
  gear:
    mass: 122.67
    polar_inertia: 1.91
    bending_inertia: 2.07
    shaft_torsional_stiffness: 7.4e+4
    support:
      lateral: 1.3e+10
      axial: 2.3e+9
      bending: 9.8e+7
    support_scale: {lateral: 1.0, axial: 1.0, bending: 1.0}
  mesh_damping_ratio: 0.12
  support_damping_ratio: 0.02
  gyroscopic: true
  # Lumped support stiffness: `table` (the diagonal values above, Table 6.1) or `shaft_bearing`
  # (the full 5x5 K_SB of the shaft-bearing stage, eq 6.23-6.24, from the bearings' geometry).
  support_model: table
  # Housing under the bearings: `rigid` (bearings grounded, the supports above) or `flexible`
  # (each body's shaft and bearings as a two-port to the Craig-Bampton model of the parametric
  # housing, eq 7.14; needs support_model shaft_bearing). The rigid housing is the source's baseline.
  housing: rigid

# Positions in the fixed frame (Y along the pinion axis, gear axis parallel to X at z = offset).
# identified from Table 6.1 (rule support_fit, bounds in support_fit below): the source gives no
# layout; these are the overhung-pinion / straddled-gear positions whose K_SB comes closest to
# the Table 6.1 diagonal (ln residuals: pinion lateral -1.91, axial -0.39, bending -1.97; gear
# lateral -1.10, axial +0.41, bending -0.56); the gear bearings are held at the housing's bowl end
# walls. Before: pinion centre 0.175, bearings [0.235, 0.335]; gear centre 0.03.
layout:
  pinion_body_centre_y: 0.17143
  pinion_bearing_y: [0.21800, 0.26800]   # bearing 1 (head), bearing 2 (tail)
  gear_body_centre_x: 0.05999
  gear_bearing_x: [-0.095, 0.125]        # bearing 3, bearing 4
  # chosen: 1 (the positions above). Scale of each pair's bearing spacing about the pair's centre
  # in the shaft-bearing model only (K_SB, the mounting loop): the housing seats stay at the
  # positions above, so a design study can step the spacing without a new housing FE [-]
  bearing_spacing_scale: {pinion: 1.0, gear: 1.0}

# Hypoid tooth surfaces and tooth contact analysis (open-models.md section 1). The source gives
# no cutting data: the values below are documented choices.
tooth_contact:
  method: face_milled            # gear cutting: face_milled (tapered depth) | face_hobbed (uniform depth)
  working_depth_factor: 1.7      # chosen: working depth in mean normal modules
  gear_addendum_fraction: 0.22   # chosen: gear addendum / working depth (Gleason c1 ~ 0.226 for 10x43)
  cutter_radius: {face_milled: 0.1143, face_hobbed: 0.088}   # chosen: blade radius at the mean point [m]
  blade_groups: 5                # chosen: face-hobbing cutter starts
  # chosen: beyond, eq 2.2's tangency of the pitch cones (apexes beyond the mean point), which the
  # pitch-cone model uses; its limit normal lies 24.8 deg off the pitch plane, so set A's 23 deg
  # coast flank is refused. crossing: Gleason's layout (apexes near the crossing point, limit
  # normal 1.2 deg off), both flanks regular; the mean point moves 5.8 mm (ch2 "gleason" cases).
  pitch_apexes: beyond
  grid: {lengthwise: 21, profile: 11}   # pinion contact cells
  roll_angles: 21                # per mesh cycle, endpoint excluded
  pairs: [-2, -1, 0, 1, 2]       # tooth pairs in reach
  marking_compound: 6.35e-6      # bearing-pattern film thickness [m] (0.00025 in)
  # chosen: pinion ease-off delta = c_l xi^2 + c_p eta^2 + c_b xi eta [1/m] (about 14 um at the
  # toe and heel and 5 um at the tip of gear set A)
  ease_off: {lengthwise: 0.05, profile: 0.4, bias: 0.0}
  # assembly errors: Delta E, Delta H (pinion axial), Delta Q (gear axial) [m], Delta Sigma [rad]
  misalignment: {offset: 0.0, pinion_axial: 0.0, gear_axial: 0.0, shaft_angle: 0.0}
  # rigid: the loaded contact at the assembly errors above; system: also at the misalignments the
  # mesh load itself gives through the shafts, bearings and (system.housing: flexible) housing
  # seats, a fixed point solved in the loaded_tca job
  mounting: rigid
  system:
    # chosen: 0.1 um and 1e-4 are well below the micrometre deflections that move the pattern
    tolerance_misalignment: 1.0e-7
    tolerance_force: 1.0e-4
    max_iterations: 8
    # chosen: 7 equally spaced roll angles give the cycle-mean mesh point to 11 um and its line
    # of action to 5e-5 of the 21-angle mean (gear set A, 320 N m), which moves the deflection
    # misalignments by a few nm, at a third of the cost of 21 (5 angles: 15 um, 4e-5)
    iteration_roll_angles: 7

# Loaded tooth contact analysis (influence coefficients: FE tooth compliance of the virtual
# spur teeth of the mean normal section plus a Hertz/Boussinesq near field).
loaded_contact:
  youngs_modulus: 2.06e+11       # chosen: case-hardened gear steel [Pa]
  poisson_ratio: 0.3
  grid: {lengthwise: 41, profile: 17}   # pinion cells of the TCA feeding the LTCA (21 x 11 is too coarse)
  refine: [2, 3]                 # spline refinement of the TCA separation field (lengthwise, profile)
  # chosen: 1.4x the largest loaded approach of the sweep (1.60e-4 m, set A at 5 kN m with edge
  # contact, 1.63e-4 m with Delta H = 0.2 mm; set B 1.29e-4 m); cells separated by more than
  # this are left out (checked per roll angle) [m]
  reach: 2.2e-4
  # chosen: pinion torques of the k_m(T) sweep, from 1/16 of the rated 320 N m up to 5 kN m
  # (issue 16: the pinion's rating; the solid model carries it, 3-4 pairs on set A), denser at
  # light load where k_m rises fast (read only by the ltca_torque_sweep rule)
  sweep_torques: [20.0, 50.0, 100.0, 200.0, 350.0, 700.0, 1000.0, 2000.0, 3500.0, 5000.0]
  fe:
    n_arc: 6                     # flank load patches along the profile
    n_face: 10                   # flank load patches along the face
    mesh_size: 4.0e-3            # element size away from the flank [m]
    flank_mesh_size: 2.0e-3      # element size on the loaded flank [m]
    rim_depth: 2.5               # chosen: rim depth below the root circle [normal modules]
    clearance: 0.25              # chosen: root clearance of the virtual teeth [normal modules]
  # Tooth compliance: solid (the generated flanks on a solid sector of teeth, rim and web/blank
  # down to the clamped mounting, teeth coupled through the rim; gears/solid_compliance.py) or
  # virtual_spur (one virtual spur tooth of the mean normal section per pair, fe above). The
  # mesh stiffness holds the contact, both bodies' teeth, rims and webs to their mountings, and
  # nothing beyond (case, shafts, bearings, housing: K_SB).
  compliance: solid
  solid:
    teeth: 5                     # sector teeth (odd, >= 5 and covering tooth_contact.pairs)
    stations: 13                 # chosen: flank grid stations toe to heel (cells of <= 5 mm)
    profile: 6                   # chosen: flank grid rows over the active profile
    across: 4                    # cells across a tooth
    gap: 4                       # cells across a tooth space
    fillet: 2                    # cell layers from the root to the active flank
    rim: 3                       # cell layers of the rim
    # chosen: the rim region under the teeth [normal modules]: ISO 6336-3's rim thickness s_R >=
    # 1.2 h_t (rim factor Y_B = 1, the tooth root stress unaffected by the rim) with h_t = 1.95
    # m_n (working depth 1.7 + clearance 0.25): 2.34, rounded up; below it the web/blank
    rim_depth: 2.5
    web: 3                       # cell layers of the web/blank (rim bottom to the mounting)
    # chosen: the ring gear's back face (a plane normal to its axis, "machined square with the
    # bore", W. Crosher, Gear Solutions "Tooth Tips" on bevel gear blanks) bolted to the
    # differential case flange and clamped over the back face under the teeth (a web-less ring
    # gear, its bolts in tapped holes under the teeth, the preloaded joint closed: the case is
    # rigid here, K_SB carries it on its bearings); the smallest web below the rim 1.5 m_n, so
    # the metal under the root is >= 4 m_n (2 whole depths; Crosher: at least one whole depth,
    # more for highly stressed gears, and a tapped hole's bottom >= h_t / 3 below the root: an
    # M12 hole's 18 mm engagement + 4 mm on set A's 6.5 mm module is 3.4 m_n). The body is
    # modelled between the toe and heel sections only: the ring's part inside the toe section
    # (to its bore and pilot) is left out, and the clamp is the back face under the teeth
    # [normal modules]
    gear_web_depth: 1.5
    # chosen: the pinion (integral with its shaft) clamped at the rim's bottom, 2.5 m_n under
    # the root (r = 20-37 mm on sets A and B, inside the 37.5 mm radius of the pinion head's
    # beam element in shaft_bearing.pinion_shaft): K_SB's beam carries the head's bending, shear
    # and torsion as plane sections, the rigid clamp leaves the sector only the teeth's and
    # rim's deformation relative to that core, so nothing is counted twice; 0 = no web
    # (a web to a core cylinder: pinion_web_depth > 0). Sensitivity measured on set A's pinion:
    # a 0.5 m_n web to the core cylinder r = 19.0 mm raises its patch compliance by 7.9 % (the
    # web 6 % of the energy), so the clamp's depth is a choice that matters [normal modules]
    pinion_web_depth: 0.0
    # chosen from a measurement (gears/solid_compliance.py, rule fixed before it): the sector's
    # cut faces tied cyclically (the body continued past them) rather than free; on set A's gear
    # with its web the central three teeth are 2.1 % softer with free cuts, the outer ones 25-31 %,
    # and a periodic image five pitches away couples < 0.54 % of the diagonal
    cuts: cyclic
    flare: 0.5                   # chosen: fillet flare at the root [fraction of the half tooth space]
    n_arc: 4                     # load patches per flank along the profile
    n_face: 8                    # load patches per flank along the face
    # chosen: the teeth's other flanks are the members' other generated flanks (gear: the other
    # cutter side; pinion: its conjugate), turned to the pitch-cone thickness at the mean point;
    # set A's pinion convex flank has no conjugate with the eq 2.2 pitch apexes (limit normal
    # 24.8 deg) and gets the mirrored concave flank, logged (mirrored: both flanks mirrored)
    opposite_flank: generated

mesh:
  # Mesh model: pitch_cone (eq 2.1-2.4 with the stiffness and TE below), unloaded_tca (mesh
  # point, line of action and unloaded TE from the TCA of tooth_contact; stiffness from below),
  # or ltca (everything from the loaded TCA at the operating torque, eq 2.6-2.10).
  model: pitch_cone
  # Excitation of the models without their own stiffness: config (stiffness and harmonics
  # below) or ltca (k_m(phi), and for the pitch cone eps0(phi), from the loaded TCA of the case
  # at its own torque, so that pitch cone vs LTCA differs only in the mesh geometry).
  excitation: config
  # chosen: mean mesh stiffness of a passenger-car hypoid set near 350 N m, of the order LTCA
  # gives for gear set A (the source's value is not tabulated).
  stiffness: 2.0e+8
  # chosen: periodic translational unloaded TE along the line of action, as harmonics of the
  # mesh frequency (peak amplitudes), typical of a lapped hypoid set under load.
  te_harmonics:
    - {order: 1, amplitude: 1.0e-6, phase: 0.0}
    - {order: 2, amplitude: 0.3e-6, phase: 0.0}
    - {order: 3, amplitude: 0.1e-6, phase: 0.0}
  # chosen: relative mesh-stiffness variation per mesh harmonic (k_m(phi) = k_mean (1 + sum ...)).
  stiffness_harmonics:
    - {order: 1, amplitude: 0.10, phase: 0.0}

dynamics:
  frequency_max_hz: 2000.0
  n_frequencies: 2000
  # Gyroscopic matrix at the operating speed (fixed) or at the speed of each mesh frequency.
  gyro_speed: fixed
  # TE driving the LTI model with the mean k_m (eq 5.13): loaded_te, the static loaded TE e_L =
  # eps0 + F/k_m(phi) (eq 2.10) of the case's mesh table, the first-order linearisation of eq 5.13
  # with k_m(phi) about the static loaded state (checked against the exact time-varying response,
  # tests/unit/test_lti_excitation.py); or unloaded_te, eps0 alone, which drops the stiffness
  # ripple's part of the excitation (up to 22 dB off at the first harmonic on gear set A's LTCA).
  lti_excitation: loaded_te
  # Spectra of the nonlinear response and its bearing forces to 4 kHz (ch3, Figs 3.9-3.12).
  spectrum_max_hz: 4000.0
  # chosen: 0, the system modes (with substructures) written to 1.5 x frequency_max_hz; an
  # operating map sets its highest order line (max order x N_p x top speed / 60), so that the
  # natural frequencies overlaid on its order maps cover them (case/operating_map.map_grid)
  modes_max_hz: 0.0
  nonlinear:
    # Mesh springs of the time integration: single (one at the mean mesh point, k_m and eps0 of
    # the single-point rows) or multi (one per tooth pair, each with its own mesh point, line of
    # action, k_m, eps0 and backlash; needs mesh.model ltca). The LTI analysis is single-point.
    mesh_points: single
    # bearing supports: mean (K_SB at the static state) or time_varying (the bearings' K(t) over
    # their roller passes about it, dK_SB = sum Phi^T dK_b Phi; needs system.support_model
    # shaft_bearing on a rigid housing)
    bearing_stiffness: mean
    mesh_cycles: 100
    settle_cycles: 60
    steps_per_cycle: 256
    # chosen: shooting (Newton on the one-mesh-period map of the same trapezoidal step, its
    # Jacobian from the variational equations) because it gives the settled periodic orbit in
    # 2-4 periods instead of 100 cycles (benchmarks/bench_dynamics.py), with no residual
    # transient of the slow 17 Hz support mode (Floquet multiplier 0.998 per mesh cycle, which
    # the 60 settle cycles leave at 90 %); it falls back to time_integration, logged, where
    # there is no stable mesh-periodic orbit (bearing K(t), rattle, period doubling).
    steady_state: shooting

# Tapered roller bearings, Tables 4.2-4.3 (mm converted to m; angles in degrees in the key).
bearings:
  model: rigid_ring
  # identified from Table 6.1 (rule support_fit): the stiffest end play of the ch4 range, where
  # the fit ends because every Table 6.1 term but the gear's axial one lies above the model
  axial_clearance_mm: -0.1
  # chosen: per-pair overrides of axial_clearance_mm (pinion head/tail, gear pair) for a pair's
  # own preload (design studies); null = the shared value above, so no result changes [mm]
  pair_axial_clearance_mm: {pinion: null, gear: null}
  youngs_modulus: 2.08e+11   # chosen: bearing steel
  poisson_ratio: 0.3
  # chosen: circular roller crown, drop at each roller end (automotive TRBs 3-8 um)
  crown_drop_mm: 0.005
  # chosen: slices per roller for tilt and crowning (within 2 % of 40 slices)
  slices: 10
  # ch4 time variation: models compared, roller-pass periods of the pinion head bearing, steps
  time_variation:
    models: [rigid_ring, flexible_ring]
    periods: 2
    steps_per_period: 21
  pinion_head:
    rollers: 16
    roller_length: 0.019
    roller_large_diameter: 0.01667
    cup_angle_deg: 15.0
    width: 0.022
    outer_raceway_diameter: 0.110
    inner_raceway_diameter: 0.050
    cup_inner_diameter: 0.09036
    thrust_centre_distance: 0.027
  pinion_tail:
    rollers: 24
    roller_length: 0.0171
    roller_large_diameter: 0.00784
    cup_angle_deg: 12.86
    width: 0.0182
    outer_raceway_diameter: 0.080
    inner_raceway_diameter: 0.050
    cup_inner_diameter: 0.0679
    thrust_centre_distance: 0.017
  gear:
    rollers: 28
    roller_length: 0.0233
    roller_large_diameter: 0.01323
    cup_angle_deg: 23.31
    width: 0.0263
    outer_raceway_diameter: 0.145
    inner_raceway_diameter: 0.095
    cup_inner_diameter: 0.12493
    thrust_centre_distance: 0.03311

# Static beam model of the pinion shaft and the differential carrier on their bearings
# (eq 6.23-6.24). Segments are [start, end, outer diameter, bore] along the body axis in
# fixed-frame coordinates [m].
shaft_bearing:
  # chosen: steel pinion shaft and differential carrier
  youngs_modulus: 2.1e+11
  poisson_ratio: 0.3
  # identified from Table 6.1 (rule support_fit): pinion shaft along Y_f (head, head seat,
  # spacer, tail seat, spline to the flange at 0.42 m where the driveline holds the torque);
  # seats and spacer at the 50 mm upper bound
  pinion_shaft:
    - [0.130, 0.200, 0.075, 0.0]
    - [0.200, 0.233, 0.050, 0.0]
    - [0.233, 0.253, 0.050, 0.0]
    - [0.253, 0.283, 0.050, 0.0]
    - [0.283, 0.420, 0.040, 0.0]
  # identified from Table 6.1 (rule support_fit): differential carrier along X_f, hubs at the
  # 95 mm cone bore and a 200/150 mm case (both upper bounds)
  gear_carrier:
    - [-0.120, -0.075, 0.095, 0.050]
    - [-0.075, 0.105, 0.200, 0.150]
    - [0.105, 0.150, 0.095, 0.050]
  tolerance: 1.0e-11        # residual / load of the statically indeterminate iteration
  max_iterations: 80

# Identification of the layout from the Table 6.1 supports (rule support_fit): least squares on
# ln(K_SB diagonal / Table 6.1 term) over the parameters below, within these bounds [m]
# (lower == upper holds a parameter). The identified values are the layout, shaft_bearing and
# bearings.axial_clearance_mm entries above.
support_fit:
  # chosen: the kept geometry of the layout (pinion head from the 96 mm pinion's root cone,
  # flange and spline, carrier hubs), as before the identification
  pinion_head: [0.130, 0.200, 0.075, 0.0]
  pinion_seat_half_length: 0.015
  pinion_flange_y: 0.420
  pinion_spline_diameter: 0.040
  gear_hub_overhang: 0.025
  gear_hub_inboard: 0.020
  gear_hub_bore: 0.050
  gear_case_bore_ratio: 0.75
  bounds:
    # chosen: the mass centre of the 24.7 kg pinion with its shaft, from the head's middle
    # (0.165) to the head's end, in front of bearing 1 (the overhung pinion)
    pinion_body_centre_y: [0.150, 0.210]
    # chosen: the mass centre of the ring gear and differential, near the ring-gear flange
    gear_body_centre_x: [0.0, 0.060]
    # the head bearing's seat behind the head (0.200 + seat half length) and its cup inside the
    # housing nose (from 0.2066 m, the bowl's outer wall, plus half the 22 mm width); chosen: at
    # most a 60 mm stem
    pinion_head_bearing_y: [0.218, 0.260]
    # chosen: from the two bearing widths (22 + 18 mm) plus 10 mm; at most 120 mm, so that the
    # tail cup stays inside the nose (to 0.3946 m, the flange)
    pinion_bearing_spacing: [0.050, 0.120]
    # the cone bore is below the 50 mm inner raceway of both pinion bearings (Tables 4.2-4.3);
    # chosen: at least 40 mm (cone wall)
    pinion_seat_diameter: [0.040, 0.050]
    # chosen: the tail cone slides over the spacer region, so at most the seat
    pinion_spacer_diameter: [0.030, 0.050]
    # held: the housing's bowl end walls carry the differential bearings (housing.bowl_centre_x
    # -+ housing.bowl_length / 2)
    gear_bearing_3_x: [-0.095, -0.095]
    gear_bearing_4_x: [0.125, 0.125]
    # at most the 95 mm inner raceway of the differential bearing; chosen: at least 75 mm
    gear_hub_diameter: [0.075, 0.095]
    # chosen: passenger-car differential case
    gear_case_diameter: [0.120, 0.200]
    # the ch4 preload range: +0.02 to -0.1 mm end play
    axial_clearance: [-1.0e-4, 2.0e-5]

# Propeller shaft, Table 6.2.
propeller_shaft:
  # Couple the propeller shaft (Craig-Bampton, eq 6.6-6.10) to the pinion through the universal
  # joint (eq 6.26-6.27, 6.42); false: the 14-DOF model alone.
  coupled: false
  sections:
    - {length: 0.4, outer_radius: 0.025, wall_thickness: 0.0016, density: 7850.0, youngs_modulus: 2.1e+11, poisson_ratio: 0.3}
    # chosen: section 2 as a typical passenger-car steel tube, 76 mm OD, 2 mm wall, 0.8 m long.
    - {length: 0.8, outer_radius: 0.038, wall_thickness: 0.002, density: 7850.0, youngs_modulus: 2.1e+11, poisson_ratio: 0.3}
  # chosen: universal-joint radial coupling stiffness and lever (pinion shaft end to pinion
  # mass centre, from the layout: flange at y = 0.42 m, pinion centre at 0.1714 m).
  coupling_stiffness: 1.0e+8
  coupling_lever: 0.249
  cutoff_hz: 4000.0
  # chosen: transmission end on a second universal joint into a rigid transmission output: a
  # lateral spring of the same joint stiffness, rotations free (a U-joint passes no moment)
  far_end_stiffness: 1.0e+8
  # chosen: largest Timoshenko element; 0.025 m converges the whirl frequencies below 2 kHz to 0.05 %
  element_length: 0.025
  # chosen: viscous damping ratio of the shaft's fixed-interface modes (as the support structure)
  modal_damping_ratio: 0.02
  campbell_speeds_rpm: [0.0, 1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0]

# Parametric housing (parameters.md "Housing"): chosen grey cast iron and gear-set-A sizes.
housing:
  # parametric: the CAD of the keys below; step | mesh: the user's own housing (housing.import)
  source: parametric
  youngs_modulus: 1.1e+11
  poisson_ratio: 0.28
  density: 7200.0
  bowl_inner_radius: 0.20
  bowl_length: 0.22
  bowl_centre_x: 0.015
  wall_thickness: 0.009
  nose_outer_radius: 0.065
  nose_length: 0.20
  tube_outer_radius: 0.045
  tube_length: 0.15
  # chosen: 0.012 m; on the default carrier 278k DOF, 19 modes below 2 kHz, the first 20 within
  # 2.7 % of those at 0.018 m (benchmarks/bench_housing_convergence.py; round one's bowl: first
  # ten within 1.6 % of 0.008 m, which gives 635k DOF, 9.5 GB, over 5 min of eigen-solution)
  mesh_size: 0.012
  end_wall_thickness: 0.02    # chosen: flat bowl end walls carrying the gear bearing bosses (ribbed in practice)
  fillet_radius: 0.01         # chosen: outer nose-to-bowl fillet; 0 = sharp
  seat_relief: 0.002          # chosen: bore relief beyond each seat (own face per seat)
  shoulder_depth: 0.006       # chosen: cup-backing shoulder between the two pinion seats
  boss_thickness: 0.012       # chosen: radial thickness of the gear bearing bosses
  flange_radius: 0.085        # chosen: closed flange at the end of the pinion nose
  flange_thickness: 0.012
  modal_damping_ratio: 0.02   # chosen: cast-iron housing with joints
  cutoff_hz: 2000.0
  # chosen: 6 kHz, 1.5 x the highest spectrum line of any study (4 kHz, ch3), plus the residual
  # flexibility of the 24 sleeve DOFs: 111 modes on the carrier at mesh size 0.012 m (round one's
  # bowl: 117; there a 5 kHz basis differed by 3.7 % in the 1-4 kHz nose accelerance, 0.35 %
  # median, without the residual by 60 %)
  response_cutoff_hz: 6000.0
  frf_max_hz: 4000.0          # chosen: the ch3 FRF band
  frf_step_hz: 1.0            # chosen: >= 4 points per half-power band 2 zeta f of the first mode
  # modal convergence check (rule housing_convergence, in the report): the first n_modes at
  # mesh_size against a mesh mesh_size_ratio x coarser, paired by MAC. chosen: 1.5 x, as
  # benchmarks/bench_housing_convergence.py (0.018 m against 0.012 m: every coarse mode higher,
  # the largest +2.7 % over the first 20); 20 modes, those to about 2 kHz (19 below cutoff_hz)
  convergence:
    mesh_size_ratio: 1.5
    n_modes: 20
  # carrier: the differential carrier of housing.carrier (housing/carrier.py), as the source's
  # figures show one; bowl: the plain bowl and nose of round one (first mode 123 Hz on its tubes)
  geometry: carrier
  # faces: the carrier fixed at the bolting faces of its two axle-tube flanges (the source fixes
  # the interface to the rest of the vehicle); tubes: fixed at the ends of tube_length stubs
  mounting: faces
  # chosen carrier sizes for set A's 10x43 (ring gear pitch radius 0.168 m, inside the 0.20 m
  # bowl) and set B's 14x45 (0.150 m); cast-carrier proportions of a passenger-car rear axle
  carrier:
    cover_plane_y: 0.11           # chosen: rear joint plane 0.11 m behind the gear axis, clear of the 0.0845 m bearing bosses
    cover_flange_width: 0.015     # chosen: bolt flange 15 mm beyond the bowl (M8 bolts)
    cover_flange_thickness: 0.012 # chosen: as the nose flange
    cover_depth: 0.05             # chosen: dished cover 50 mm deep (oil sump behind the ring gear)
    cover_thickness: 0.006        # chosen: cast cover 6 mm (pressed-steel covers are 2-3 mm)
    rib_thickness: 0.01           # chosen: cast ribs about the wall thickness
    rib_height: 0.012             # chosen: rib height 1.3 x the 9 mm wall
    nose_boss_thickness: 0.006    # chosen: 6 mm thickening of the nose over each pinion bearing
    tube_flange_radius: 0.075     # chosen: axle-tube flange, mounting faces: radius over a 0.066 m tube spigot
    tube_flange_thickness: 0.016  # chosen: axle-tube flange thickness (bolting face fixed)
  # The user's own housing, read when source is step or mesh (a study case may switch to it).
  # chosen: the parametric carrier above exported to STEP (housing.geometry.write_step) with its
  # seats (bearings 1-4: centre, axis, bore radius, width), tube-flange faces and nose point.
  import:
    file: housing.step
    length_unit: 1.0
    seats:
      - {centre: [0.0, 0.218, 0.0], axis: [0.0, 1.0, 0.0], radius: 0.055, width: 0.022}
      - {centre: [0.0, 0.268, 0.0], axis: [0.0, 1.0, 0.0], radius: 0.04, width: 0.0182}
      - {centre: [-0.095, 0.0, 0.0318], axis: [1.0, 0.0, 0.0], radius: 0.0725, width: 0.0263}
      - {centre: [0.125, 0.0, 0.0318], axis: [1.0, 0.0, 0.0], radius: 0.0725, width: 0.0263}
    fixed_group: ""
    fixed_boxes:
      - [[-0.13325, -0.076, -0.0442], [-0.13305, 0.076, 0.1078]]
      - [[0.16305, -0.076, -0.0442], [0.16325, 0.076, 0.1078]]
    nose_point: [0.0, 0.218, 0.065]

# Air and the ISO 3745 measurement sphere.
acoustics:
  density: 1.21
  sound_speed: 343.0
  pressure: 101325.0
  temperature_c: 20.0
  # The source's 1 m; the ISO 3745 sphere about the housing's box grows to 2 d0 and lambda/4 if larger.
  sphere_radius: 1.0
  elements_per_wavelength: 6
  # Lines of the sound-power spectrum (order n at n x mesh frequency); a study overrides them.
  # chosen: the first TE harmonic swept over 0-2 kHz in 20 Hz steps (the ch7 grid)
  spectrum:
    orders: [1]
    band_hz: [20.0, 2000.0]
    step_hz: 20.0
    at_operating_speed: false
    # an order map's pinion speeds (a study's map block sets them); none: the band above
    speeds_rpm: []
  bem:
    # chosen: 0.04 m: 1305 skin vertices, 31 elements round the bowl (r 0.2 m); the skin mesher
    # refines the nose and tube radii by curvature. 6 elements per wavelength need finer meshes
    # above c / (6 x 0.04 m) = 1429 Hz.
    max_element_size: 0.04
    # chosen: 1.2: a band's mesh over-resolves its lowest line by at most 1.2^4 = 2.1x in cost
    band_ratio: 1.2
    interpolation:
      # chosen: 100 Hz, 0.02. On the housing's bands of the full reproduction (20-2000 Hz, all
      # 20 Hz lines solved), the leave-one-out test at 0.02 keeps 9 of 31 (ch6) and 19 of 71 (ch7,
      # 20-1420 Hz) lines as nodes; the splined ATVs then differ from the solved ones by at most
      # 0.35 % (0.03 dB). At the coarse end it refines itself where the ATVs grow fastest (< 100 Hz).
      node_spacing_hz: 100.0
      tolerance: 0.02
  maps:
    # chosen: 1 kHz (a line of the baseline sweep); studies set their own
    frequencies_hz: [1000.0]
    # chosen: 18 x 36 points, 10 degree spacing: integrates |p|^2 of sound fields to degree 35
    n_polar: 18
    n_azimuth: 36
