"""fathom: semi-autonomous teleoperation of an underwater ROV arm over a satellite link.

The library every service imports. Sub-packages tell where they sit in the picture
(see ARCHITECTURE in the docs): ``tphsmm`` (learning and reproduction), ``wire`` (messages,
codec, authentication, key expressions), ``bus`` (Zenoh sessions), ``commands`` (the CLI).
"""

import os as _os

__version__ = "0.1.0"

# Every matrix here is small (at most tens of rows): BLAS threads only add wake-up latency and,
# on a 2-core machine running several services, contend with each other (a 7x7 triangular
# solve measured 0.1 ms single-threaded, up to 8 ms threaded). One thread per process unless
# the user says otherwise; this must happen before numpy is first imported.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_var, "1")
