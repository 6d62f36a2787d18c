name: gen-9885-liechtenstein-farm
description: generated on liechtenstein-farm, seed 860255122
area:
  polygon:
  - - -50.382
    - 155.705
  - - 104.763
    - 242.685
  - - 210.382
    - 54.295
  - - 55.237
    - -32.685
uav:
  altitude: 11.631
  clearance: 0.395
  max_altitude: 21.307
grid:
  cell_width: 18.911
  cell_length: 16.171
  sweep_angle: 46.009
frame:
  h_min: 0.0
  h_max: 15.0
extra:
  generator:
    field: liechtenstein-farm
    seed: 860255122
no_fly_zones:
- polygon:
  - - 116.611
    - 176.782
  - - 91.4
    - 197.173
  - - 77.568
    - 180.072
  - - 102.779
    - 159.681
origin:
  lat: 47.1735
  lon: 9.4905
  alt: 452.0
obstacles:
- type: tree
  name: ob0
  x: 113.714
  y: 129.879
  top: 16.371
  trunk_radius: 0.349
  crown_radius: 2.066
  crown_base: 3.654
- type: plate
  name: ob1
  x: 102.703
  y: 202.169
  width: 5.932
  thickness: 0.181
  yaw: 123.248
  bottom: 0.728
  top: 14.199
- type: plate
  name: ob2
  x: 78.769
  y: 20.91
  width: 7.548
  thickness: 0.39
  yaw: 63.725
  bottom: 4.006
  top: 6.805
  posts:
  - -3.019
  - 3.019
  post_radius: 0.08
- type: box
  name: ob3
  x: 128.056
  y: 200.455
  length: 48.452
  width: 9.111
  yaw: 46.009
  base: 0.0
  top: 17.907
- type: cylinder
  name: ob4
  x: 80.558
  y: 12.705
  radius: 0.36
  base: 0.0
  top: 32.53
- type: box
  name: ob5
  x: 120.777
  y: 214.121
  length: 12.621
  width: 6.469
  yaw: 79.903
  base: 0.0
  top: 10.914
- type: plate
  name: ob6
  x: 9.655
  y: 189.364
  width: 7.59
  thickness: 0.187
  yaw: 24.519
  bottom: 3.664
  top: 11.706
- type: cylinder
  name: ob7
  x: 27.292
  y: 28.008
  radius: 0.298
  base: 0.0
  top: 13.295
- type: plate
  name: ob8
  x: 52.398
  y: -12.762
  width: 3.235
  thickness: 0.399
  yaw: 40.575
  bottom: 2.389
  top: 5.372
  posts:
  - -1.294
  - 1.294
  post_radius: 0.08
- type: box
  name: ob9
  x: 86.311
  y: 195.868
  length: 13.394
  width: 4.298
  yaw: 128.167
  base: 0.0
  top: 10.398
- type: cylinder
  name: ob10
  x: 122.943
  y: 204.523
  radius: 1.839
  base: 0.0
  top: 10.163
- type: tree
  name: ob11
  x: 164.444
  y: 142.85
  top: 38.603
  trunk_radius: 0.278
  crown_radius: 3.034
  crown_base: 22.507
- type: box
  name: ob12
  x: 87.33
  y: -18.713
  length: 17.245
  width: 19.52
  yaw: 19.949
  base: 0.0
  top: 33.911
- type: plate
  name: ob13
  x: 58.182
  y: 37.694
  width: 6.367
  thickness: 0.332
  yaw: 101.288
  bottom: 2.865
  top: 6.757
  posts:
  - -2.547
  - 2.547
  post_radius: 0.08
