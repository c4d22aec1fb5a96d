description: >
  Chapter 6: gyroscopic moments and propeller-shaft flexibility, alone and together, on the
  Table 6.1 baseline: neither (baseline), gyroscopic moments only, the Craig-Bampton propeller
  shaft coupled through the universal joint only, and both.
figures: [dynamics, shaft]
cases:
  baseline:
    system: {gyroscopic: false}
    propeller_shaft: {coupled: false}
  gyro_only:
    system: {gyroscopic: true}
    propeller_shaft: {coupled: false}
  shaft_only:
    system: {gyroscopic: false}
    propeller_shaft: {coupled: true}
  gyro_and_shaft:
    system: {gyroscopic: true}
    propeller_shaft: {coupled: true}
