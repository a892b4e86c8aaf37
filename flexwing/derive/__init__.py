"""Sympy derivations: the scaling laws (``scaling``), the pane and hinge mechanics (``panes``),
the Kirchhoff added-mass tensor (``kirchhoff``) and the coupled multibody wing
(``multibody``). Numbers leave a derivation only through ``lambdify``."""
