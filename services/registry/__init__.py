"""Model registry: versions learned TP-HSMM model files (store core + Zenoh shell + client)."""
