name: test50c-31
description: 'generated: graph chain, 10 robots, 11 parts, 1 obstacles, 0 moving'
goal:
  position: [61.46, 42.48]
  radius: 7.41
obstacles:
- id: c0
  shape: circle
  position: [64.46, 20.74]
  radius: 2.62
robots:
- id: gripper-0
  position: [79.11, 8.22]
  heading: 2.51
  speed: 1.09
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 0.8
  detection_range: 7.71
- id: pusher-1
  position: [67.0, 29.85]
  heading: -0.29
  speed: 1.3
  turn_rate: 0.7
  capabilities: [push]
  capacity: 3.59
  operating_cost: 0.86
  detection_range: 13.2
- id: allround-2
  position: [85.89, 22.43]
  heading: -1.29
  speed: 0.98
  turn_rate: 0.47
  capabilities: [push, grip, lift]
  capacity: 3.0
  operating_cost: 3.36
  detection_range: 7.33
- id: gripper-3
  position: [51.39, 66.55]
  heading: 0.39
  speed: 1.08
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 1.0
  detection_range: 12.11
- id: lifter-4
  position: [73.85, 94.22]
  heading: -1.64
  speed: 0.88
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 5.24
  operating_cost: 2.38
  detection_range: 8.68
- id: lifter-5
  position: [20.16, 95.24]
  heading: -3.09
  speed: 0.99
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 4.15
  operating_cost: 2.29
  detection_range: 12.94
- id: allround-6
  position: [57.64, 51.66]
  heading: -2.05
  speed: 1.06
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 3.16
  operating_cost: 2.63
  detection_range: 13.54
- id: allround-7
  position: [21.67, 14.68]
  heading: -0.1
  speed: 0.98
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.12
  operating_cost: 2.44
  detection_range: 11.73
- id: pusher-8
  position: [85.27, 34.35]
  heading: -2.84
  speed: 0.86
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.53
  operating_cost: 1.11
  detection_range: 9.88
- id: lifter-9
  position: [81.2, 83.63]
  heading: -0.73
  speed: 0.67
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 5.49
  operating_cost: 1.91
  detection_range: 10.09
parts:
- id: p0
  position: [16.92, 64.6]
  radius: 1.42
  weight: 2.12
  effort: 1.96
  capability: lift
- id: p1
  position: [92.03, 15.63]
  radius: 1.14
  weight: 2.4
  effort: 1.56
  capability: push
- id: p2
  position: [49.68, 17.69]
  radius: 0.54
  weight: 8.3
  effort: 0.92
  capability: lift
- id: p3
  position: [75.84, 71.88]
  radius: 2.0
  weight: 7.66
  effort: 1.79
  capability: lift
- id: p4
  position: [13.23, 22.08]
  radius: 1.64
  weight: 2.84
  effort: 1.84
  capability: push
- id: p5
  position: [29.06, 34.59]
  radius: 1.87
  weight: 2.02
  effort: 1.82
  capability: push
- id: p6
  position: [63.93, 96.34]
  radius: 1.81
  weight: 1.44
  effort: 4.28
  capability: grip
- id: p7
  position: [32.56, 32.23]
  radius: 1.46
  weight: 4.2
  effort: 1.88
  capability: push
- id: p8
  position: [80.6, 34.28]
  radius: 0.79
  weight: 1.42
  effort: 1.7
  capability: grip
- id: p9
  position: [8.18, 56.14]
  radius: 0.84
  weight: 5.0
  effort: 1.99
  capability: push
- id: p10
  position: [93.89, 56.64]
  radius: 1.53
  weight: 6.88
  effort: 1.69
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
- [p4, p5]
- [p5, p6]
- [p6, p7]
- [p7, p8]
- [p8, p9]
- [p9, p10]
