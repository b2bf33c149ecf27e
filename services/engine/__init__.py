"""The offshore cognitive engine: mode machine, mixed mapping, autonomous planner (Sect. 3.5, 5.6)."""
