# The flightdyn documentation site: `pip install ".[docs]"`, then `mkdocs serve` (or
# `mkdocs build --strict`, which tests/test_docs_code.py runs). The hook
# (tools/docs_hooks.py) executes the code blocks of the tutorials and how-to guides while the
# site is built, publishes the figures they write, and generates the validation page.
site_name: flightdyn
site_description: Aircraft and rotorcraft flight dynamics and control, following the AERO0003 course
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
  palette:
    - scheme: default
      toggle: {icon: material/brightness-4, name: Dark mode}
    - scheme: slate
      toggle: {icon: material/brightness-7, name: Light mode}
hooks:
  - tools/docs_hooks.py
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - mkdocs-click
  - pymdownx.arithmatex:
      generic: true
extra_javascript:
  - javascripts/mathjax.js
  - https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            heading_level: 2
            members_order: source
            merge_init_into_class: true
            show_if_no_docstring: false
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started:
      - Install and first commands: getting-started.md
      - The aircraft catalogue: catalogue.md
  - Tutorials:
      - tutorials/index.md
      - 1. Geometry, mass and the atmosphere: tutorials/01-geometry-mass-atmosphere.md
      - 2. Trim and linearisation of the 6-DOF model: tutorials/02-trim-linearisation.md
      - 3. Modes and their approximations: tutorials/03-modes.md
      - 4. The chapter-4 assignment: tutorials/04-assignment.md
      - 5. Static stability, controls fixed and free: tutorials/05-static-stability.md
      - 6-7. Derivatives by DATCOM: tutorials/06-datcom.md
      - 8. A helicopter rotor in hover, the power curve: tutorials/08-rotor.md
      - Handling qualities and a yaw damper: tutorials/09-handling-yaw-damper.md
  - How-to guides:
      - Write an aircraft TOML file: how-to/aircraft-file.md
      - Bring a MATLAB model: how-to/matlab-model.md
      - Compare with python-control: how-to/python-control.md
      - Batch simulation: how-to/batch-simulation.md
      - A one-page HTML report of an aircraft: report.md
      - Sweep the flight envelope: sweep.md
      - Use a JSBSim aircraft: jsbsim.md
  - Reference:
      - Python API: reference/api.md
      - Python API in a notebook: python-api.md
      - Command line (generated): reference/cli.md
      - Command line, flags and JSON: cli.md
      - The chapter-4 assignment commands: assignment.md
      - Aircraft files (TOML): aircraft-files.md
      - MATLAB .m files: m-files.md
      - Digital DATCOM decks: datcom-decks.md
      - Input validation: validation.md
      - Limits: limits.md
      - Glossary: glossary.md
      - Architecture: architecture.md
  - Theory:
      - Linear equations, solution, modes: theory.md
      - The nonlinear 6-DOF model: nonlinear.md
      - Simulation: simulation.md
      - Geometry: geometry.md
      - Static stability: static-stability.md
      - Derivatives from first principles: first-principles.md
      - DATCOM methods: datcom.md
      - DATCOM controls: datcom-controls.md
      - DATCOM zero-lift drag: datcom-drag.md
      - Handling qualities: handling-qualities.md
      - Transfer functions and SAS: control.md
      - Rotorcraft: rotorcraft.md
      - The 6-DOF on JSBSim aerodynamics: jsbsim-nonlinear.md
  - Validation:
      - Reference cases and agreement: validation/reference-cases.md
      - What checking the data taught: reference-data.md
  - Performance: performance.md
