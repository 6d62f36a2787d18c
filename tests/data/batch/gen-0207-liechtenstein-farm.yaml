name: gen-0207-liechtenstein-farm
description: generated on liechtenstein-farm, seed 4072950167
area:
  polygon:
  - - 150.724
    - 109.943
  - - 98.413
    - 36.536
  - - 9.276
    - 100.057
  - - 61.587
    - 173.464
uav:
  altitude: 10.784
  clearance: 0.797
  max_altitude: 27.163
grid:
  cell_width: 18.618
  cell_length: 15.695
  sweep_angle: 79.031
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: liechtenstein-farm
    seed: 4072950167
no_fly_zones:
- polygon:
  - - 136.072
    - 110.009
  - - 127.921
    - 119.655
  - - 114.342
    - 108.181
  - - 122.492
    - 98.534
origin:
  lat: 47.1735
  lon: 9.4905
  alt: 452.0
obstacles:
- type: tree
  name: ob0
  x: 7.831
  y: 110.047
  top: 12.615
  trunk_radius: 0.429
  crown_radius: 1.177
  crown_base: 9.314
- type: plate
  name: ob1
  x: 7.817
  y: 110.454
  width: 2.995
  thickness: 0.162
  yaw: 156.464
  bottom: 3.385
  top: 12.144
  posts:
  - -1.198
  - 1.198
  post_radius: 0.08
- type: box
  name: ob2
  x: 127.112
  y: 134.89
  length: 46.462
  width: 4.993
  yaw: 79.031
  base: 0.0
  top: 16.563
- type: palm
  name: ob3
  x: 113.996
  y: 101.398
  top: 46.956
  trunk_radius: 0.159
  crown_radius: 1.569
  crown_base: 20.055
