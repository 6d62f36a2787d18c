# `make docs` builds this into site/ (strict: a broken link, anchor or reference fails).
# Offline: no plugin that fetches anything (no privacy/social plugin, no repo_url stats,
# theme.font false so no web fonts); pages open from disk (use_directory_urls false).
# The nav lists every page: a page left out of it fails the strict build (omitted_files).
site_name: eaoa
site_description: Energy-aware 3-D obstacle avoidance in coverage path planning for UAVs
docs_dir: docs
site_dir: site
use_directory_urls: false
strict: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Install: install.md
  - Using it:
      - Scenario files: scenarios.md
      - Real data and terrain: terrain.md
      - "Surveys: camera, overlaps, photos": survey.md
      - Commands: commands.md
      - The methods: methods.md
      - "Phase 1 by the energy model": phase1.md
      - "Energy-aware choices: eaoa-energy": energy-choice.md
      - "Comparing methods: no plan, best, frame defaults": comparison.md
      - Reading the pictures: pictures.md
      - "Simulation outputs: animation, live MAVLink": sim-outputs.md
      - Conventions: conventions.md
      - Hostile input and faults: hostile-input.md
      - "Online: closed-loop with a depth camera": sim.md
  - Results:
      - The paper reproduced: paper.md
      - Flight model: flight-model.md
      - "Priced as flown: one mission for plan, fly, sorties, export": priced-is-flown.md
      - Findings of the batch runs: findings.md
      - Benchmarks: benchmarks.md
  - Code:
      - Library: library.md
      - Extending: extending.md
      - Layout: layout.md
      - API:
          - api/index.md
          - Scenarios: api/scenario.md
          - "Phase 1: the top view": api/topview.md
          - "Phase 2: one decision": api/avoidance.md
          - Obstacles: api/scene.md
          - Planners: api/planners.md
          - Pipeline and metrics: api/pipeline.md
          - Energy models: api/energy.md
          - Flight model: api/flight.md
          - Surveys: api/survey.md
          - Missions: api/export.md
          - The independent checker: api/check.md
          - "The paper's experiments": api/paper.md
theme:
  name: material
  font: false
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            # the docstrings' "Parameters" sections read `name : what it is [unit]`, which the
            # numpy parser would take for types: render them as written (Markdown)
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            show_if_no_docstring: false
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences
