description: >
  Design sensitivities at the chapter 3 operating point (gear set A, 320 N m, 3000 rpm, loaded-TCA
  mesh on the shaft-bearing supports; the source's future work, ch 8): the normalised derivatives
  of the overall L_WA, the three largest L_WA lines, the peak DTE and each bearing's peak force
  with respect to the per-case chain's parameters, by central differences at two steps. The
  contact (ease-off, Delta E/P/G) and housing-geometry (wall thickness, ribs, bearing spacing)
  parameters change cached stages (loaded TCA, housing FE and BEM) and are not in this list.
figures: [dynamics]
# the ch3 operating point (config/studies/ch3_integrated.yaml)
common:
  gear_set: A
  operating: {torque: 320.0, speed_rpm: 3000.0}
  system: {support_model: shaft_bearing}
  mesh: {model: ltca}
  acoustics:
    spectrum: {orders: [1, 2, 3, 4, 5, 6, 7, 8], band_hz: [1000.0, 4000.0], step_hz: 20.0,
               at_operating_speed: true}
    maps: {frequencies_hz: [3000.0], n_polar: 18, n_azimuth: 36}
cases:
  baseline: {}
sensitivity:
  parameters:
    - bearings.axial_clearance_mm              # preload (one key for all four bearings)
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
  # chosen: 2 % and 5 %: far above the shaft-bearing iteration's tolerance (1e-11 of the load), and
  # small enough that a resonance within a few per cent of a line stays on one side of it
  steps: [0.02, 0.05]
  # chosen: the two steps agree when within 10 % of the slope, or 0.02 (dB per 10 % or elasticity)
  tolerance: {relative: 0.1, absolute: 0.02}
