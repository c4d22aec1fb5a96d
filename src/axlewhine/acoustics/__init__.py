"""Sound radiation: BEM, acoustic transfer vectors, ISO 3745 sound power."""
