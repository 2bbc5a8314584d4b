name: test50b-29
description: 'generated: graph none, 9 robots, 3 parts, 1 obstacles, 0 moving'
goal:
  position: [56.23, 36.26]
  radius: 5.26
obstacles:
- id: c0
  shape: circle
  position: [95.39, 54.7]
  radius: 4.54
robots:
- id: gripper-0
  position: [17.99, 50.81]
  heading: 1.0
  speed: 1.12
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.28
  operating_cost: 1.14
  detection_range: 13.85
- id: lifter-1
  position: [70.36, 13.2]
  heading: 1.32
  speed: 0.93
  turn_rate: 0.6
  capabilities: [lift, push]
  capacity: 5.9
  operating_cost: 1.88
  detection_range: 12.44
- id: gripper-2
  position: [76.55, 90.33]
  heading: 2.45
  speed: 1.02
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.14
  operating_cost: 0.99
  detection_range: 7.89
- id: pusher-3
  position: [26.29, 13.57]
  heading: -0.54
  speed: 0.98
  turn_rate: 0.78
  capabilities: [push]
  capacity: 2.03
  operating_cost: 0.96
  detection_range: 12.53
- id: lifter-4
  position: [20.52, 71.11]
  heading: -0.12
  speed: 0.97
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 3.13
  operating_cost: 1.65
  detection_range: 8.67
- id: gripper-5
  position: [53.23, 25.56]
  heading: 1.13
  speed: 1.58
  turn_rate: 0.33
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 0.81
  detection_range: 6.1
- id: gripper-6
  position: [63.12, 24.76]
  heading: 3.05
  speed: 1.21
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.89
  operating_cost: 1.15
  detection_range: 6.62
- id: pusher-7
  position: [86.8, 55.08]
  heading: 2.38
  speed: 0.94
  turn_rate: 0.77
  capabilities: [push]
  capacity: 2.6
  operating_cost: 0.97
  detection_range: 9.3
- id: allround-8
  position: [33.63, 56.24]
  heading: 0.74
  speed: 1.16
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.01
  operating_cost: 2.62
  detection_range: 8.33
parts:
- id: p0
  position: [17.8, 57.27]
  radius: 1.78
  weight: 2.82
  effort: 1.74
  capability: grip
- id: p1
  position: [17.24, 97.78]
  radius: 1.2
  weight: 0.34
  effort: 0.89
  capability: grip
- id: p2
  position: [50.03, 54.89]
  radius: 1.52
  weight: 1.51
  effort: 1.59
  capability: push
