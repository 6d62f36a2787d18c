name: gen-0010-ahn-suburb
description: generated on ahn-suburb, seed 3689327497
area:
  polygon:
  - - -52.904
    - 44.021
  - - 27.244
    - 56.096
  - - 36.904
    - -8.021
  - - -43.244
    - -20.096
uav:
  altitude: 12.246
  clearance: 0.315
  max_altitude: 34.847
grid:
  cell_width: 21.103
  cell_length: 10.18
  sweep_angle: 26.796
frame:
  h_min: 0.0
  h_max: 15.246
extra:
  generator:
    field: ahn-suburb
    seed: 3689327497
origin:
  lat: 52.04557495490638
  lon: 4.201383517375339
  alt: 0.0
obstacles:
- type: box
  name: ob0
  x: -48.66
  y: 1.918
  length: 8.295
  width: 14.946
  yaw: 3.727
  base: 0.0
  top: 11.908
- type: box
  name: ob1
  x: 21.64
  y: 43.374
  length: 30.095
  width: 3.966
  yaw: 26.796
  base: 0.0
  top: 13.521
- type: cylinder
  name: ob2
  x: -25.209
  y: 46.914
  radius: 1.545
  base: 0.0
  top: 12.893
- type: cylinder
  name: ob3
  x: 31.367
  y: 12.824
  radius: 1.105
  base: 0.0
  top: 37.783
- type: cylinder
  name: ob4
  x: 2.877
  y: 57.944
  radius: 0.211
  base: 0.0
  top: 3.103
- type: palm
  name: ob5
  x: 11.786
  y: 53.767
  top: 15.26
  trunk_radius: 0.21
  crown_radius: 2.426
  crown_base: 4.142
- type: plate
  name: ob6
  x: -16.486
  y: -25.835
  width: 7.329
  thickness: 0.228
  yaw: 74.224
  bottom: 5.37
  top: 11.13
  posts:
  - -2.932
  - 2.932
  post_radius: 0.08
- type: palm
  name: ob7
  x: 17.973
  y: 41.611
  top: 11.92
  trunk_radius: 0.358
  crown_radius: 1.956
  crown_base: 5.065
- type: box
  name: ob8
  x: 17.523
  y: 17.653
  length: 20.615
  width: 7.791
  yaw: 26.796
  base: 0.0
  top: 6.138
- type: plate
  name: ob9
  x: -2.131
  y: 54.867
  width: 4.797
  thickness: 0.208
  yaw: 150.934
  bottom: 31.174
  top: 36.261
  posts:
  - -1.919
  - 1.919
  post_radius: 0.08
- type: box
  name: ob10
  x: 6.283
  y: 51.2
  length: 8.274
  width: 3.657
  yaw: 132.462
  base: 0.0
  top: 29.564
- type: palm
  name: ob11
  x: 27.4
  y: 55.058
  top: 13.34
  trunk_radius: 0.411
  crown_radius: 2.495
  crown_base: 3.383
