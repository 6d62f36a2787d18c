# A 140 m x 170 m meadow beside a substation in the Rhine valley (Liechtenstein), the obstacles
# read from OpenStreetMap (data/terrain/liechtenstein-farm.osm.pbf, cropped from the country
# extract; © OpenStreetMap contributors, ODbL). None of these features carries a height tag, so
# the documented defaults apply (eaoa.terrain.osm): buildings 10 m, trees 10 m with a 3 m crown,
# power towers 30 m, and each span of the 110 kV lines a 1 m wall up to its towers' height (no
# flight under the wires). At 9 m the UAV meets the trees, the houses and both lines.
name: liechtenstein-farm
description: "OpenStreetMap obstacles: a 140 x 170 m meadow by a substation in Liechtenstein, trees, houses and two power lines."
area: {polygon: [[10, 20], [150, 20], [150, 190], [10, 190]]}
origin: {lat: 47.1735, lon: 9.4905, alt: 452.0}
uav: {altitude: 9, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 1.0, max_altitude: 50}
frame: {h_min: 0, h_max: 40, max_growth: 3}
obstacles:
  - {source: osm, file: data/terrain/liechtenstein-farm.osm.pbf, kinds: [building, tree, power]}
