"""The services (``fathom.services``): one folder per process, each a pure core and a thin
Zenoh shell. They import the library (``fathom``), never the orchestration, and of each other
only an ``api.py`` (docs/layers.md)."""
