description: >
  Design sensitivities at the chapter 3 operating point (gear set A, 320 N m, 3000 rpm, loaded-TCA
  mesh on the shaft-bearing supports; the source's future work, ch 8): the normalised derivatives
  of the overall L_WA, the three largest L_WA lines, the peak DTE and each bearing's peak force
  with respect to the per-case chain's parameters and the contact's (ease-off crowning and bias,
  Delta E/P/G: each of their evaluations solves its own loaded contact), by central differences
  at two steps. The housing's wall thickness and rib height morph the baseline carrier mesh and
  reanalyse it on the baseline's response basis (rule design_housing_reanalysis): no remesh and no
  new BEM; the acoustic geometry stays the baseline's. The bearing spacing moves the bearings about each pair's centre
  in the shaft-bearing model (K_SB) only; the housing seats, and so the housing FE, stay.
figures: [dynamics]
# the ch3 operating point (config/studies/ch3_integrated.yaml)
common:
  gear_set: A
  operating: {torque: 320.0, speed_rpm: 3000.0}
  system: {support_model: shaft_bearing}
  mesh: {model: ltca}
  # each pair's preload on its own (the shared bearings.axial_clearance_mm, -0.1 mm, per pair)
  bearings: {pair_axial_clearance_mm: {pinion: -0.1, gear: -0.1}}
  acoustics:
    spectrum: {orders: [1, 2, 3, 4, 5, 6, 7, 8], band_hz: [1000.0, 4000.0], step_hz: 20.0,
               at_operating_speed: true}
    maps: {frequencies_hz: [3000.0], n_polar: 18, n_azimuth: 36}
cases:
  baseline: {}
sensitivity:
  parameters:
    - bearings.pair_axial_clearance_mm.pinion  # pinion pair preload
    - bearings.pair_axial_clearance_mm.gear    # gear pair preload
    - layout.bearing_spacing_scale.pinion      # bearing 1-2 spacing (K_SB only; seats stay)
    - layout.bearing_spacing_scale.gear        # bearing 3-4 spacing
    - system.pinion.support_scale.lateral
    - system.pinion.support_scale.axial
    - system.pinion.support_scale.bending
    - system.gear.support_scale.lateral
    - system.gear.support_scale.axial
    - system.gear.support_scale.bending
    - system.pinion.polar_inertia
    - system.gear.polar_inertia
    - system.pinion.bending_inertia
    - system.gear.bending_inertia
    - system.pinion.mass
    - system.gear.mass
    - system.pinion.shaft_torsional_stiffness  # the propeller-side torsional shaft
    - system.gear.shaft_torsional_stiffness
    - system.driver_inertia
    - system.load_inertia
    - system.mesh_damping_ratio
    - system.support_damping_ratio
    # the housing's: the baseline mesh morphed, reanalysed on its basis (housing/morph.py)
    - housing.wall_thickness                   # bowl shell, thickened inwards (0.009 m)
    - housing.carrier.rib_height               # every rib's height (0.012 m)
    # the contact's: each evaluation solves its own loaded contact (rigid mounts, as the case)
    - tooth_contact.ease_off.lengthwise        # lengthwise crowning (0.05 1/m)
    - tooth_contact.ease_off.profile           # profile crowning (0.4 1/m)
    # zero baselines: absolute steps. chosen: bias steps of 0.01 and 0.025 1/m (about 1 and 2 um
    # at the flank corners), slopes per 0.1 1/m; assembly-error steps of 2.5 and 6.25 um (the
    # robustness study's sigma 12.5 um over 5 and 2), slopes per 10 um
    - {key: tooth_contact.ease_off.bias, steps: [0.01, 0.025], per: 0.1, unit: 1/m}
    - {key: tooth_contact.misalignment.offset, steps: [2.5e-6, 6.25e-6], per: 1.0e-5, unit: m}
    - {key: tooth_contact.misalignment.pinion_axial, steps: [2.5e-6, 6.25e-6], per: 1.0e-5, unit: m}
    - {key: tooth_contact.misalignment.gear_axial, steps: [2.5e-6, 6.25e-6], per: 1.0e-5, unit: m}
    # not listed: the propeller-shaft joint stiffness propeller_shaft.coupling_stiffness (the
    # universal-joint spring between the shaft's Craig-Bampton interface and the pinion, eq
    # 6.42). The ch3 point runs the 14-DOF model (propeller_shaft.coupled: false), where no stage
    # reads the key: its slope is zero by construction. With the shaft coupled it is -0.04 dB
    # per +10 % (smoke run, tiny test housing's 1000 Hz line; steps 2 and 5 % agree).
  # chosen: 2 % and 5 %: far above the shaft-bearing iteration's tolerance (1e-11 of the load), and
  # small enough that a resonance within a few per cent of a line stays on one side of it
  steps: [0.02, 0.05]
  # chosen: the two steps agree when within 10 % of the slope, or 0.02 (dB per 10 % or elasticity)
  tolerance: {relative: 0.1, absolute: 0.02}
