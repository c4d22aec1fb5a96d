"""Rotating shaft finite elements (propeller shaft) and their coupling to the gear model."""
