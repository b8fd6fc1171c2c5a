site_name: patrol-sumo
site_description: Decentralised multi-robot patrol on the SUMO traffic simulator
repo_url: https://github.com/patrol-sumo/patrol-sumo
strict: true
theme:
  name: material
  features: [navigation.sections, navigation.top, content.code.copy, search.suggest]
  palette:
    - scheme: default
      primary: teal
exclude_docs: |
  hooks.py
hooks:
  - docs/hooks.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
            separate_signature: true
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Scenario folders: scenarios.md
  - Your own SUMO scenario: own-sumo-scenario.md
  - City traffic: city-traffic.md
  - Agent failures: faults.md
  - Strategies, beliefs and dynamics: strategies.md
  - Sweeps and reports: studies.md
  - How many cars? (plan): plan.md
  - Does handling dynamics pay? (diagnose): diagnose.md
  - Plug-ins: plugins.md
  - Learning and training: learning.md
  - The command line: cli.md
  - Results, watching, performance: results.md
  - Python API: api.md
