name: ablation
description: >-
  The paper's intuitive weights (its Table 1) with one term of the cost function at a time set to
  zero, on the fifty paper50 sites, conflict resolution on; every cell on the same missions. Only
  a weight set's direction matters (scaling all seven by a positive constant changes no mission),
  and some terms are constant within a decision (bidders for one part share its effort; a robot
  choosing between parts has one speed and one operating cost), so a term may matter little even
  with a large weight.
question: >-
  Which terms of the cost function do the missions depend on? Is there anything in the weights to
  optimise?
base:
  suite: paper50
  weights: intuitive
factors:
  weights: [intuitive, "intuitive:distance=0", "intuitive:velocity=0", "intuitive:angle=0", "intuitive:effort=0",
            "intuitive:priority=0", "intuitive:cost=0", "intuitive:obstacles=0"]
trials: 20
seed: 2039
measures: [time, completed, messages]
