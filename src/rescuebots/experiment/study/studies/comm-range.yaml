name: comm-range
description: >-
  The paper's fifty scenarios with a communication range from 5 units to global, relay through
  robots in range off and on, and message loss from 0 to 50%, under the immune protocol and the
  three baselines that talk (greedy, the auction, CBBA; the oracle sends no message). With global
  messaging relay changes nothing: those cells repeat the missions without relay.
question: >-
  The paper's future work: how much does a limited communication range cost, does relaying help,
  and which allocation policy copes best with lossy, short-range messaging?
base:
  suite: paper50
factors:
  communication.range: [5, 10, 25, 50, null]
  communication.relay: [false, true]
  communication.loss: [0, 0.1, 0.3, 0.5]
  allocator: [immune, greedy, auction, cbba]
series: allocator
trials: 20
seed: 2027
