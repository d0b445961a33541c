site_name: hydroride
site_description: Semi-active hydro-pneumatic suspension design for autonomous mining trucks
# The figures the pages show live in results/; scripts/docs.sh stages them beside the
# pages and builds the site from there into build/site/ (a plain `mkdocs build` of docs/
# alone would miss them).
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: mkdocs
  # highlight.js would load from a CDN: the site stays whole offline without it.
  highlightjs: false
extra_css:
  - css/site.css
markdown_extensions:
  - toc:
      permalink: true
  - tables
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - Commands: commands.md
  - Study files:
      - Study files: study-files.md
      - Parameter reference: reference/params.md
      - Metric reference: reference/metrics.md
      - The reference truck: reference-truck.md
  - Model: model.md
  - Results: results.md
  - Performance: performance.md
  - Install: install.md
  - Limits: limits.md
  - Architecture: architecture.md
