# The paper's Scenario 2 (§4.2, Table 2): the real field near Pisa of ref. [31] (EG-CPP,
# Cabreira, Ferreira, Di Franco & Buttazzo), from its QGC WPL 110 files (data/). The home row
# of the area file (43.716004 N, 10.461304 E, 7.16 m AMSL) is the take-off point of exports.
#
# Grid. "8 rows x 10 columns", "202 m x 172.2 m"; the file's bounding box is 212.1 m x 172.1 m.
# [31] flies at 10 m with a 100 deg camera and 10 % overlap: 2·10·tan 50° × 0.9 = 21.45 m; the
# text's 172.2 m / 8 = 21.525 m is taken as the square cell. Like [31]'s grid the cells are
# aligned east-west (sweep_angle 0, the bounding box's long side): 8 sweep lines of 10 cells.
# With the SPEC's min_coverage 0.1, 56 cells are kept.
#
# Obstacles. "Two trees of height max 4 m" in the obstacle region of [31]
# (data/real_flight_obstacles.waypoints, about 19 m x 18 m); their positions are not given:
# here two trees stand in that region with crowns of 4 m and 3.5 m radius, both over the fifth
# sweep line (data/paper2_trees.geojson). At 10 m the UAV passes 6 m above them: the frontal
# view sees no obstacle in the way and EAOA keeps the coverage path, while the top-view methods
# see the crowns in their cells — [31] (`egcpp`) and `discard` drop them, `basic` steps aside.
name: paper-2
description: "The paper's Scenario 2: ref. [31]'s real field near Pisa, 8 x 10 cells, two trees of at most 4 m."
area: {file: data/real_flight_area.waypoints}
uav: {altitude: 10, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 0.5, max_altitude: 30}
camera: {footprint_fov: 100, aspect: 1.0, front_fov: 62}
# Start corner: south-east, the one of least coverage-path energy ([14]'s choice, which Table 2
# compares). With the transit legs from and to home in the cost (SPEC §14, the default) the
# south-west corner would win: a whole flight 8.3 kJ cheaper, a coverage path 2.3 kJ dearer.
grid: {cell_width: 21.525, cell_length: 21.525, sweep_angle: 0, min_coverage: 0.1, start: se}
frame: {h_min: 0, h_max: 15, max_growth: 3}
energy: {model: linear, lambda: 0.1164, gamma: 0.0173}
obstacles: {file: data/paper2_trees.geojson}
