"""Lumped-parameter geared rotor dynamics (14 DOF): matrices, modes, forced and nonlinear response."""
