name: test50c-35
description: 'generated: graph none, 5 robots, 6 parts, 0 obstacles, 0 moving'
goal:
  position: [32.82, 67.18]
  radius: 6.14
robots:
- id: pusher-0
  position: [47.77, 67.67]
  heading: -0.61
  speed: 1.03
  turn_rate: 0.34
  capabilities: [push]
  capacity: 2.61
  operating_cost: 0.86
  detection_range: 8.96
- id: lifter-1
  position: [91.17, 52.52]
  heading: 1.59
  speed: 0.87
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 3.44
  operating_cost: 2.13
  detection_range: 6.94
- id: lifter-2
  position: [67.64, 35.94]
  heading: 0.32
  speed: 0.98
  turn_rate: 0.32
  capabilities: [lift, push]
  capacity: 3.59
  operating_cost: 1.86
  detection_range: 11.04
- id: gripper-3
  position: [42.14, 81.46]
  heading: -0.97
  speed: 1.04
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.62
  operating_cost: 1.2
  detection_range: 11.05
- id: allround-4
  position: [98.17, 40.32]
  heading: 0.97
  speed: 1.04
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 3.0
  detection_range: 10.03
parts:
- id: p0
  position: [68.84, 32.26]
  radius: 0.68
  weight: 1.62
  effort: 0.93
  capability: grip
- id: p1
  position: [54.62, 55.98]
  radius: 1.8
  weight: 1.65
  effort: 1.97
  capability: lift
- id: p2
  position: [4.75, 41.49]
  radius: 1.79
  weight: 1.59
  effort: 1.56
  capability: grip
- id: p3
  position: [32.7, 46.48]
  radius: 0.81
  weight: 3.07
  effort: 1.76
  capability: grip
- id: p4
  position: [16.14, 20.85]
  radius: 0.53
  weight: 2.66
  effort: 1.68
  capability: push
- id: p5
  position: [12.1, 48.17]
  radius: 0.98
  weight: 6.46
  effort: 0.89
  capability: push
