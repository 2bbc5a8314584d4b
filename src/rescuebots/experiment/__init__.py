"""The experiments, a package per kind (each with its spec, its runner and its report):
:mod:`.reproduce` (the paper's experiment and its robust edition), :mod:`.compare` (allocation
policies side by side) and :mod:`.study` (a factorial study of what the robots face); what every
report states (:mod:`.findings`), the statistics with the scenario as the unit (:mod:`.stats`)
and reading a preset (:mod:`.presets`). The kinds are registered in :mod:`rescuebots.runs.kinds`."""
