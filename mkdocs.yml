site_name: rescuebots
site_description: Heterogeneous robot teams searching a disaster site and pushing parts home, the immune-inspired protocol that shares the work, and the experiments around it.
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
nav:
  - Home: index.md
  - Getting started: guide/getting-started.md
  - Guides:
      - Reproducing the paper: guide/reproduce.md
      - Comparing allocation policies: guide/compare.md
      - Studies: guide/studies.md
      - Learned allocation: guide/learning.md
      - Optimising the weights: guide/optimise.md
      - "The weights' landscape": guide/landscape.md
      - Watching a mission: guide/viewer.md
  - The model:
      - Specification: model.md
      - Model choices: model-choices.md
  - Results:
      - results.md
      - The paper's experiment: paper-report/report.md
      - The robust edition: robust-report/report.md
      - Allocation policies compared: compare-report/report.md
      - Policies against the exact relaxation: compare-small/report.md
      - Team size: studies/team-size/report.md
      - Composition: studies/composition/report.md
      - Communication range: studies/comm-range/report.md
      - Failures: studies/failures/report.md
      - Patience: studies/patience/report.md
      - Knowledge: studies/knowledge/report.md
      - Ablation: studies/ablation/report.md
      - Ablation, the paper's regime: studies/ablation-paper/report.md
      - "The weights' landscape": landscape/report.md
      - "The weights' landscape, the paper's regime": landscape-paper/report.md
      - Optimisers compared over runs: optimizers/report.md
      - Optimisers compared over runs, the paper's regime: optimizers-paper/report.md
      - The learning example: learning/README.md
  - Architecture: architecture.md
  - How-tos:
      - Add a policy: howto/add-a-policy.md
      - Add a robot ability: howto/add-a-robot-ability.md
      - Add a study: howto/add-a-study.md
      - Add a figure: howto/add-a-figure.md
  - Performance: performance.md
  - Reliability: reliability.md
  - Changelog: changelog.md
  - API reference:
      - reference/index.md
      - Running missions: reference/engine.md
      - The mission state: reference/state.md
      - Allocation policies: reference/policies.md
      - Scenarios: reference/scenarios.md
      - The learning environment: reference/env.md
      - Experiments: reference/experiments.md
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
validation:
  omitted_files: info
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
