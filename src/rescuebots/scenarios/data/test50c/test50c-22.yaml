name: test50c-22
description: 'generated: graph random, 7 robots, 8 parts, 3 obstacles, 0 moving'
goal:
  position: [41.8, 46.89]
  radius: 6.27
obstacles:
- id: b0
  shape: rect
  min: [56.48, 78.13]
  max: [66.63, 83.11]
- id: c1
  shape: circle
  position: [22.5, 9.87]
  radius: 2.6
- id: b2
  shape: rect
  min: [45.37, 66.57]
  max: [47.84, 74.64]
robots:
- id: gripper-0
  position: [64.15, 67.05]
  heading: -0.48
  speed: 1.32
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 0.97
  detection_range: 12.62
- id: lifter-1
  position: [2.08, 42.03]
  heading: 1.35
  speed: 0.85
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 3.87
  operating_cost: 2.36
  detection_range: 8.8
- id: gripper-2
  position: [15.27, 15.32]
  heading: -2.78
  speed: 1.36
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.35
  operating_cost: 0.91
  detection_range: 6.55
- id: pusher-3
  position: [87.86, 23.57]
  heading: 0.73
  speed: 1.1
  turn_rate: 0.43
  capabilities: [push]
  capacity: 3.87
  operating_cost: 1.1
  detection_range: 12.5
- id: allround-4
  position: [48.04, 85.0]
  heading: -2.7
  speed: 1.11
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 3.42
  operating_cost: 3.14
  detection_range: 13.9
- id: pusher-5
  position: [8.17, 31.4]
  heading: -1.58
  speed: 1.19
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.49
  operating_cost: 1.03
  detection_range: 13.13
- id: allround-6
  position: [17.11, 22.52]
  heading: -1.39
  speed: 0.93
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.46
  operating_cost: 2.98
  detection_range: 6.44
parts:
- id: p0
  position: [96.89, 34.8]
  radius: 1.91
  weight: 4.62
  effort: 1.55
  capability: grip
- id: p1
  position: [93.69, 75.15]
  radius: 1.29
  weight: 1.08
  effort: 11.09
  capability: lift
- id: p2
  position: [28.81, 53.27]
  radius: 1.19
  weight: 0.33
  effort: 0.98
  capability: grip
- id: p3
  position: [17.79, 15.24]
  radius: 1.46
  weight: 6.77
  effort: 1.98
  capability: grip
- id: p4
  position: [16.72, 65.83]
  radius: 1.4
  weight: 3.03
  effort: 1.63
  capability: grip
- id: p5
  position: [53.43, 55.81]
  radius: 1.58
  weight: 1.48
  effort: 0.52
  capability: push
- id: p6
  position: [71.36, 78.44]
  radius: 0.62
  weight: 1.49
  effort: 1.14
  capability: push
- id: p7
  position: [5.58, 29.18]
  radius: 1.86
  weight: 5.44
  effort: 1.59
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p0, p3]
- [p2, p4]
- [p4, p5]
- [p4, p6]
- [p1, p7]
- [p2, p5]
- [p4, p7]
