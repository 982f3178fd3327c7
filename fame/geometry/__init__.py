"""The geometry layer: the shape format and what is computed on a shape's parts.

``shape`` (the format), ``sampling`` (surface points), ``solids`` (parts as
solids), ``contacts``, ``groups`` (part groups), ``validity``, ``cleaning``,
``preprocess`` (the *preprocess* stage), ``units`` (metres per unit), and the
part-group operations every hybrid is made by: ``compose`` (exchange, insert,
join) and ``placement`` (where an exchanged group goes).
"""
