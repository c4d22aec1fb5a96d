"""Layer 3: the case, the merged configuration of one study case as the stages read it."""
