"""Tapered roller bearing load-deflection, stiffness and the shaft-bearing system."""
