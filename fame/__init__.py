"""FAME: functionality-aware model evolution of part-segmented 3D shapes."""

__version__ = "0.1.0"
