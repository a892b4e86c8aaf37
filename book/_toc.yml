format: jb-book
root: intro
parts:
  - caption: Foundations
    numbered: true
    chapters:
      - file: designs
      - file: scaling
  - caption: Models
    numbered: true
    chapters:
      - file: rigid
      - file: calibration
      - file: spanwise
      - file: chordwise
  - caption: Stiffness and flow
    numbered: true
    chapters:
      - file: stiffness
      - file: tunnel
      - file: central_claim
  - caption: Beyond the paper
    numbered: true
    chapters:
      - file: coupled
      - file: added_mass
  - caption: Reference
    numbered: true
    chapters:
      - file: scorecard
      - file: map
      - file: derivations
      - file: notes
      - file: references
  - caption: API reference
    chapters:
      - file: api
        sections:
          - file: api_base
          - file: api_paper
          - file: api_derive
          - file: api_models
          - file: api_flight
          - file: api_studies
          - file: api_registry
          - file: api_present
