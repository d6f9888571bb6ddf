"""Baseline impedance schedulers for hydro-impedance (the paper's fuzzy table and others)."""
