name: test50c-48
description: 'generated: graph cart, 9 robots, 10 parts, 10 obstacles, 0 moving'
goal:
  position: [51.48, 36.56]
  radius: 6.67
obstacles:
- id: c0
  shape: circle
  position: [5.25, 11.69]
  radius: 4.35
- id: b1
  shape: rect
  min: [12.94, 64.85]
  max: [15.77, 72.97]
- id: b2
  shape: rect
  min: [94.54, 14.27]
  max: [98.71, 24.5]
- id: c3
  shape: circle
  position: [82.48, 79.95]
  radius: 2.38
- id: c4
  shape: circle
  position: [85.9, 50.07]
  radius: 2.97
- id: b5
  shape: rect
  min: [89.72, 58.46]
  max: [96.7, 66.51]
- id: b6
  shape: rect
  min: [43.38, 64.1]
  max: [51.95, 72.01]
- id: b8
  shape: rect
  min: [14.68, 31.75]
  max: [19.51, 44.88]
- id: c9
  shape: circle
  position: [12.13, 6.56]
  radius: 3.11
- id: b10
  shape: rect
  min: [85.97, 61.09]
  max: [96.61, 64.68]
robots:
- id: gripper-0
  position: [98.24, 34.34]
  heading: 1.53
  speed: 1.19
  turn_rate: 0.6
  capabilities: [grip]
  capacity: 1.25
  operating_cost: 1.1
  detection_range: 12.65
- id: lifter-1
  position: [40.22, 60.02]
  heading: 2.4
  speed: 0.66
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 5.39
  operating_cost: 1.63
  detection_range: 13.5
- id: lifter-2
  position: [1.64, 64.74]
  heading: 1.57
  speed: 0.78
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 5.97
  operating_cost: 2.25
  detection_range: 8.5
- id: pusher-3
  position: [92.09, 93.4]
  heading: -1.09
  speed: 1.1
  turn_rate: 0.61
  capabilities: [push]
  capacity: 3.87
  operating_cost: 1.04
  detection_range: 8.46
- id: allround-4
  position: [69.65, 84.12]
  heading: 2.54
  speed: 0.87
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.59
  operating_cost: 3.07
  detection_range: 10.06
- id: lifter-5
  position: [53.29, 26.71]
  heading: 2.37
  speed: 0.61
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 3.01
  operating_cost: 1.77
  detection_range: 8.79
- id: gripper-6
  position: [48.6, 88.6]
  heading: 1.04
  speed: 1.48
  turn_rate: 0.36
  capabilities: [grip]
  capacity: 1.41
  operating_cost: 0.98
  detection_range: 12.38
- id: allround-7
  position: [34.88, 96.26]
  heading: 0.04
  speed: 0.81
  turn_rate: 0.77
  capabilities: [push, grip, lift]
  capacity: 3.0
  operating_cost: 2.63
  detection_range: 13.94
- id: gripper-8
  position: [56.22, 38.3]
  heading: 2.44
  speed: 1.18
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 1.16
  detection_range: 7.41
parts:
- id: wheel-1
  position: [87.91, 21.71]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [63.79, 12.35]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [90.74, 42.87]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [50.26, 4.8]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [41.24, 87.23]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [28.71, 73.2]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [88.64, 4.6]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [86.34, 32.79]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [63.62, 87.36]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [61.61, 79.9]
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
