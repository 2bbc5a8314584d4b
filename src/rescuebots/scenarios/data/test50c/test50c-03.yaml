name: test50c-03
description: 'generated: graph star, 5 robots, 3 parts, 5 obstacles, 3 moving'
goal:
  position: [32.2, 44.93]
  radius: 7.85
obstacles:
- id: u-base
  shape: rect
  min: [13.67, 66.15]
  max: [41.05, 67.65]
- id: u-left
  shape: rect
  min: [12.17, 67.65]
  max: [13.67, 96.53]
- id: u-right
  shape: rect
  min: [41.05, 67.65]
  max: [42.55, 96.53]
- id: b0
  shape: rect
  min: [34.16, 0.4]
  max: [40.74, 11.82]
- id: c1
  shape: circle
  position: [93.04, 57.58]
  radius: 5.41
dynamic_obstacles:
- id: d0
  position: [84.66, 51.68]
  radius: 2.33
  speed: 0.32
  heading: 2.63
- id: d1
  position: [71.25, 52.69]
  radius: 1.28
  speed: 0.69
  heading: 0.65
- id: d2
  position: [33.41, 46.74]
  radius: 1.26
  speed: 0.77
  heading: 0.62
  motion: random_walk
robots:
- id: allround-0
  position: [51.65, 83.4]
  heading: -2.63
  speed: 0.82
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.46
  operating_cost: 2.87
  detection_range: 11.75
- id: lifter-1
  position: [83.97, 43.11]
  heading: 1.51
  speed: 0.87
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 5.34
  operating_cost: 1.62
  detection_range: 8.26
- id: allround-2
  position: [77.69, 23.77]
  heading: -2.33
  speed: 1.04
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.56
  detection_range: 11.03
- id: gripper-3
  position: [9.53, 47.53]
  heading: -2.24
  speed: 1.25
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 0.89
  detection_range: 13.4
- id: pusher-4
  position: [3.02, 59.87]
  heading: -2.93
  speed: 1.13
  turn_rate: 0.66
  capabilities: [push]
  capacity: 3.0
  operating_cost: 1.2
  detection_range: 7.02
parts:
- id: p0
  position: [74.26, 11.99]
  radius: 1.8
  weight: 0.5
  effort: 1.52
  capability: grip
- id: p1
  position: [67.44, 25.2]
  radius: 0.85
  weight: 2.35
  effort: 0.64
  capability: lift
- id: p2
  position: [72.26, 44.12]
  radius: 1.31
  weight: 5.18
  effort: 1.34
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
