# The paper's Figure 19 (Scenario 1): gain in completion time of EAOA over the basic approach
# while (a) the speed and the rotation rate both increase, (b) the speed increases and the rotation
# rate decreases: v = 4, 6, ... 14 m/s and omega = 10, 20, ... 60 deg/s, six points a panel — the
# points `eaoa sweep` draws (eaoa.paper.sensitivity.figure_points; a test keeps the two equal).
# The paper quotes an average of 14.46 % (its own Table 1 paths give 13.47 % over these 12 points,
# 13.20 % at v = 8, omega = 30). `eaoa batch figure-19` prints the mean time gain over the 12 points
# with its bootstrap interval; the energy gain does not move with v and omega (Eq. 12).
# The basic approach of Table 1 is `basic-edge` (the detour at the cell's edge, `eaoa reproduce`'s
# baseline for Scenario 1); `basic`, the 2-D detour round the obstacle, runs beside it.
name: figure-19
scenarios: [paper-1]
methods: [eaoa, basic-edge, basic]
parameters:
  - {uav.speed: 4, uav.rotation_rate: 10}   # (a)
  - {uav.speed: 6, uav.rotation_rate: 20}   # (a)
  - {uav.speed: 8, uav.rotation_rate: 30}   # (a)
  - {uav.speed: 10, uav.rotation_rate: 40}   # (a)
  - {uav.speed: 12, uav.rotation_rate: 50}   # (a)
  - {uav.speed: 14, uav.rotation_rate: 60}   # (a)
  - {uav.speed: 4, uav.rotation_rate: 60}   # (b)
  - {uav.speed: 6, uav.rotation_rate: 50}   # (b)
  - {uav.speed: 8, uav.rotation_rate: 40}   # (b)
  - {uav.speed: 10, uav.rotation_rate: 30}   # (b)
  - {uav.speed: 12, uav.rotation_rate: 20}   # (b)
  - {uav.speed: 14, uav.rotation_rate: 10}   # (b)
