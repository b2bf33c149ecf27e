"""Benchmarks that start services or compose several of them (``fathom bench ...``)."""
