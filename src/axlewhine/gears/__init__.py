"""Gear geometry and mesh models: pitch cone, tooth flanks, contact, condensation."""
