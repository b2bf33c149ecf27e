"""What every ``fathom bench`` shares: the error a benchmark raises when it cannot measure."""

from __future__ import annotations


class BenchFailed(RuntimeError):
    """A benchmark could not measure (nothing got through, a service did not start): its message
    is one line for the user, and ``fathom bench`` exits 1 with it instead of a traceback."""
