name: test50d-33
description: 'generated: graph star, 7 robots, 9 parts, 3 obstacles, 3 moving'
goal:
  position: [51.44, 40.82]
  radius: 6.17
obstacles:
- id: u-base
  shape: rect
  min: [13.65, 50.48]
  max: [32.31, 51.98]
- id: u-left
  shape: rect
  min: [12.15, 51.98]
  max: [13.65, 72.14]
- id: u-right
  shape: rect
  min: [32.31, 51.98]
  max: [33.81, 72.14]
dynamic_obstacles:
- id: d0
  position: [38.99, 23.94]
  radius: 2.26
  speed: 0.49
  heading: -1.62
- id: d1
  position: [79.73, 45.28]
  radius: 1.9
  speed: 0.4
  heading: 1.4
- id: d2
  position: [43.59, 63.71]
  radius: 1.4
  speed: 0.46
  heading: -2.16
robots:
- id: pusher-0
  position: [58.28, 49.16]
  heading: -0.23
  speed: 1.27
  turn_rate: 0.67
  capabilities: [push]
  capacity: 2.44
  operating_cost: 1.01
  detection_range: 6.44
- id: pusher-1
  position: [63.73, 48.52]
  heading: 0.7
  speed: 1.22
  turn_rate: 0.51
  capabilities: [push]
  capacity: 3.65
  operating_cost: 0.88
  detection_range: 11.69
- id: lifter-2
  position: [45.92, 79.28]
  heading: 0.2
  speed: 0.61
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.73
  operating_cost: 1.86
  detection_range: 11.97
- id: gripper-3
  position: [94.52, 38.49]
  heading: -0.58
  speed: 1.05
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 1.1
  detection_range: 8.08
- id: pusher-4
  position: [86.03, 6.89]
  heading: 1.21
  speed: 1.21
  turn_rate: 0.46
  capabilities: [push]
  capacity: 2.29
  operating_cost: 0.85
  detection_range: 10.48
- id: gripper-5
  position: [23.42, 42.66]
  heading: 3.07
  speed: 1.33
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.23
  operating_cost: 0.9
  detection_range: 9.5
- id: allround-6
  position: [6.84, 46.5]
  heading: -0.33
  speed: 0.85
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.34
  operating_cost: 2.95
  detection_range: 6.5
parts:
- id: p0
  position: [50.23, 78.1]
  radius: 1.38
  weight: 2.51
  effort: 0.52
  capability: push
- id: p1
  position: [91.67, 2.27]
  radius: 1.09
  weight: 6.86
  effort: 1.99
  capability: lift
- id: p2
  position: [86.97, 21.76]
  radius: 1.41
  weight: 5.61
  effort: 1.06
  capability: lift
- id: p3
  position: [76.32, 31.98]
  radius: 1.48
  weight: 0.86
  effort: 11.08
  capability: push
- id: p4
  position: [42.21, 53.43]
  radius: 1.8
  weight: 7.26
  effort: 0.78
  capability: lift
- id: p5
  position: [71.61, 81.2]
  radius: 1.5
  weight: 2.79
  effort: 1.41
  capability: grip
- id: p6
  position: [73.62, 66.34]
  radius: 1.85
  weight: 0.91
  effort: 7.27
  capability: push
- id: p7
  position: [68.07, 57.87]
  radius: 1.11
  weight: 7.54
  effort: 1.07
  capability: push
- id: p8
  position: [3.08, 79.8]
  radius: 1.61
  weight: 1.08
  effort: 1.69
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
