# Jupyter Book 1 configuration. The book root is the repository root; the pages live in book/.
title: "Гіроскопічні чутливі елементи: робочий зошит"
# The footer prints the author as it stands (book/_templates/author.html drops the theme's «Автор» before it) and
# «© 2026» (the catalogue book/_locales translates Sphinx's «© Copyright %s.»).
author: "Укладено за методичними вказівками Ю. Ф. Лазарєва «Основи теорії чутливих елементів систем орієнтації» (НТУУ «КПІ», 2015)"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - "**.ipynb_checkpoints"
  - gyrolab
  - tests
  - benchmarks
  - .ci
  - README.md
  - "*.egg-info"
  - .pytest_cache
  - .jupyter_cache
  - book/_static
  - book/_ext
  - book/_lab
  - book/_locales
  - book/_templates

execute:
  execute_notebooks: force   # every build runs every notebook
  allow_errors: false
  raise_on_error: true       # an exception in a cell fails the build
  timeout: 120               # seconds per cell; chapter notebooks run in seconds
  stderr_output: error       # a warning printed by a notebook fails the build too

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
  myst_dmath_double_inline: true

html:
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true
  extra_footer: "Числа й формули обчислює бібліотека gyrolab; надруковані відповіді практикуму — лише для порівняння."

latex:
  # The PDF is printed from the HTML (book/_pdf/print_book.py), not typeset by LaTeX; sphinx-jupyterbook-latex
  # would force numfig back on for every builder (its config-inited hook), undoing `numfig: false` below.
  use_jupyterbook_latex: false

launch_buttons:
  notebook_interface: jupyterlab

sphinx:
  extra_extensions:
    - sphinx-mathjax-offline   # MathJax from the build's _static, not a CDN
  local_extensions:
    gyrolab_sphinx: book/_ext  # the variant switches' images, the page's scripts, the interface's catalogue, search
  config:
    html_context:
      default_mode: light      # the theme logs a console error when no colour mode is set
    language: uk
    # The interface in Ukrainian: Sphinx's, the themes' and the search page's strings from one catalogue,
    # book/_locales/uk/LC_MESSAGES/sphinx.po (compiled when the book is built, book/_ext/gyrolab_locale.py);
    # the theme's components that write English without a catalogue are overridden in book/_templates.
    locale_dirs: [book/_locales]
    templates_path: [book/_templates]
    # Figures carry their number in the caption text («Рис. 2.3. …», cell metadata "mystnb"; see CONTRIBUTING.md,
    # Figures): Sphinx's numfig would print «Fig. 21» (uk has no translation of "Fig. %s", and with no numbered
    # toctree it counts through the whole book, not per chapter), so it is off and nothing is numbered twice.
    numfig: false
    html_static_path: [book/_static]
    html_css_files: [gyrolab.css]
    html_js_files: [gyrolab.js]   # the variant switches (gyrolab/present/switch.py)
    html_show_copyright: true
    mathjax3_config:
      loader:                    # what _static/mathjax/startup.js loads (book/_ext/gyrolab_sphinx.py, MATHJAX_PATH)
        # [tex]/boldsymbol, which MathJax would fetch when it first meets \boldsymbol: loaded with it, so that
        # typesetting never waits for a file (gyrolab.js typesets what is left at once before printing)
        load: [input/tex, output/chtml, a11y/assistive-mml, "[tex]/boldsymbol"]
      tex:
        packages: {"[+]": [boldsymbol]}
      options:
        enableMenu: false        # MathJax's context menu speaks only English (myst-parser adds processHtmlClass here)
    nb_merge_streams: true
    nb_render_markdown_format: myst   # markdown outputs (worked solutions) with tables and dollar math
    nb_code_prompt_show: "Показати результат"
    nb_code_prompt_hide: "Сховати результат"
    # The built book has no kernel: show a picker's static rendering (Markdown, image) rather than a dead widget
    nb_mime_priority_overrides:
      - [html, application/vnd.jupyter.widget-view+json, 85]
    # ...so the widget manager is not needed, and it would come from a CDN: the book must work offline
    nb_ipywidgets_js: {}
