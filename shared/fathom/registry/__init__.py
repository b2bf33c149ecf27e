"""The model registry's client and error types, shared by the registry service and the services
that fetch models from it (engine, operator, console)."""
