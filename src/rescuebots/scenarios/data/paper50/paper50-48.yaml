name: paper50-48
description: 'generated: graph cart, 7 robots, 10 parts, 3 obstacles, 0 moving'
goal:
  position: [48.91, 58.0]
  radius: 6.07
obstacles:
- id: u-base
  shape: rect
  min: [43.85, 34.65]
  max: [62.67, 36.15]
- id: u-left
  shape: rect
  min: [42.35, 15.83]
  max: [43.85, 36.15]
- id: u-right
  shape: rect
  min: [62.67, 15.83]
  max: [64.17, 36.15]
robots:
- id: gripper-0
  position: [63.17, 43.63]
  heading: -2.51
  speed: 1.44
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.64
  operating_cost: 0.81
  detection_range: 11.0
- id: lifter-1
  position: [34.74, 48.76]
  heading: -1.9
  speed: 0.82
  turn_rate: 0.65
  capabilities: [lift, push]
  capacity: 3.27
  operating_cost: 2.09
  detection_range: 7.47
- id: allround-2
  position: [36.48, 6.36]
  heading: 0.67
  speed: 0.88
  turn_rate: 0.46
  capabilities: [push, grip, lift]
  capacity: 3.5
  operating_cost: 3.33
  detection_range: 12.39
- id: pusher-3
  position: [13.57, 56.54]
  heading: 2.61
  speed: 0.82
  turn_rate: 0.62
  capabilities: [push]
  capacity: 3.62
  operating_cost: 1.13
  detection_range: 13.35
- id: allround-4
  position: [10.98, 38.27]
  heading: 2.7
  speed: 0.9
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 2.42
  operating_cost: 3.44
  detection_range: 7.1
- id: lifter-5
  position: [75.55, 97.66]
  heading: -3.11
  speed: 0.8
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 5.59
  operating_cost: 2.38
  detection_range: 11.88
- id: pusher-6
  position: [40.62, 50.18]
  heading: -1.82
  speed: 0.94
  turn_rate: 0.53
  capabilities: [push]
  capacity: 2.11
  operating_cost: 0.91
  detection_range: 11.67
parts:
- id: wheel-1
  position: [55.27, 97.21]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [79.39, 13.41]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [50.15, 97.22]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [84.94, 41.36]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [93.21, 70.76]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [90.59, 9.45]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [65.08, 87.53]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [93.12, 66.93]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [54.28, 46.63]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [13.94, 80.07]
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
