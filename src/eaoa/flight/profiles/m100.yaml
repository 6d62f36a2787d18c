name: m100
description: DJI Matrice 100 package-delivery quadcopter (CMU flights, Pittsburgh 2019)
waypoint_mode: stop
speed_change: immediate
corner_law: arc
parameters:
  mass:
    value: 3.68
    unit: kg
    source: DJI M100 + TB48D + CMU delivery rig; payload-0 vs 0.5 kg hover power ratio in the CMU logs (P ~ m^1.5) agrees
  rotor_area:
    value: 0.37
    unit: m^2
    source: 4 DJI 1345 props (R = 0.1715 m), M100 datasheet
  air_density:
    value: 1.2
    unit: kg/m^3
    source: ISA at Pittsburgh, ~300 m
  cruise_speed:
    value: 5.0
    unit: m/s
    source: assumed default mission speed; the CMU missions set their own
  max_speed:
    value: 17.0
    unit: m/s
    source: 'DJI M100 datasheet: max speed 17 m/s (ATTI)'
  accel:
    value: 2.09051
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 2.07593
    - 2.10509
  jerk:
    value: 15.22
    unit: m/s^3
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 10.4101
    - 20.0299
  accel_z:
    value: 3.87787
    unit: m/s^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 3.79757
    - 3.95817
  climb_speed:
    value: 3.15072
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 3.14411
    - 3.15733
  descent_speed:
    value: 2.62362
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 2.61593
    - 2.63131
  land_speed:
    value: 0.948664
    unit: m/s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 0.945193
    - 0.952135
  land_slow_alt:
    value: 20.0
    unit: m
    source: 'CMU logs: the descent slows from about 3 m/s to about 1 m/s some 20 m above ground'
  takeoff_delay:
    value: 4.63008
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 4.5847
    - 4.67546
  rtl_alt:
    value: 20.0
    unit: m
    source: DJI Go default RTH altitude
  rtl_loiter:
    value: 0.0
    unit: s
    source: DJI RTH has no loiter
  corner_radius:
    value: 1.0
    unit: m
    source: 'unused: the M100 stops at waypoints'
  corner_keep:
    value: 1.0
    unit: '1'
    source: 'unused: the M100 stops at waypoints'
  stop_settle:
    value: 0.1
    unit: s
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (speed series and times, least squares)'
    identified: true
    interval:
    - 0.072718
    - 0.127282
  yaw_rate:
    value: 90.0
    unit: deg/s
    source: assumed DJI yaw rate; one route only, so its share of the stop time is not identifiable
  induced_factor:
    value: 1.93923
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 1.2
    - 4.0
    prior: 1.8
    identified: true
    interval:
    - 1.84326
    - 1.96909
  wake_share:
    value: 0.475078
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.0
    - 0.9
    prior: 0.5
    identified: false
    interval:
    - 0.193
    - 0.753933
  profile_power:
    value: 1.28198e-09
    unit: W
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.0
    - 250.0
    prior: 0.0
    identified: true
    interval:
    - 0.0
    - 25.4592
  tip_speed:
    value: 140.0
    unit: m/s
    source: 13 in props
  drag_area:
    value: 0.0854883
    unit: m^2
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.02
    - 0.5
    prior: 0.2
    identified: true
    interval:
    - 0.037919
    - 0.115871
  accel_factor:
    value: 1.09779
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.3
    - 3.0
    prior: 1.0
    identified: true
    interval:
    - 0.971357
    - 1.21879
  climb_efficiency:
    value: 0.745693
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.3
    - 0.95
    prior: 0.7
    identified: true
    interval:
    - 0.628391
    - 0.905569
  descent_factor:
    value: 0.152456
    unit: '1'
    source: 'fitted on 56 flight(s): 8, 10, 12, 77, 84, 85, 86, 98 … (logged power and energies, bounded least squares with
      priors)'
    range:
    - 0.0
    - 0.5
    prior: 0.2
    identified: true
    interval:
    - 0.085974
    - 0.220102
  avionics_power:
    value: 30.0
    unit: W
    source: 'assumed: flight controller, radios and the CMU rig''s computer and sensors; the fit would trade it for induced
      power'
  battery_capacity:
    value: 129.96
    unit: Wh
    source: DJI TB48D 5700 mAh 22.8 V
  usable_fraction:
    value: 0.85
    unit: '1'
    source: common practice
  reserve_fraction:
    value: 0.0
    unit: '1'
    source: no reserve beyond usable_fraction
