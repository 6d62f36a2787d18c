name: gen-1458-demo
description: generated on demo, seed 3854487889
area:
  polygon:
  - - 77.11
    - -18.263
  - - -5.523
    - 46.288
  - - 42.89
    - 108.263
  - - 125.523
    - 43.712
uav:
  altitude: 14.977
  clearance: 0.332
  max_altitude: 38.717
grid:
  cell_width: 15.842
  cell_length: 17.545
  sweep_angle: 56.415
frame:
  h_min: 0.0
  h_max: 17.977
extra:
  generator:
    field: demo
    seed: 3854487889
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: cylinder
  name: ob0
  x: 53.006
  y: 44.814
  radius: 0.548
  base: 0.0
  top: 15.729
- type: plate
  name: ob1
  x: 67.225
  y: 60.053
  width: 5.285
  thickness: 0.138
  yaw: 104.061
  bottom: 11.748
  top: 29.416
  posts:
  - -2.114
  - 2.114
  post_radius: 0.08
- type: plate
  name: ob2
  x: 50.178
  y: 44.058
  width: 5.801
  thickness: 0.132
  yaw: 93.59
  bottom: 4.843
  top: 9.869
- type: box
  name: ob3
  x: 66.885
  y: 60.697
  length: 19.269
  width: 9.642
  yaw: 115.782
  base: 0.0
  top: 22.568
- type: cylinder
  name: ob4
  x: 102.672
  y: 17.415
  radius: 0.464
  base: 0.0
  top: 10.36
