"""flexwing: executable companion to Vincent, Zheng, Costello & Kanso, "Enhanced flight
performance in non-uniformly flexible wings".

The package's folders are its layers, in the order data flows; a module imports only from its
own layer and those before it (tests/test_layers.py):

* ``base``: compiled right-hand sides, the study cache, validation, errors, formatting, notation;
* ``paper``: the paper's constants, its quoted numbers and the wing designs;
* ``derive``: sympy derivations (scaling laws, pane, multibody and added-mass mechanics);
* ``models``: the force laws and the mechanical models, and the table that names them;
* ``flight``: integration with exact events, flying a design, the release height, metrics,
  sweeps;
* ``studies``: the cached computations of the chapters;
* ``registry``: the claims registry and the checks its rows evaluate;
* ``present``: figures, tables, the animation, the front page's findings, the scorecard view.

The command line (``cli``, ``python -m flexwing``), the benchmark (``bench``) and the study-cache
prefill (``prefill``) sit at the top.
"""

__version__ = "0.1.0"
