name: test50b-47
description: 'generated: graph none, 10 robots, 7 parts, 3 obstacles, 1 moving'
goal:
  position: [39.62, 69.69]
  radius: 5.43
obstacles:
- id: u-base
  shape: rect
  min: [45.91, 33.7]
  max: [62.33, 35.2]
- id: u-left
  shape: rect
  min: [44.41, 17.28]
  max: [45.91, 35.2]
- id: u-right
  shape: rect
  min: [62.33, 17.28]
  max: [63.83, 35.2]
dynamic_obstacles:
- id: d0
  position: [82.16, 60.46]
  radius: 1.83
  speed: 0.6
  heading: -3.1
  motion: random_walk
robots:
- id: allround-0
  position: [44.1, 87.22]
  heading: -2.17
  speed: 1.2
  turn_rate: 0.3
  capabilities: [push, grip, lift]
  capacity: 3.17
  operating_cost: 2.74
  detection_range: 7.64
- id: lifter-1
  position: [83.46, 50.09]
  heading: -0.45
  speed: 0.77
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 4.49
  operating_cost: 2.14
  detection_range: 12.31
- id: allround-2
  position: [52.8, 45.66]
  heading: -2.08
  speed: 0.96
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.2
  operating_cost: 3.51
  detection_range: 8.1
- id: gripper-3
  position: [36.68, 14.13]
  heading: 1.7
  speed: 1.56
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.06
  operating_cost: 0.88
  detection_range: 10.99
- id: lifter-4
  position: [9.04, 81.06]
  heading: -2.74
  speed: 0.68
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 5.54
  operating_cost: 1.6
  detection_range: 6.28
- id: allround-5
  position: [12.38, 14.92]
  heading: 2.39
  speed: 1.04
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 2.66
  detection_range: 10.72
- id: pusher-6
  position: [80.11, 55.58]
  heading: -1.07
  speed: 1.02
  turn_rate: 0.37
  capabilities: [push]
  capacity: 2.59
  operating_cost: 1.18
  detection_range: 6.81
- id: gripper-7
  position: [72.25, 68.28]
  heading: 0.78
  speed: 1.39
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 1.01
  detection_range: 13.38
- id: lifter-8
  position: [82.41, 26.44]
  heading: -2.13
  speed: 0.72
  turn_rate: 0.69
  capabilities: [lift, push]
  capacity: 3.84
  operating_cost: 1.62
  detection_range: 12.16
- id: gripper-9
  position: [83.69, 6.65]
  heading: -1.44
  speed: 1.13
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.67
  operating_cost: 1.19
  detection_range: 12.44
parts:
- id: p0
  position: [41.43, 22.57]
  radius: 1.04
  weight: 7.87
  effort: 1.86
  capability: push
- id: p1
  position: [76.06, 35.07]
  radius: 1.09
  weight: 4.99
  effort: 0.89
  capability: grip
- id: p2
  position: [29.6, 21.7]
  radius: 0.91
  weight: 1.54
  effort: 1.83
  capability: grip
- id: p3
  position: [26.13, 91.81]
  radius: 1.8
  weight: 4.58
  effort: 0.7
  capability: push
- id: p4
  position: [62.42, 69.23]
  radius: 1.31
  weight: 8.31
  effort: 0.53
  capability: lift
- id: p5
  position: [56.37, 9.49]
  radius: 0.93
  weight: 2.38
  effort: 0.9
  capability: grip
- id: p6
  position: [54.43, 42.25]
  radius: 0.81
  weight: 4.69
  effort: 0.93
  capability: push
