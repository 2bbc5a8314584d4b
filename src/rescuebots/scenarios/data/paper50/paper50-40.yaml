name: paper50-40
description: 'generated: graph random, 10 robots, 11 parts, 0 obstacles, 0 moving'
goal:
  position: [42.46, 62.56]
  radius: 7.18
robots:
- id: pusher-0
  position: [15.81, 14.89]
  heading: -2.69
  speed: 0.86
  turn_rate: 0.63
  capabilities: [push]
  capacity: 3.87
  operating_cost: 0.84
  detection_range: 6.8
- id: lifter-1
  position: [27.46, 60.96]
  heading: 1.16
  speed: 0.92
  turn_rate: 0.62
  capabilities: [lift, push]
  capacity: 5.38
  operating_cost: 1.75
  detection_range: 13.64
- id: pusher-2
  position: [42.5, 62.59]
  heading: -2.92
  speed: 0.85
  turn_rate: 0.35
  capabilities: [push]
  capacity: 3.02
  operating_cost: 0.97
  detection_range: 12.25
- id: lifter-3
  position: [50.06, 24.78]
  heading: 0.14
  speed: 0.65
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 3.12
  operating_cost: 1.85
  detection_range: 10.54
- id: lifter-4
  position: [81.16, 47.8]
  heading: 2.06
  speed: 0.81
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.88
  operating_cost: 1.78
  detection_range: 10.32
- id: gripper-5
  position: [72.89, 9.66]
  heading: -3.04
  speed: 1.34
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 1.16
  detection_range: 10.64
- id: allround-6
  position: [78.66, 83.05]
  heading: 0.21
  speed: 1.03
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.95
  operating_cost: 2.73
  detection_range: 10.09
- id: lifter-7
  position: [68.33, 47.79]
  heading: -2.94
  speed: 0.79
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 3.44
  operating_cost: 2.2
  detection_range: 10.7
- id: allround-8
  position: [22.59, 98.46]
  heading: 2.16
  speed: 0.95
  turn_rate: 0.69
  capabilities: [push, grip, lift]
  capacity: 2.14
  operating_cost: 2.98
  detection_range: 12.32
- id: pusher-9
  position: [16.08, 38.2]
  heading: 1.31
  speed: 1.21
  turn_rate: 0.52
  capabilities: [push]
  capacity: 3.97
  operating_cost: 1.09
  detection_range: 11.88
parts:
- id: p0
  position: [23.4, 31.82]
  radius: 1.24
  weight: 2.61
  effort: 1.35
  capability: push
- id: p1
  position: [77.32, 2.31]
  radius: 1.02
  weight: 1.2
  effort: 1.68
  capability: grip
- id: p2
  position: [14.61, 57.27]
  radius: 0.55
  weight: 10.59
  effort: 0.87
  capability: push
- id: p3
  position: [92.71, 34.02]
  radius: 1.69
  weight: 1.38
  effort: 0.63
  capability: push
- id: p4
  position: [85.97, 42.8]
  radius: 1.39
  weight: 0.68
  effort: 1.4
  capability: push
- id: p5
  position: [50.7, 92.22]
  radius: 1.78
  weight: 0.74
  effort: 1.94
  capability: grip
- id: p6
  position: [2.91, 74.99]
  radius: 1.64
  weight: 3.63
  effort: 0.68
  capability: push
- id: p7
  position: [28.33, 29.51]
  radius: 1.25
  weight: 0.91
  effort: 0.76
  capability: grip
- id: p8
  position: [40.15, 96.26]
  radius: 1.15
  weight: 2.31
  effort: 1.6
  capability: grip
- id: p9
  position: [51.93, 22.4]
  radius: 1.26
  weight: 4.67
  effort: 1.24
  capability: push
- id: p10
  position: [69.2, 12.72]
  radius: 1.46
  weight: 2.06
  effort: 3.52
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p0, p4]
- [p2, p5]
- [p4, p6]
- [p6, p7]
- [p4, p8]
- [p4, p9]
- [p7, p10]
- [p5, p1]
- [p10, p6]
- [p0, p7]
