name: failures-quick
description: The failures study in seconds (four sites, two trials), for a first look and for the tests.
question: How many missions survive k failures? (a quick look)
base:
  generate: {seed: 3001, count: 4, parts: [8, 8]}
  team: {size: 12, lead: true}
  scenario: {faults: {window: [1, 400]}}
factors:
  faults.kind: [stop, mute, halve]
  faults.count: [0, 2, 6]
series: faults.kind
trials: 2
seed: 2027
measures: [time, completed, messages, delivered]
analysis: failures
