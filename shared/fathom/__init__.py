"""fathom: semi-autonomous teleoperation of an underwater ROV arm over a satellite link.

The library every service imports; it imports no service (docs/layers.md). Sub-packages tell
where they sit in the picture (see ARCHITECTURE in the docs): ``tphsmm`` (learning and
reproduction), ``wire`` (messages, codec, authentication, key expressions), ``bus`` (Zenoh
sessions). The services are :mod:`fathom.services`, the CLI and the runners that compose them
:mod:`fathom.orchestration`.
"""

import os as _os

__version__ = "0.1.0"

# Every matrix here is small (at most tens of rows): BLAS threads only add wake-up latency and,
# on a 2-core machine running several services, contend with each other (a 7x7 triangular
# solve measured 0.1 ms single-threaded, up to 8 ms threaded). One thread per process unless
# the user says otherwise; this must happen before numpy is first imported.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")

# The Rerun bindings (telemetry) allocate through their own mimalloc, which by default keeps
# freed pages resident for a while and leaves the pages of exited threads (each recording part
# has its own) to be reclaimed later: over a 10-minute run that kept ~0.5-0.8 MB more in each
# recording service (fathom bench memory: engine 1.26 / 1.37 MB growth with the defaults,
# 0.72 MB with these two; link 1.06 / 0.84 -> 0.48, operator 1.26 / 1.17 -> 0.72). The Rust
# side only (the recorder's flusher and Rerun's own threads, never a control loop); this must
# happen before rerun is first imported.
_os.environ.setdefault("MIMALLOC_PURGE_DELAY", "0")
_os.environ.setdefault("MIMALLOC_ABANDONED_PAGE_PURGE", "1")
