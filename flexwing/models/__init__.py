"""Mechanical models. Each exposes ``rhs(t, y, p)`` and ``params(wing, paper)``."""
