"""Parametric axle housing: geometry, modes, couplings and forced response."""
