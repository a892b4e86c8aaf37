"""Flights: integration with exact landing and fold events (``integration``), flying a design
with a model (``simulate``), the release height inferred from the paper's quoted glides
(``release``), the terminal and transient metrics of a flight (``metrics``) and sweeps over
designs on any executor (``sweeps``)."""
