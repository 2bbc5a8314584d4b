name: test50c-29
description: 'generated: graph none, 6 robots, 9 parts, 1 obstacles, 1 moving'
goal:
  position: [63.48, 65.71]
  radius: 6.99
obstacles:
- id: c0
  shape: circle
  position: [32.24, 18.08]
  radius: 3.84
dynamic_obstacles:
- id: d0
  position: [12.38, 53.59]
  radius: 2.32
  speed: 0.38
  heading: -2.17
robots:
- id: allround-0
  position: [1.58, 70.99]
  heading: -1.81
  speed: 1.04
  turn_rate: 0.42
  capabilities: [push, grip, lift]
  capacity: 2.37
  operating_cost: 3.1
  detection_range: 9.04
- id: lifter-1
  position: [3.15, 31.58]
  heading: -0.98
  speed: 0.87
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.69
  operating_cost: 1.87
  detection_range: 10.61
- id: lifter-2
  position: [52.63, 34.88]
  heading: 0.65
  speed: 0.79
  turn_rate: 0.75
  capabilities: [lift, push]
  capacity: 5.45
  operating_cost: 2.17
  detection_range: 13.75
- id: gripper-3
  position: [8.85, 30.28]
  heading: -0.68
  speed: 1.18
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.58
  operating_cost: 1.02
  detection_range: 8.66
- id: lifter-4
  position: [29.16, 58.71]
  heading: -1.67
  speed: 0.68
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 3.76
  operating_cost: 1.98
  detection_range: 7.43
- id: pusher-5
  position: [5.53, 21.43]
  heading: 3.07
  speed: 1.16
  turn_rate: 0.64
  capabilities: [push]
  capacity: 3.77
  operating_cost: 0.87
  detection_range: 12.69
parts:
- id: p0
  position: [42.64, 40.0]
  radius: 1.54
  weight: 8.59
  effort: 1.69
  capability: lift
- id: p1
  position: [70.49, 77.4]
  radius: 1.46
  weight: 5.05
  effort: 0.65
  capability: push
- id: p2
  position: [51.41, 76.55]
  radius: 0.82
  weight: 4.97
  effort: 1.31
  capability: push
- id: p3
  position: [81.04, 59.72]
  radius: 1.81
  weight: 1.73
  effort: 6.74
  capability: push
- id: p4
  position: [67.94, 93.9]
  radius: 0.54
  weight: 0.61
  effort: 1.74
  capability: push
- id: p5
  position: [89.31, 83.68]
  radius: 1.73
  weight: 0.9
  effort: 1.1
  capability: grip
- id: p6
  position: [75.77, 37.32]
  radius: 1.29
  weight: 2.54
  effort: 0.99
  capability: lift
- id: p7
  position: [57.69, 80.98]
  radius: 1.75
  weight: 3.75
  effort: 1.18
  capability: grip
- id: p8
  position: [78.47, 33.94]
  radius: 1.41
  weight: 5.91
  effort: 1.04
  capability: lift
