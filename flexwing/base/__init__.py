"""The machinery every other layer stands on: compiled right-hand sides (``compiled``), the
study cache (``cache``), input validation (``validate``), flight errors (``errors``), number
formatting (``formatting``) and the symbol-to-LaTeX map (``notation``). Imports nothing else of
flexwing."""
