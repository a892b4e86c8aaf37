"""The paper's facts: its constants and fitted coefficients (``constants``), the numbers it
quotes, read from the claims registry's data file (``quoted``), and the wing designs of its
Table 1 (``designs``)."""
