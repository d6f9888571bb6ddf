"""Learned impedance schedulers (stable-baselines3 agents) for hydro-impedance."""
