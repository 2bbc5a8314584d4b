name: paper50-31
description: 'generated: graph chain, 8 robots, 6 parts, 6 obstacles, 0 moving'
goal:
  position: [57.79, 32.43]
  radius: 6.32
obstacles:
- id: u-base
  shape: rect
  min: [12.65, 40.96]
  max: [36.25, 42.46]
- id: u-left
  shape: rect
  min: [11.15, 17.36]
  max: [12.65, 42.46]
- id: u-right
  shape: rect
  min: [36.25, 17.36]
  max: [37.75, 42.46]
- id: c0
  shape: circle
  position: [84.4, 55.55]
  radius: 3.54
- id: b1
  shape: rect
  min: [87.43, 87.15]
  max: [97.63, 98.01]
- id: c2
  shape: circle
  position: [72.15, 46.54]
  radius: 3.81
robots:
- id: pusher-0
  position: [59.43, 46.22]
  heading: 2.92
  speed: 1.08
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.2
  operating_cost: 0.92
  detection_range: 8.33
- id: gripper-1
  position: [47.81, 68.85]
  heading: 2.16
  speed: 1.27
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.51
  operating_cost: 1.07
  detection_range: 11.46
- id: lifter-2
  position: [63.61, 84.18]
  heading: 0.67
  speed: 0.96
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 3.31
  operating_cost: 1.64
  detection_range: 9.55
- id: pusher-3
  position: [28.72, 84.68]
  heading: -1.16
  speed: 1.21
  turn_rate: 0.7
  capabilities: [push]
  capacity: 4.0
  operating_cost: 0.97
  detection_range: 13.76
- id: gripper-4
  position: [48.1, 36.85]
  heading: -1.49
  speed: 1.53
  turn_rate: 0.64
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 1.03
  detection_range: 12.78
- id: pusher-5
  position: [91.42, 5.87]
  heading: 1.96
  speed: 1.02
  turn_rate: 0.75
  capabilities: [push]
  capacity: 3.68
  operating_cost: 0.87
  detection_range: 6.9
- id: allround-6
  position: [56.15, 93.97]
  heading: -0.69
  speed: 1.1
  turn_rate: 0.66
  capabilities: [push, grip, lift]
  capacity: 2.04
  operating_cost: 2.42
  detection_range: 12.39
- id: gripper-7
  position: [4.03, 51.11]
  heading: -2.65
  speed: 1.54
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.24
  operating_cost: 1.14
  detection_range: 6.83
parts:
- id: p0
  position: [41.21, 74.99]
  radius: 1.86
  weight: 3.27
  effort: 1.37
  capability: grip
- id: p1
  position: [7.69, 77.66]
  radius: 1.03
  weight: 1.97
  effort: 1.2
  capability: grip
- id: p2
  position: [27.59, 57.6]
  radius: 1.98
  weight: 2.92
  effort: 1.64
  capability: push
- id: p3
  position: [4.24, 18.55]
  radius: 1.42
  weight: 1.87
  effort: 1.94
  capability: lift
- id: p4
  position: [47.71, 49.41]
  radius: 1.69
  weight: 0.65
  effort: 1.45
  capability: grip
- id: p5
  position: [42.75, 90.71]
  radius: 1.53
  weight: 1.5
  effort: 0.93
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
