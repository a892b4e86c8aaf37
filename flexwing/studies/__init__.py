"""The cached computations of the chapters, one module per topic: the paper's own results
(``paper``), the wind tunnel and its flutter extension (``tunnel``), the coupled wing
(``coupled``), added mass with the APW plate (``added_mass``), the central claim put to a
physical test (``central_claim``), the calibration of the model against the measurements
(``calibration``), the bands it puts on the trend figures (``bands``), the measurement rows'
own flights under its draws that the band grids do not hold (``draw_flights``) and the
detectors that read a chordwise flight (``detectors``).

Reached through the package, ``from flexwing import studies`` then ``studies.paper.X``, so that a
study never shares a name with the model of the same topic (``flexwing.models.coupled``). A study
module imports another by name (``from flexwing.studies.paper import control_flight``), never
through this package, so that the package's import order does not matter."""

from flexwing.studies import (  # noqa: F401
    added_mass,
    bands,
    calibration,
    central_claim,
    coupled,
    detectors,
    draw_flights,
    paper,
    tunnel,
)
