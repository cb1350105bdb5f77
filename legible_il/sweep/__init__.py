"""Sweeps of ``rl train`` + ``eval`` trials on Ray: a YAML spec of variants and seeds, one run
folder per trial, resumable, ending in a summary table and a plot of learning curves.

:mod:`~legible_il.sweep.spec` reads and checks the spec (no Ray needed),
:mod:`~legible_il.sweep.trial` trains and evaluates one trial (on a Ray worker),
:mod:`~legible_il.sweep.runner` schedules the trials on Ray, and
:mod:`~legible_il.sweep.summary` writes summary.md, summary.json and curves.png.
"""
