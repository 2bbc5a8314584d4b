name: test50c-00
description: 'generated: graph cart, 6 robots, 10 parts, 7 obstacles, 2 moving'
goal:
  position: [57.02, 49.36]
  radius: 5.4
obstacles:
- id: b0
  shape: rect
  min: [38.41, 90.96]
  max: [42.83, 95.27]
- id: c1
  shape: circle
  position: [67.23, 22.24]
  radius: 2.14
- id: c2
  shape: circle
  position: [36.75, 72.9]
  radius: 2.87
- id: b3
  shape: rect
  min: [31.94, 27.15]
  max: [35.52, 39.54]
- id: c4
  shape: circle
  position: [38.53, 70.59]
  radius: 2.24
- id: b5
  shape: rect
  min: [85.83, 52.82]
  max: [91.75, 59.08]
- id: b7
  shape: rect
  min: [67.29, 47.97]
  max: [71.69, 60.49]
dynamic_obstacles:
- id: d0
  position: [15.89, 13.9]
  radius: 2.35
  speed: 0.75
  heading: -2.55
  motion: random_walk
- id: d1
  position: [40.05, 80.23]
  radius: 1.69
  speed: 0.48
  heading: 2.1
  motion: random_walk
robots:
- id: allround-0
  position: [20.58, 17.98]
  heading: 0.21
  speed: 1.1
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 3.15
  operating_cost: 3.56
  detection_range: 7.57
- id: pusher-1
  position: [31.49, 19.69]
  heading: -0.55
  speed: 1.24
  turn_rate: 0.75
  capabilities: [push]
  capacity: 2.88
  operating_cost: 1.2
  detection_range: 11.5
- id: pusher-2
  position: [41.06, 55.89]
  heading: -1.83
  speed: 0.81
  turn_rate: 0.33
  capabilities: [push]
  capacity: 3.78
  operating_cost: 1.03
  detection_range: 13.19
- id: lifter-3
  position: [53.92, 6.9]
  heading: 3.04
  speed: 0.89
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.26
  operating_cost: 2.37
  detection_range: 12.77
- id: gripper-4
  position: [59.57, 86.86]
  heading: -1.28
  speed: 1.43
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.34
  operating_cost: 0.87
  detection_range: 11.67
- id: allround-5
  position: [3.4, 95.42]
  heading: -1.87
  speed: 1.16
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 2.34
  operating_cost: 3.37
  detection_range: 10.67
parts:
- id: wheel-1
  position: [31.82, 93.78]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [76.99, 4.32]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [18.66, 43.46]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [93.94, 68.67]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [10.77, 41.07]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [84.62, 15.5]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [93.4, 77.56]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [19.81, 51.48]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [73.87, 90.89]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [95.99, 25.33]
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
