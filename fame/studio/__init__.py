"""FAME studio: steer an evolution from the browser.

A local web server (:mod:`fame.studio.server`) over a results folder
(:mod:`fame.studio.folder`) that shows each generation, every shape in 3D and
the lineage, writes the user's picks and constraints into ``selections/``, and
runs the next generation through Snakemake (:mod:`fame.studio.runner`).
"""
