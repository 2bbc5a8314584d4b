name: test50-29
description: 'generated: graph none, 10 robots, 3 parts, 0 obstacles, 0 moving'
goal:
  position: [55.18, 40.49]
  radius: 7.84
robots:
- id: gripper-0
  position: [44.05, 34.3]
  heading: 1.34
  speed: 1.48
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.14
  operating_cost: 1.05
  detection_range: 10.86
- id: pusher-1
  position: [81.71, 22.81]
  heading: -2.2
  speed: 1.08
  turn_rate: 0.41
  capabilities: [push]
  capacity: 2.95
  operating_cost: 0.91
  detection_range: 12.92
- id: gripper-2
  position: [91.65, 11.36]
  heading: 2.95
  speed: 1.27
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 0.82
  detection_range: 10.28
- id: lifter-3
  position: [56.34, 34.13]
  heading: 1.72
  speed: 0.61
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 5.03
  operating_cost: 1.85
  detection_range: 6.87
- id: allround-4
  position: [36.34, 10.74]
  heading: 2.34
  speed: 1.04
  capabilities: [push, grip, lift]
  capacity: 2.13
  operating_cost: 2.43
  detection_range: 9.72
- id: gripper-5
  position: [67.78, 64.78]
  heading: 2.57
  speed: 1.13
  turn_rate: 0.7
  capabilities: [grip]
  capacity: 1.71
  operating_cost: 1.13
  detection_range: 7.97
- id: allround-6
  position: [33.36, 30.39]
  heading: 2.6
  speed: 0.83
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.7
  operating_cost: 3.05
  detection_range: 13.29
- id: allround-7
  position: [84.65, 88.82]
  heading: -1.67
  speed: 0.97
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 3.2
  operating_cost: 3.13
  detection_range: 9.31
- id: lifter-8
  position: [52.73, 60.48]
  heading: 1.6
  speed: 0.6
  turn_rate: 0.31
  capabilities: [lift, push]
  capacity: 4.08
  operating_cost: 2.18
  detection_range: 11.27
- id: pusher-9
  position: [38.05, 16.31]
  heading: -3.08
  speed: 1.16
  turn_rate: 0.48
  capabilities: [push]
  capacity: 2.69
  operating_cost: 1.0
  detection_range: 9.19
parts:
- id: p0
  position: [72.6, 48.21]
  radius: 1.71
  weight: 7.94
  effort: 1.58
  capability: lift
- id: p1
  position: [37.73, 69.25]
  radius: 1.46
  weight: 2.01
  effort: 1.36
  capability: lift
- id: p2
  position: [6.16, 60.74]
  radius: 1.6
  weight: 0.44
  effort: 0.63
  capability: push
