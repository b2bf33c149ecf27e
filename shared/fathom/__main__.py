"""``python -m fathom``: the CLI (:mod:`fathom.orchestration.cli`).

The one module of the library that points upwards, and only when run, so that importing
:mod:`fathom` never loads the orchestration layer.
"""
if __name__ == "__main__":
    from fathom.orchestration.cli import entry

    entry()
