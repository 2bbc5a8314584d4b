name: paper50-29
description: 'generated: graph none, 8 robots, 10 parts, 0 obstacles, 0 moving'
goal:
  position: [38.27, 66.36]
  radius: 6.96
robots:
- id: allround-0
  position: [77.56, 24.02]
  heading: 1.51
  speed: 1.15
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.35
  operating_cost: 3.09
  detection_range: 12.04
- id: allround-1
  position: [10.29, 42.44]
  heading: -0.92
  speed: 0.82
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.77
  operating_cost: 2.67
  detection_range: 9.65
- id: pusher-2
  position: [30.22, 32.88]
  heading: -1.42
  speed: 1.03
  turn_rate: 0.43
  capabilities: [push]
  capacity: 3.55
  operating_cost: 0.92
  detection_range: 12.09
- id: allround-3
  position: [59.25, 41.04]
  heading: 2.77
  speed: 0.84
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.38
  operating_cost: 2.47
  detection_range: 9.73
- id: lifter-4
  position: [88.47, 56.8]
  heading: 2.41
  speed: 0.83
  turn_rate: 0.77
  capabilities: [lift, push]
  capacity: 5.45
  operating_cost: 1.65
  detection_range: 11.86
- id: allround-5
  position: [61.57, 72.97]
  heading: 2.09
  speed: 1.03
  turn_rate: 0.31
  capabilities: [push, grip, lift]
  capacity: 3.23
  operating_cost: 3.35
  detection_range: 10.96
- id: gripper-6
  position: [60.03, 15.67]
  heading: 3.08
  speed: 1.01
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 0.92
  detection_range: 13.31
- id: gripper-7
  position: [21.96, 48.52]
  heading: -0.31
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.63
  operating_cost: 0.91
  detection_range: 6.84
parts:
- id: p0
  position: [30.07, 24.97]
  radius: 1.26
  weight: 2.53
  effort: 1.71
  capability: push
- id: p1
  position: [71.76, 39.82]
  radius: 0.75
  weight: 0.93
  effort: 1.53
  capability: push
- id: p2
  position: [63.79, 85.15]
  radius: 1.46
  weight: 3.87
  effort: 1.16
  capability: lift
- id: p3
  position: [56.56, 3.98]
  radius: 1.68
  weight: 5.32
  effort: 0.84
  capability: push
- id: p4
  position: [8.94, 36.5]
  radius: 0.69
  weight: 2.38
  effort: 0.73
  capability: grip
- id: p5
  position: [60.34, 8.98]
  radius: 1.92
  weight: 4.68
  effort: 1.36
  capability: lift
- id: p6
  position: [66.47, 56.26]
  radius: 1.8
  weight: 3.46
  effort: 0.52
  capability: push
- id: p7
  position: [18.65, 48.72]
  radius: 1.9
  weight: 5.41
  capability: lift
- id: p8
  position: [56.18, 75.31]
  radius: 1.62
  weight: 5.33
  effort: 1.23
  capability: lift
- id: p9
  position: [41.24, 4.18]
  radius: 1.94
  weight: 1.54
  effort: 0.96
  capability: push
