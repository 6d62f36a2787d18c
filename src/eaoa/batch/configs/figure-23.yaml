# The paper's Figure 23 (Scenario 2): gain in completion time of EAOA over ref. [31] (EG-CPP)
# while (a) the speed and the rotation rate both increase, (b) the speed increases and the rotation
# rate decreases: v = 4, 6, ... 14 m/s and omega = 10, 20, ... 60 deg/s, six points a panel — the
# points `eaoa sweep` draws (eaoa.paper.sensitivity.figure_points; a test keeps the two equal).
# The paper quotes an average of 15.95 % (its own Table 2 paths give exactly 15.95 % over these 12
# points). The scene is `eaoa reproduce`'s for Scenario 2: the field on ref. [31]'s own grid
# (`paper-2-grid31`). egcpp runs with its full default budget here (about 10-30 s a plan).
name: figure-23
scenarios: [paper-2-grid31]
methods: [eaoa, egcpp]
egcpp_node_budget: 5000000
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
