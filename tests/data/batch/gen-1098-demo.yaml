name: gen-1098-demo
description: generated on demo, seed 3557213801
area:
  polygon:
  - - 20.817
    - 13.589
  - - 40.817
    - 91.411
  - - 99.183
    - 76.411
  - - 79.183
    - -1.411
uav:
  altitude: 14.529
  clearance: 0.642
  max_altitude: 34.835
grid:
  cell_width: 10.295
  cell_length: 16.196
  sweep_angle: auto
frame:
  h_min: 0.0
  h_max: 17.529
extra:
  generator:
    field: demo
    seed: 3557213801
no_fly_zones:
- polygon:
  - - 46.797
    - 16.61
  - - 45.488
    - 30.246
  - - 34.062
    - 29.15
  - - 35.37
    - 15.513
- polygon:
  - - 51.261
    - 56.748
  - - 52.368
    - 68.001
  - - 43.019
    - 68.92
  - - 41.912
    - 57.667
origin:
  lat: 43.716
  lon: 10.4613
  alt: 7.2
obstacles:
- type: palm
  name: ob0
  x: 48.545
  y: 68.804
  top: 4.433
  trunk_radius: 0.49
  crown_radius: 2.996
  crown_base: 1.441
- type: box
  name: ob1
  x: 49.815
  y: 64.244
  length: 50.415
  width: 9.42
  yaw: 74.0
  base: 0.0
  top: 53.024
- type: tree
  name: ob2
  x: 67.994
  y: 48.298
  top: 14.279
  trunk_radius: 0.105
  crown_radius: 2.013
  crown_base: 7.416
- type: box
  name: ob3
  x: 84.262
  y: 71.215
  length: 5.847
  width: 9.551
  yaw: 33.72
  base: 0.0
  top: 16.75
- type: tree
  name: ob4
  x: 36.959
  y: 17.385
  top: 15.535
  trunk_radius: 0.356
  crown_radius: 3.338
  crown_base: 6.939
- type: palm
  name: ob5
  x: 62.921
  y: 53.915
  top: 13.253
  trunk_radius: 0.188
  crown_radius: 3.692
  crown_base: 8.858
- type: box
  name: ob6
  x: 46.615
  y: 90.435
  length: 64.692
  width: 3.119
  yaw: 74.0
  base: 0.0
  top: 23.142
- type: tree
  name: ob7
  x: 45.475
  y: 71.367
  top: 14.778
  trunk_radius: 0.252
  crown_radius: 1.886
  crown_base: 10.46
- type: plate
  name: ob8
  x: 44.841
  y: 82.519
  width: 3.012
  thickness: 0.303
  yaw: 136.549
  bottom: 4.718
  top: 13.989
  posts:
  - -1.205
  - 1.205
  post_radius: 0.08
- type: palm
  name: ob9
  x: 45.809
  y: 82.242
  top: 47.747
  trunk_radius: 0.446
  crown_radius: 2.567
  crown_base: 19.244
- type: box
  name: ob10
  x: 60.357
  y: 53.366
  length: 6.1
  width: 18.867
  yaw: 169.694
  base: 0.0
  top: 46.849
- type: box
  name: ob11
  x: 64.175
  y: 76.975
  length: 47.263
  width: 8.7
  yaw: 74.0
  base: 0.0
  top: 14.245
