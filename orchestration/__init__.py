"""What composes the services: the CLI (:mod:`.cli`), its commands (:mod:`.commands`), the
runners that start or simulate whole systems (:mod:`.runner`: up, sim, eval, sweep, chaos,
attack, memory) and the benchmarks that start services (:mod:`.bench`).

The top layer: it may import the services and the library; nothing imports it (except
``python -m fathom``, which runs the CLI).
"""
