"""Figures: one function per figure, saved as PNG, PDF and CSV data."""
