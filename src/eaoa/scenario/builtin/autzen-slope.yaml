# Terrain following over a river bank by Autzen Stadium (Eugene, Oregon): a 110 m x 100 m field
# whose ground drops about 6 m down an embankment (slopes up to ~1:1 on its face). The ground is
# data/terrain/autzen-slope-dtm.tif, a DTM GeoTIFF (UTM 10N, 2 m) derived from the ground class of
# laspy's Autzen sample (the lowest class-2 return per cell; see data/terrain/README.md); the
# obstacles are the cloud's class-1 returns above it (data/terrain/autzen-stadium.laz, 2 m cells).
# With terrain:, the altitude, the frames, the ceiling and every check are heights above the
# ground below; the exports carry the heights over the DTM (or the vehicle's terrain frame).
name: autzen-slope
description: "Terrain following: a 110 x 100 m field over an embankment by Autzen Stadium (DTM from LiDAR ground, LiDAR obstacles)."
# home (origin, local 0, 0) stands on open ground below the field's southern edge
area: {polygon: [[-70, -5], [40, -5], [40, 95], [-70, 95]]}
origin: {lat: 44.05035034889137, lon: -123.07106638409968, alt: 130.0}
uav: {altitude: 15, speed: 8, rotation_rate: 30, width: 0.69, height: 0.375,
      clearance: 1.0, max_altitude: 45}
frame: {h_min: 2, h_max: 35, max_growth: 3}
terrain: {dtm: data/terrain/autzen-slope-dtm.tif}
obstacles:
  - {source: lidar, file: data/terrain/autzen-stadium.laz, classes: [1], resolution: 2.0, margin: 20}
