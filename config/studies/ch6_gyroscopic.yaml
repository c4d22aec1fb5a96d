description: >
  Chapter 6: effect of the gyroscopic moments of the spinning pinion and gear on the 14-DOF
  model (Table 6.1 baseline). The propeller-shaft cases (shaft only, gyro and shaft) join this
  study when the propeller-shaft stage lands.
cases:
  baseline:
    system: {gyroscopic: false}
  gyro_only:
    system: {gyroscopic: true}
