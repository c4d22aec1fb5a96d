description: >
  Chapter 6: pinion bearing rotational (tilt) stiffness 0.1x, 1x and 10x the Table 6.1 value
  3.1e+7 N m/rad.
cases:
  rot_0p1x:
    system: {pinion: {support: {bending: 3.1e+6}}}
  rot_1x:
    system: {pinion: {support: {bending: 3.1e+7}}}
  rot_10x:
    system: {pinion: {support: {bending: 3.1e+8}}}
