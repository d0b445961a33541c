site_name: hydroride
site_description: Semi-active hydro-pneumatic suspension design for autonomous mining trucks
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - Commands: commands.md
  - Study files: study-files.md
  - The model: model.md
  - Results: results.md
  - Performance: performance.md
  - Installing: install.md
  - Input limits: limits.md
  - Architecture: architecture.md
