"""``legible-il eval`` and ``legible-il score``: a policy, the demonstrator or a dataset scored
per viewpoint with the automatic observer of :mod:`legible_il.legibility`, and the report,
view map and plots of the result."""
