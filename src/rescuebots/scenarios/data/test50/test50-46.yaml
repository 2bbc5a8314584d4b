name: test50-46
description: 'generated: graph random, 10 robots, 7 parts, 5 obstacles, 1 moving'
goal:
  position: [31.2, 66.61]
  radius: 5.67
obstacles:
- id: u-base
  shape: rect
  min: [60.01, 57.12]
  max: [80.43, 58.62]
- id: u-left
  shape: rect
  min: [58.51, 58.62]
  max: [60.01, 80.54]
- id: u-right
  shape: rect
  min: [80.43, 58.62]
  max: [81.93, 80.54]
- id: c0
  shape: circle
  position: [15.42, 18.92]
  radius: 5.9
- id: c1
  shape: circle
  position: [29.55, 22.75]
  radius: 5.37
dynamic_obstacles:
- id: d0
  position: [51.8, 70.48]
  radius: 1.89
  speed: 0.69
  heading: 0.48
robots:
- id: allround-0
  position: [57.88, 28.06]
  heading: -2.39
  speed: 0.84
  turn_rate: 0.8
  capabilities: [push, grip, lift]
  capacity: 3.48
  operating_cost: 2.71
  detection_range: 12.84
- id: gripper-1
  position: [28.12, 3.81]
  heading: 2.46
  speed: 1.32
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.36
  operating_cost: 0.86
  detection_range: 11.42
- id: gripper-2
  position: [79.41, 12.47]
  heading: -3.12
  speed: 1.02
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.82
  operating_cost: 0.87
  detection_range: 10.15
- id: allround-3
  position: [9.31, 56.51]
  heading: 0.62
  speed: 1.14
  turn_rate: 0.56
  capabilities: [push, grip, lift]
  capacity: 2.72
  operating_cost: 2.73
  detection_range: 7.08
- id: allround-4
  position: [43.42, 43.73]
  heading: -1.88
  speed: 1.14
  turn_rate: 0.45
  capabilities: [push, grip, lift]
  capacity: 2.56
  operating_cost: 2.87
  detection_range: 11.04
- id: lifter-5
  position: [51.78, 77.41]
  heading: -0.72
  speed: 0.69
  turn_rate: 0.67
  capabilities: [lift, push]
  capacity: 3.04
  operating_cost: 2.31
  detection_range: 11.23
- id: gripper-6
  position: [70.43, 50.46]
  heading: 1.08
  speed: 1.49
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 0.93
  detection_range: 12.11
- id: lifter-7
  position: [68.47, 95.58]
  heading: 2.41
  speed: 0.61
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 5.5
  operating_cost: 2.28
  detection_range: 7.28
- id: allround-8
  position: [54.71, 24.67]
  heading: -2.63
  speed: 0.89
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 3.53
  detection_range: 9.23
- id: pusher-9
  position: [36.5, 40.61]
  heading: -2.82
  speed: 0.88
  turn_rate: 0.67
  capabilities: [push]
  capacity: 2.39
  operating_cost: 1.0
  detection_range: 12.27
parts:
- id: p0
  position: [92.84, 90.88]
  radius: 1.69
  weight: 1.58
  effort: 1.62
  capability: push
- id: p1
  position: [41.35, 48.66]
  radius: 0.65
  weight: 4.71
  effort: 0.63
  capability: grip
- id: p2
  position: [19.39, 78.64]
  radius: 1.12
  weight: 1.12
  effort: 8.45
  capability: grip
- id: p3
  position: [98.07, 8.88]
  radius: 0.62
  weight: 3.1
  effort: 1.78
  capability: push
- id: p4
  position: [28.62, 50.65]
  radius: 1.46
  weight: 8.6
  effort: 1.62
  capability: lift
- id: p5
  position: [49.44, 5.65]
  radius: 1.57
  weight: 4.96
  effort: 1.54
  capability: lift
- id: p6
  position: [92.24, 54.08]
  radius: 1.24
  weight: 0.82
  effort: 1.77
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p0, p4]
- [p2, p5]
- [p0, p6]
- [p0, p5]
- [p6, p1]
