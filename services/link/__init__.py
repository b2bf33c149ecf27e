"""The satellite link: a pure shaping core (profile, loss, outages, shaper, accounting, core)
and its Zenoh shell (:mod:`.service`), the only process on both islands."""
