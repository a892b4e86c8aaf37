"""The claims registry: the registry and its verdicts (``claims``), the checks its rows evaluate
(``checks``), the paper's qualitative words made numbers (``criteria``) and the derivations
table (``derivations``)."""
