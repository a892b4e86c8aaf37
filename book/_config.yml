# Jupyter Book 1 configuration. Strict: `make book` passes -W -n --keep-going, so any warning,
# broken reference or failing cell fails the build.
title: "Non-uniformly flexible wings (Vincent et al.), rebuilt and checked"
author: the flexwing developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, _notebooks, _ext, _generated, _templates, "**.ipynb_checkpoints", README.md]

execute:
  execute_notebooks: cache
  timeout: 900
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - deflist
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: true
  home_page_in_navbar: true

latex:
  latex_documents:
    targetname: flexwing.tex

sphinx:
  local_extensions:
    dedupe_js: _ext/
    bibstyle: _ext/
    glue_numbers: _ext/
    docstrings: _ext/
    numref_doctrees: _ext/
    a11y: _ext/
    provenance: _ext/
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx.ext.autodoc
  config:
    templates_path: [_templates]
    autodoc_typehints: none
    autodoc_preserve_defaults: true
    nitpick_ignore:
      - [py:class, concurrent.futures.Executor]
      - [py:mod, flexwing.models._coupled_generated]
    add_module_names: false
    python_display_short_literal_types: true
    autodoc_member_order: bysource
    autodoc_default_options:
      undoc-members: false

    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    nb_render_markdown_format: myst
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    bibtex_default_style: authoryear
    html_show_sphinx: false
    html_theme_options:
      use_download_button: true
      repository_url: ""
    myst_heading_anchors: 3
