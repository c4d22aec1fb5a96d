"""Finite-element helpers shared by stages: elasticity assembly, eigen-solution, Craig-Bampton."""
