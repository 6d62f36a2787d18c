# The paper's Scenario 1 (§4.2, Table 1), rebuilt. Its figures are lost; the text keeps the
# numbers, and every position it does not give is chosen here so that each decision the text
# describes is reproduced (tests/test_paper_scenarios.py checks them).
#
# Area. "100 m x 115 m", "10 rows x 6 columns", cells 16.667 m x 11.5 m, sweep along the 115 m
# side (north). The area is that of ref. [14] (Figure 10, lost) and it is not the full
# rectangle: a full 6 x 10 boustrophedon is 704.3 m, longer than either row of Table 1. Table 1's
# EAOA row minus its four short detours (legs 11.5744, 11.985, 11.506, 13.07 m) leaves about
# 482 m and 1107 - ~207 = ~900 deg of turns: 5 U-turns over about 40 cells. The staircase
# below keeps 40 cells (columns of 10, 9, 6, 6, 5 and 4 cells, west to east), whose
# boustrophedon is 481.5 m with exactly 900 deg of turns.
#
# Frame. h_min 0, h_max 15, b = 16.66 m (the text's frame, the cell width); UAV cells 0.69 m x
# 0.375 m, so Γ is 40 rows x 24 columns. The text's "0.69 x 0.5" contradicts its own 40 rows over
# 15 m; 0.375 m reproduces "at height 10.5 m faces cell (12, 13)": the drone sits on the corner of
# 0-based cells (row 12, col 12); the paper writes (column, row) 1-based.
#
# Obstacles, one in each of four cells in the middle of a sweep line:
#   palm (x 8.33, y 28.75): 15 m, crown from 12 m, crown radius 5 m, trunk radius 0.3 m. At
#     10.5 m the trunk blocks the track and the crown is above: EAOA passes below the crown,
#     beside the trunk, 1.39 m off (the text: leg 11.5744 m, i.e. 1.3 m off).
#   signboard (x 25, y 51.75): a 10 m wide board from 7 m to 13 m on two posts. Climbing over
#     it (13 m + clearance: +3.19 m, ~16 deg) is nearer than passing below (4.2 m down) or
#     beside (5.9 m): EAOA climbs (the text: 16 deg up, leg 11.985 m). With the board's bottom
#     at 9 m the space below would be nearer and the decision would differ.
#   tree (x 38.87, y 40.25): 11.6 m, crown 3 m wide-radius from 5 m, 2.8 m beside the track: the
#     crown just grazes the UAV's cell at 10.5 m, so EAOA moves half a cell aside and a cell up,
#     0.51 m off (the text: 2 deg horizontal, 2 deg up, leg 11.506 m).
#   building (x 53.25-66, y 24.75-32.75, 20 m tall, above the frame): part of a building whose
#     west edge is 5.1 m beside the track: EAOA moves sideways past that edge, 6.25 m (the text:
#     28 deg, leg 13.07 m, 6.2 m). The building is 8 m deep along the track, so the straight legs
#     of the paper's A -> S -> A'' would graze its corners; the planner holds S over the
#     building's depth (A -> S_entry -> S_exit -> A'', SPEC §6).
# The basic approach (2-D) steps beside each footprint inflated by clearance + W/2: the palm's
# 5 m crown, the 10 m board, the crown of the tree, the building's edge.
name: paper-1
description: "The paper's Scenario 1: 100 m x 115 m, 6 x 10 cells, a palm, a signboard, a tree and part of a building on the path."
area:
  polygon: [[0, 0], [100, 0], [100, 46], [83.333333, 46], [83.333333, 57.5], [66.666667, 57.5],
            [66.666667, 69], [33.333333, 69], [33.333333, 103.5], [16.666667, 103.5],
            [16.666667, 115], [0, 115]]
origin: {lat: 43.7160, lon: 10.4613, alt: 7.2}
uav: {altitude: 10.5, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 0.5, max_altitude: 30}
camera: {footprint_fov: 62, aspect: 1.45, front_fov: 62}
grid: {cell_width: 16.666667, cell_length: 11.5, sweep_angle: 90, min_coverage: 0.1}
frame: {h_min: 0, h_max: 15, width: 16.66, max_growth: 3}
energy: {model: linear, lambda: 0.1164, gamma: 0.0173}
obstacles:
  - {type: palm, name: palm, x: 8.333333, y: 28.75, top: 15, trunk_radius: 0.3,
     crown_radius: 5.0, crown_base: 12.0}
  - {type: plate, name: signboard, x: 25, y: 51.75, width: 10, thickness: 0.2, yaw: 0,
     bottom: 7, top: 13, posts: [-4.5, 4.5], post_radius: 0.1}
  - {type: tree, name: tree, x: 38.867, y: 40.25, top: 11.6, trunk_radius: 0.3,
     crown_radius: 3.0, crown_base: 5.0}
  - {type: box, name: building, footprint: [[53.25, 24.75], [66.0, 24.75], [66.0, 32.75],
     [53.25, 32.75]], base: 0, top: 20}
