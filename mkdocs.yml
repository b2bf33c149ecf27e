site_name: fathom
site_description: Semi-autonomous teleoperation of an underwater ROV arm over a satellite link
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  hooks/
  *.sh
  *.py
hooks:
  - docs/hooks/mathml.py
# No repo_url: the site is read where it is built. Nothing is fetched at run time.

theme:
  name: material
  font: false          # no web fonts from outside: the system's fonts
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          # fathom itself from the installed package (pip install -e ".[docs]"); the orchestration
          # layer, which setup.py maps into fathom.orchestration, from its folder here
          paths: [.]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_toc_entry: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2
            merge_init_into_class: true
            separate_signature: true
            extensions:
              - griffe_pydantic:
                  schema: false

markdown_extensions:
  - admonition
  - attr_list
  - footnotes
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  nav:
    omitted_files: info
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    absolute_links: warn
    unrecognized_links: warn
    anchors: warn

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Concepts: concepts.md
  - Using fathom:
      - Deployment: deployment.md
      - Docker Compose: compose.md
      - The console: console.md
      - The link and its coding: link.md
      - Security and supervision: security.md
      - Sweeps: sweep.md
      - The learning core: learning.md
      - Restore policy: restore-policy.md
      - ROS 2 and MCAP: ros2.md
      - Failure classes: failures.md
      - Layers of the code: layers.md
  - Results:
      - Benchmarks: benchmarks.md
      - Evaluation report: eval/report.md
      - "Sweep: valve discrepancy": sweeps/valve-discrepancy/report.md
      - "Sweep: cut by link": sweeps/cut-by-link/report.md
  - Troubleshooting: troubleshooting.md
  - API reference:
      - fathom.tphsmm: api/tphsmm.md
      - fathom.wire: api/wire.md
      - fathom.linkcode: api/linkcode.md
      - Scenario and sweep files: api/schemas.md
