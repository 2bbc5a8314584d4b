name: paper50-12
description: 'generated: graph cart, 8 robots, 10 parts, 7 obstacles, 2 moving'
goal:
  position: [36.39, 36.61]
  radius: 7.8
obstacles:
- id: c0
  shape: circle
  position: [21.45, 24.36]
  radius: 5.27
- id: c1
  shape: circle
  position: [71.81, 21.2]
  radius: 2.63
- id: c2
  shape: circle
  position: [41.53, 76.96]
  radius: 2.27
- id: b3
  shape: rect
  min: [56.96, 19.41]
  max: [59.93, 28.68]
- id: c4
  shape: circle
  position: [96.26, 8.92]
  radius: 3.47
- id: b5
  shape: rect
  min: [26.94, 52.32]
  max: [33.24, 61.23]
- id: b6
  shape: rect
  min: [84.31, 42.67]
  max: [96.92, 52.5]
dynamic_obstacles:
- id: d0
  position: [84.04, 63.3]
  radius: 1.37
  speed: 0.43
  heading: -0.33
  motion: random_walk
- id: d1
  position: [57.89, 47.62]
  radius: 2.48
  speed: 0.62
  heading: 2.49
  motion: random_walk
robots:
- id: gripper-0
  position: [76.88, 65.36]
  heading: -2.35
  speed: 1.19
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.04
  operating_cost: 1.02
  detection_range: 13.38
- id: pusher-1
  position: [73.88, 85.39]
  heading: 3.03
  speed: 1.15
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.68
  operating_cost: 1.06
  detection_range: 10.78
- id: gripper-2
  position: [86.65, 93.44]
  heading: 1.92
  speed: 1.48
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 0.84
  detection_range: 7.66
- id: lifter-3
  position: [88.63, 21.15]
  heading: 3.09
  speed: 0.69
  turn_rate: 0.59
  capabilities: [lift, push]
  capacity: 4.36
  operating_cost: 1.72
  detection_range: 9.88
- id: allround-4
  position: [31.52, 11.03]
  heading: -1.23
  speed: 0.99
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.07
  operating_cost: 2.5
  detection_range: 9.24
- id: gripper-5
  position: [46.01, 15.83]
  heading: 0.46
  speed: 1.24
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.13
  operating_cost: 0.88
  detection_range: 10.55
- id: lifter-6
  position: [69.66, 70.95]
  heading: 0.89
  speed: 0.61
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 3.65
  operating_cost: 2.27
  detection_range: 13.23
- id: pusher-7
  position: [5.43, 65.78]
  heading: -0.74
  speed: 1.07
  turn_rate: 0.6
  capabilities: [push]
  capacity: 2.28
  operating_cost: 0.84
  detection_range: 13.01
parts:
- id: wheel-1
  position: [77.08, 91.77]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [30.37, 68.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [85.73, 23.13]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [21.74, 86.41]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [40.16, 86.26]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [83.16, 89.97]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [67.45, 83.84]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [15.64, 7.5]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [9.46, 32.14]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [4.87, 88.23]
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
