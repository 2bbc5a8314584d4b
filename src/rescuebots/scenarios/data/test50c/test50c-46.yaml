name: test50c-46
description: 'generated: graph random, 7 robots, 7 parts, 4 obstacles, 0 moving'
goal:
  position: [47.15, 48.67]
  radius: 7.57
obstacles:
- id: b1
  shape: rect
  min: [76.5, 13.09]
  max: [78.52, 24.96]
- id: b2
  shape: rect
  min: [8.84, 50.11]
  max: [11.03, 58.18]
- id: b3
  shape: rect
  min: [83.07, 84.81]
  max: [92.0, 86.98]
- id: b4
  shape: rect
  min: [19.69, 18.86]
  max: [22.57, 25.49]
robots:
- id: allround-0
  position: [26.59, 94.13]
  heading: -0.85
  speed: 0.88
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.95
  operating_cost: 2.91
  detection_range: 7.07
- id: pusher-1
  position: [29.84, 61.03]
  heading: 1.42
  speed: 1.06
  turn_rate: 0.65
  capabilities: [push]
  capacity: 3.06
  operating_cost: 1.12
  detection_range: 12.53
- id: gripper-2
  position: [46.34, 22.06]
  heading: 3.08
  speed: 1.49
  turn_rate: 0.8
  capabilities: [grip]
  capacity: 1.62
  operating_cost: 1.01
  detection_range: 6.29
- id: lifter-3
  position: [52.76, 87.54]
  heading: 2.82
  speed: 0.72
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 4.2
  operating_cost: 1.97
  detection_range: 8.4
- id: allround-4
  position: [85.33, 20.6]
  heading: 0.31
  speed: 0.81
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.85
  operating_cost: 3.0
  detection_range: 11.36
- id: gripper-5
  position: [83.02, 90.09]
  heading: 0.47
  speed: 1.52
  turn_rate: 0.77
  capabilities: [grip]
  capacity: 1.41
  operating_cost: 0.86
  detection_range: 13.15
- id: allround-6
  position: [19.6, 54.86]
  heading: 0.58
  speed: 0.9
  turn_rate: 0.43
  capabilities: [push, grip, lift]
  capacity: 2.17
  operating_cost: 3.52
  detection_range: 13.94
parts:
- id: p0
  position: [61.57, 89.37]
  radius: 1.37
  weight: 4.48
  effort: 1.22
  capability: push
- id: p1
  position: [12.2, 94.25]
  radius: 1.28
  weight: 0.79
  effort: 11.74
  capability: push
- id: p2
  position: [75.65, 32.16]
  radius: 1.98
  weight: 2.16
  effort: 1.41
  capability: grip
- id: p3
  position: [39.68, 81.34]
  radius: 0.54
  weight: 3.77
  effort: 1.81
  capability: push
- id: p4
  position: [63.15, 37.86]
  radius: 1.94
  weight: 3.14
  effort: 1.41
  capability: grip
- id: p5
  position: [93.78, 9.38]
  radius: 0.71
  weight: 6.9
  effort: 1.7
  capability: push
- id: p6
  position: [89.95, 6.9]
  radius: 1.18
  weight: 4.7
  effort: 1.83
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p1, p3]
- [p2, p4]
- [p3, p5]
- [p5, p6]
- [p0, p3]
- [p4, p5]
