"""The human legibility study: the paper's pause-and-guess evaluation with people, in the
browser, and the automatic observer calibrated against them.

- :mod:`~legible_il.study.create`: clips per condition from ``legible-il eval`` outputs, into a
  self-contained study folder (:mod:`~legible_il.study.folder`, :mod:`~legible_il.study.clips`);
- :mod:`~legible_il.study.serve`, :mod:`~legible_il.study.app`, :mod:`~legible_il.study.store`:
  the participant web app (FastAPI on uvicorn) and its database (SQLAlchemy: SQLite or
  PostgreSQL; :mod:`~legible_il.study.tables`, :mod:`~legible_il.study.database`), with
  counterbalanced orders (:mod:`~legible_il.study.order`);
- :mod:`~legible_il.study.simulate`: simulated participants in headless Chromium, each a noisy
  observer (:mod:`~legible_il.study.model`);
- :mod:`~legible_il.study.analysis`, :mod:`~legible_il.study.report`,
  :mod:`~legible_il.study.export`, :mod:`~legible_il.study.fit`: the numbers, the report, every
  answer as a table, and the observer fitted to the answers.

Importing this package imports none of them (the command line stays fast).
"""
