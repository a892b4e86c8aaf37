"""Presentation: figures in one house style (``figures``, ``figures_coupled``,
``figures_added_mass``, ``figures_central_claim``), tables and captions (``tables``), the flight
animation (``animation``), the chapters' helpers (``book``), the front page's findings
(``findings``), the scorecard view (``scorecard``) and the paper-to-book map (``paper_map``).
Never imported by a study or the registry; the study cache's hash leaves this folder out."""
