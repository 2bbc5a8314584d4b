name: test50-41
description: 'generated: graph none, 6 robots, 8 parts, 0 obstacles, 0 moving'
goal:
  position: [65.25, 67.12]
  radius: 5.54
robots:
- id: gripper-0
  position: [73.39, 7.41]
  heading: 0.27
  speed: 1.29
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 1.12
  detection_range: 6.54
- id: allround-1
  position: [60.84, 68.27]
  heading: 2.26
  speed: 0.95
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.69
  operating_cost: 2.97
  detection_range: 11.27
- id: gripper-2
  position: [62.16, 83.38]
  heading: 1.57
  speed: 1.06
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 0.84
  detection_range: 7.9
- id: allround-3
  position: [39.09, 14.73]
  heading: 0.87
  speed: 1.01
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.06
  operating_cost: 3.09
  detection_range: 12.07
- id: pusher-4
  position: [60.23, 73.03]
  heading: -1.29
  speed: 1.01
  capabilities: [push]
  capacity: 2.58
  operating_cost: 1.0
  detection_range: 12.06
- id: lifter-5
  position: [49.88, 60.66]
  heading: 2.4
  speed: 0.78
  turn_rate: 0.37
  capabilities: [lift, push]
  capacity: 3.35
  operating_cost: 1.82
  detection_range: 7.1
parts:
- id: p0
  position: [73.11, 44.89]
  radius: 1.69
  weight: 5.21
  effort: 1.56
  capability: grip
- id: p1
  position: [79.36, 31.43]
  radius: 1.91
  weight: 4.77
  effort: 1.94
  capability: push
- id: p2
  position: [2.91, 28.55]
  radius: 1.03
  weight: 4.7
  effort: 1.66
  capability: lift
- id: p3
  position: [48.93, 57.93]
  radius: 1.61
  weight: 3.68
  effort: 1.23
  capability: grip
- id: p4
  position: [80.42, 74.4]
  radius: 1.28
  weight: 0.98
  effort: 0.63
  capability: lift
- id: p5
  position: [68.95, 15.45]
  radius: 1.11
  weight: 2.98
  effort: 1.28
  capability: push
- id: p6
  position: [13.56, 54.94]
  radius: 1.08
  weight: 3.06
  effort: 1.51
  capability: grip
- id: p7
  position: [41.36, 8.07]
  radius: 1.6
  weight: 0.61
  effort: 1.53
  capability: grip
