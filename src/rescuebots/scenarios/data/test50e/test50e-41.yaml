name: test50e-41
description: 'generated: graph none, 8 robots, 5 parts, 0 obstacles, 0 moving'
goal:
  position: [56.4, 55.66]
  radius: 5.83
robots:
- id: allround-0
  position: [22.25, 17.84]
  heading: -0.02
  speed: 0.98
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 3.25
  operating_cost: 3.06
  detection_range: 13.41
- id: lifter-1
  position: [41.69, 72.69]
  heading: 3.07
  speed: 0.94
  turn_rate: 0.71
  capabilities: [lift, push]
  capacity: 5.39
  operating_cost: 1.68
  detection_range: 9.69
- id: allround-2
  position: [40.91, 27.42]
  heading: -0.12
  speed: 1.12
  turn_rate: 0.59
  capabilities: [push, grip, lift]
  capacity: 3.03
  operating_cost: 3.02
  detection_range: 7.94
- id: gripper-3
  position: [91.21, 12.93]
  heading: -2.26
  speed: 1.33
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.54
  operating_cost: 0.9
  detection_range: 12.06
- id: lifter-4
  position: [26.82, 47.57]
  heading: -0.45
  speed: 0.64
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 3.15
  operating_cost: 2.38
  detection_range: 13.42
- id: pusher-5
  position: [19.99, 7.92]
  heading: 0.91
  speed: 1.26
  turn_rate: 0.49
  capabilities: [push]
  capacity: 3.37
  operating_cost: 1.09
  detection_range: 11.44
- id: gripper-6
  position: [58.6, 75.87]
  heading: 1.02
  speed: 1.42
  turn_rate: 0.63
  capabilities: [grip]
  capacity: 1.68
  operating_cost: 0.9
  detection_range: 11.18
- id: lifter-7
  position: [92.72, 53.54]
  heading: -0.1
  speed: 0.86
  turn_rate: 0.63
  capabilities: [lift, push]
  capacity: 3.49
  operating_cost: 2.22
  detection_range: 9.32
parts:
- id: p0
  position: [56.31, 96.81]
  radius: 0.9
  weight: 3.2
  effort: 1.97
  capability: grip
- id: p1
  position: [72.22, 16.08]
  radius: 1.22
  weight: 3.38
  effort: 0.63
  capability: push
- id: p2
  position: [51.92, 22.8]
  radius: 1.89
  weight: 0.75
  effort: 15.71
  capability: push
- id: p3
  position: [66.3, 4.19]
  radius: 1.22
  weight: 3.08
  effort: 1.32
  capability: grip
- id: p4
  position: [25.63, 77.32]
  radius: 1.57
  weight: 5.65
  effort: 1.15
  capability: grip
