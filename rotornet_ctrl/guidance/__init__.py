"""Guidance laws the entry simulator calls: equilibrium glide (:mod:`.glide`)."""
