name: test50-23
description: 'generated: graph none, 9 robots, 3 parts, 2 obstacles, 0 moving'
goal:
  position: [39.69, 35.42]
  radius: 5.79
obstacles:
- id: c0
  shape: circle
  position: [17.4, 40.45]
  radius: 4.82
- id: c1
  shape: circle
  position: [74.95, 85.12]
  radius: 2.16
robots:
- id: pusher-0
  position: [4.13, 67.88]
  heading: 0.08
  speed: 1.11
  turn_rate: 0.4
  capabilities: [push]
  capacity: 3.4
  operating_cost: 0.86
  detection_range: 9.74
- id: gripper-1
  position: [3.5, 83.12]
  heading: 0.15
  speed: 1.45
  capabilities: [grip]
  capacity: 1.6
  operating_cost: 1.17
  detection_range: 12.78
- id: pusher-2
  position: [77.04, 76.77]
  heading: 0.41
  speed: 0.87
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.9
  operating_cost: 1.06
  detection_range: 6.72
- id: gripper-3
  position: [88.28, 72.9]
  heading: 2.87
  speed: 1.17
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 1.19
  detection_range: 6.84
- id: pusher-4
  position: [46.46, 50.39]
  heading: -0.32
  speed: 0.97
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.32
  operating_cost: 0.87
  detection_range: 6.34
- id: pusher-5
  position: [40.01, 62.99]
  heading: 2.16
  speed: 1.21
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.55
  operating_cost: 1.02
  detection_range: 10.45
- id: gripper-6
  position: [25.41, 22.6]
  heading: -1.96
  speed: 1.32
  turn_rate: 0.67
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 0.98
  detection_range: 12.64
- id: lifter-7
  position: [66.31, 53.34]
  heading: -0.24
  speed: 0.94
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 4.77
  operating_cost: 2.18
  detection_range: 10.33
- id: allround-8
  position: [46.34, 22.04]
  heading: 0.5
  speed: 1.01
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 3.02
  operating_cost: 2.64
  detection_range: 12.38
parts:
- id: p0
  position: [3.51, 38.42]
  radius: 1.41
  weight: 1.72
  effort: 0.7
  capability: grip
- id: p1
  position: [83.68, 55.62]
  radius: 0.8
  weight: 1.6
  effort: 1.48
  capability: push
- id: p2
  position: [83.74, 87.65]
  radius: 1.82
  weight: 3.19
  effort: 1.47
  capability: grip
