"""Running scenarios: in one process on a virtual clock (sim) or as real processes (up)."""
