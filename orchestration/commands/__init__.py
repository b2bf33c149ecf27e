"""CLI commands, one module each (discovered by :mod:`fathom.orchestration.cli`)."""
