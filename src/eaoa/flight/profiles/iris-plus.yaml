name: iris-plus
description: 3DR Iris+ quadrotor, ArduCopter (EG-CPP flights near Pisa, Oct 2017)
waypoint_mode: pass
parameters:
  mass:
    value: 1.282
    unit: kg
    source: '3DR Iris+ datasheet: 1282 g with 5100 mAh battery'
  rotor_area:
    value: 0.183
    unit: m^2
    source: 4 rotors of 9.5 in (R = 0.1207 m), Iris+ datasheet
  air_density:
    value: 1.225
    unit: kg/m^3
    source: ISA sea level (Pisa field, 10 m)
  cruise_speed:
    value: 5.0
    unit: m/s
    source: ArduCopter WPNAV_SPEED default 500 cm/s
  max_speed:
    value: 4.72491
    unit: m/s
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (times, least squares)'
  accel:
    value: 1.50416
    unit: m/s^2
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (times, least squares)'
  jerk:
    value: 1.0
    unit: m/s^3
    source: assumed, ArduCopter-like; fitting it on the two flights made the held-out error 7-9 %
  accel_z:
    value: 1.0
    unit: m/s^2
    source: ArduCopter WPNAV_ACCEL_Z default 100 cm/s^2
  climb_speed:
    value: 2.5
    unit: m/s
    source: ArduCopter WPNAV_SPEED_UP default 250 cm/s
  descent_speed:
    value: 1.5
    unit: m/s
    source: ArduCopter WPNAV_SPEED_DN default 150 cm/s
  land_speed:
    value: 0.5
    unit: m/s
    source: ArduCopter LAND_SPEED default 50 cm/s
  land_slow_alt:
    value: 10.0
    unit: m
    source: ArduCopter LAND_ALT_LOW default 1000 cm
  takeoff_delay:
    value: 0.0
    unit: s
    source: '0: the mission window starts after the take-off'
  rtl_alt:
    value: 15.0
    unit: m
    source: ArduCopter RTL_ALT default 1500 cm
  rtl_loiter:
    value: 5.0
    unit: s
    source: ArduCopter RTL_LOIT_TIME default 5000 ms
  corner_radius:
    value: 2.0
    unit: m
    source: ArduCopter WPNAV_RADIUS default 200 cm
  stop_settle:
    value: 0.0
    unit: s
    source: 'assumed: ArduCopter goes on as soon as the waypoint is reached'
  yaw_rate:
    value: 60.0
    unit: deg/s
    source: assumed (ArduCopter-class yaw rate); used only at stops, none in these missions
  induced_factor:
    value: 2.85211
    unit: '1'
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (energies, linear least squares)'
  profile_power:
    value: 42.8724
    unit: W
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (energies, linear least squares)'
  tip_speed:
    value: 120.0
    unit: m/s
    source: 9.5 in props at ~9500 rpm hover
  drag_area:
    value: 0.215301
    unit: m^2
    source: 'fitted on 2 flight(s): 2017-10-18_energy14, 2017-10-18_normal29 (energies, linear least squares)'
  accel_factor:
    value: 1.0
    unit: '1'
    source: 'assumed: the kinetic-energy rate at unit efficiency'
  climb_efficiency:
    value: 0.5
    unit: '1'
    source: assumed; the mission windows hold no climb
  descent_factor:
    value: 0.2
    unit: '1'
    source: 'assumed: a fifth of m·g·|vz| saved in descent'
  avionics_power:
    value: 6.0
    unit: W
    source: 'assumed: Pixhawk, GPS and telemetry radio'
  battery_capacity:
    value: 56.6
    unit: Wh
    source: 3S 5100 mAh LiPo, 11.1 V (Iris+ datasheet)
  usable_fraction:
    value: 0.8
    unit: '1'
    source: 'common LiPo practice: land at 20 % left'
  reserve_fraction:
    value: 0.0
    unit: '1'
    source: no reserve beyond usable_fraction
