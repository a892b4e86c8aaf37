"""The registry's words: the roles, kinds, forms and verdicts a row of ``data/claims.toml`` can
take (their meanings are given in :mod:`flexwing.registry.claims`).

A module of its own, with no imports, so that the command line can offer the verdicts without
loading the registry and the models behind it (about 2 s)."""

ROLES = ("claim", "input", "setting", "definition", "calibrated")
ORIGINS = ("paper", "extension", "peer")
#: What a row is about; the first four are the paper's scorecard.
KINDS = ("erratum", "judgement", "model", "measurement", "extension", "peer")
PAPER_KINDS = KINDS[:4]
FORMS = ("value", "upper", "lower", "range")
HEDGES = ("printed", "about", "order", "nearly_order", "exact", "bound")
COMPARES = ("ratio", "difference", "none")
PAPER_MODEL = ("matches", "misses", "not stated")
AMBIGUOUS = "ambiguous reading"
UNTESTABLE = "not testable with this model"
OUTSIDE = "outside the model's validity"
CLAIM_VERDICTS = ("reproduced", "differs", AMBIGUOUS, UNTESTABLE, OUTSIDE, "needs data", "error")
VERDICTS = CLAIM_VERDICTS + ("input", "setting", "definition", "calibrated")
#: The factors by which every threshold is varied (the scorecard's half / double columns).
THRESHOLD_SCALES = {"half": 0.5, "double": 2.0}
