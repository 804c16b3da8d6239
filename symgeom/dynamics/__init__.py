"""Nonlinear dynamics: generated solvers for membranes (and filaments), checked against linear theory."""
