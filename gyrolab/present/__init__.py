"""What the reader sees: views of solutions (Markdown with LaTeX, and plain text), figures, widgets, reports.

* :mod:`.base` — the base of every view and report (a title, plain text, Markdown or HTML); :mod:`.html` — the one
  writer of HTML markup (escaping, tables, pages), for the views, the reports and the teaching tools' pages;
* :mod:`.views` — worked solutions, comparison tables, formula lists; :mod:`.kinematics_views`,
  :mod:`.equations_views`, :mod:`.simulation_views` — the views of chapters 2 and 3 and of the simulations;
  :mod:`.rendering` — how a notebook shows a view or a figure of a variant, kept on disk for the book's tasks;
* :mod:`.figures` — figures as PNG images; :mod:`.plots`, :mod:`.sensing_plots`, :mod:`.simulation_plots` —
  the book's figures, each drawn by ``draw_<what>(ax, data)`` from :mod:`gyrolab.course.figure_data`;
* :mod:`.widgets` — the variant picker and the sliders; :mod:`.switch` — a picker in the built book, a switch over
  every variant pre-rendered; :mod:`.reports` — the errata page, the planet tables, the formula-sheet page;
  :mod:`.booktoc` — the book's table of contents;
* :mod:`.animation` — the instruments' motion from the full model, played in the page (canvas, no CDN);
  :mod:`.confirmation_views` — the qualitative answers beside the full model's;
* :mod:`.captions` — what a reader calls a quantity or an answer: Ukrainian words, the symbol in Unicode, the
  unit (plain text and HTML), with inline TeX turned into plain text.

May import: gyrolab.course, gyrolab.mechanics and gyrolab.core.
"""
