"""flexwing: executable companion to Vincent, Zheng, Costello & Kanso, "Enhanced flight
performance in non-uniformly flexible wings".

Modules, in the order data flows: constants -> designs -> scaling / aero -> models ->
simulate -> metrics -> studies -> claims -> figures.
"""

__version__ = "0.1.0"
