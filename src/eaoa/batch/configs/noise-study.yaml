# The noise study of SPEC §19 behind the README's stated safety level (docs/sim.md): six
# generated scenes, one per built-in real field, pop-ups and movers drawn on each scene's path,
# the eaoa family flown closed-loop at three depth-noise levels. `eaoa batch noise-study`.
name: noise-study
generate:
  fields: [demo, paper-1, paper-2, liechtenstein-farm, ahn-suburb, autzen-stadium]
  n: 6
  seed: 2026
methods: [all]
sim:
  noise: [0.0, 0.002, 0.005]
  unknown: [1, 3]
  moving: [0, 1]
  camera: 320x240,87,20,15
