name: paper50-47
description: 'generated: graph none, 5 robots, 5 parts, 2 obstacles, 0 moving'
goal:
  position: [65.22, 63.46]
  radius: 5.08
obstacles:
- id: c0
  shape: circle
  position: [54.22, 91.19]
  radius: 3.63
- id: b1
  shape: rect
  min: [70.55, 38.75]
  max: [82.19, 48.89]
robots:
- id: allround-0
  position: [29.34, 33.88]
  heading: 0.65
  speed: 1.09
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 2.47
  detection_range: 6.43
- id: gripper-1
  position: [65.68, 66.05]
  heading: 2.03
  speed: 1.43
  turn_rate: 0.57
  capabilities: [grip]
  capacity: 1.55
  operating_cost: 1.13
  detection_range: 13.9
- id: lifter-2
  position: [22.21, 82.15]
  heading: -1.79
  speed: 0.79
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 4.65
  operating_cost: 2.06
  detection_range: 6.17
- id: pusher-3
  position: [70.1, 28.26]
  heading: -0.89
  speed: 1.28
  turn_rate: 0.4
  capabilities: [push]
  capacity: 2.02
  operating_cost: 1.05
  detection_range: 13.2
- id: pusher-4
  position: [41.84, 83.62]
  heading: -0.31
  speed: 0.91
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.45
  operating_cost: 0.82
  detection_range: 11.41
parts:
- id: p0
  position: [50.94, 52.77]
  radius: 1.69
  weight: 0.33
  effort: 1.82
  capability: push
- id: p1
  position: [34.53, 69.76]
  radius: 0.78
  weight: 0.43
  effort: 0.86
  capability: grip
- id: p2
  position: [95.29, 54.03]
  radius: 1.74
  weight: 1.25
  effort: 0.71
  capability: push
- id: p3
  position: [23.23, 91.12]
  radius: 0.89
  weight: 0.99
  effort: 1.31
  capability: push
- id: p4
  position: [34.03, 11.84]
  radius: 0.97
  weight: 2.81
  effort: 0.53
  capability: grip
