name: test50e-24
description: 'generated: graph cart, 10 robots, 10 parts, 0 obstacles, 2 moving'
goal:
  position: [39.84, 53.19]
  radius: 7.41
dynamic_obstacles:
- id: d0
  position: [36.72, 22.2]
  radius: 2.43
  speed: 0.72
  heading: -2.31
  motion: random_walk
- id: d1
  position: [43.19, 60.64]
  radius: 2.39
  speed: 0.28
  heading: -1.96
robots:
- id: pusher-0
  position: [60.48, 96.9]
  heading: -2.27
  speed: 1.29
  turn_rate: 0.51
  capabilities: [push]
  capacity: 2.89
  operating_cost: 0.93
  detection_range: 11.45
- id: allround-1
  position: [49.83, 95.5]
  heading: -0.55
  speed: 1.12
  capabilities: [push, grip, lift]
  capacity: 2.23
  operating_cost: 3.37
  detection_range: 13.97
- id: allround-2
  position: [4.68, 48.6]
  heading: 0.65
  speed: 1.02
  turn_rate: 0.44
  capabilities: [push, grip, lift]
  capacity: 2.08
  operating_cost: 2.68
  detection_range: 6.81
- id: pusher-3
  position: [82.94, 23.43]
  heading: 1.72
  speed: 1.29
  turn_rate: 0.62
  capabilities: [push]
  capacity: 2.45
  operating_cost: 0.91
  detection_range: 12.09
- id: lifter-4
  position: [85.13, 61.06]
  heading: 0.09
  speed: 0.63
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 4.66
  operating_cost: 1.89
  detection_range: 8.75
- id: gripper-5
  position: [2.25, 2.68]
  heading: 2.38
  speed: 1.27
  turn_rate: 0.47
  capabilities: [grip]
  capacity: 1.65
  operating_cost: 0.85
  detection_range: 13.94
- id: allround-6
  position: [8.85, 3.09]
  heading: -1.07
  speed: 0.96
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 3.44
  operating_cost: 2.79
  detection_range: 9.04
- id: gripper-7
  position: [47.59, 32.85]
  heading: -1.32
  speed: 1.33
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.42
  operating_cost: 1.19
  detection_range: 10.4
- id: allround-8
  position: [67.09, 24.63]
  heading: -1.82
  speed: 1.16
  turn_rate: 0.79
  capabilities: [push, grip, lift]
  capacity: 2.35
  operating_cost: 2.58
  detection_range: 9.13
- id: lifter-9
  position: [86.57, 42.07]
  heading: 0.23
  speed: 0.98
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.53
  operating_cost: 1.87
  detection_range: 12.95
parts:
- id: wheel-1
  position: [74.21, 91.03]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [66.87, 66.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [8.36, 94.99]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [86.16, 17.56]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [2.22, 56.13]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [51.47, 16.23]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [58.86, 61.53]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [70.55, 64.77]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [57.91, 83.31]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [56.07, 12.11]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
edges:
- [wheel-1, shaft-1]
- [wheel-2, shaft-1]
- [wheel-3, shaft-2]
- [wheel-4, shaft-2]
- [shaft-1, screw-1]
- [shaft-2, screw-2]
- [screw-1, bed]
- [screw-2, bed]
- [bed, handle]
