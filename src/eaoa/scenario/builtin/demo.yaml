# A small demonstration field in local metres (x east, y north), near Pisa.
#
# 120 m (east) x 90 m (north) with a pond in the north-east corner as a no-fly zone. The sweep
# runs east-west (the longer side); with the explicit 15 m x 12 m cell the grid is 6 sweep lines
# (y = 7.5, 22.5, ... 82.5 m) of 10 cells (x = 6, 18, ... 114 m). Each obstacle stands on a sweep
# line, in a different cell, so each one is met by the path at the default altitude of 10.5 m:
#   - a 12 m tree on the 2nd line, a 14 m lamp post on the 3rd, a 16 m building on the 4th
#     (centre form), and a signboard with two posts, board from 8 m to 12 m, on the 5th line
#     (yaw 90: the board's width runs north, across the track).
name: demo
description: Demo field near Pisa, 120 m x 90 m, one no-fly pond, four obstacles (tree, pole, building, signboard).
area: {polygon: [[0, 0], [120, 0], [120, 90], [0, 90]]}
no_fly_zones:
  - {polygon: [[100, 68], [116, 68], [116, 86], [100, 86]]}
origin: {lat: 43.7160, lon: 10.4613, alt: 7.2}
uav: {altitude: 10.5, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 0.5, max_altitude: 30}
camera: {footprint_fov: 62, aspect: 1.45, front_fov: 62}
grid: {cell_width: 15, cell_length: 12, sweep_angle: null, min_coverage: 0.1}
frame: {h_min: 0, h_max: 15, width: null, max_growth: 3}
energy: {model: linear, lambda: 0.1164, gamma: 0.0173}
obstacles:
  - {type: tree, name: oak, x: 42, y: 22.5, top: 12, trunk_radius: 0.3, crown_radius: 2.5,
     crown_base: 5}
  - {type: cylinder, name: lamp post, x: 66, y: 37.5, radius: 0.2, base: 0, top: 14}
  - {type: box, name: barn, x: 90, y: 52.5, length: 10, width: 8, yaw: 0, base: 0, top: 16}
  - {type: plate, name: signboard, x: 30, y: 67.5, width: 5, thickness: 0.2, yaw: 90,
     bottom: 8, top: 12, posts: [-2, 2], post_radius: 0.08}
