"""Package discovery: the library lives in shared/fathom, the services in services/, what
composes them (the CLI, the runners, the benches that start services) in orchestration/.

All three install as one package, `fathom` (services as `fathom.services`, orchestration as
`fathom.orchestration`), editable or as a wheel. The imports point one way: orchestration ->
services -> library (docs/layers.md, tests/test_layers.py).
"""
from setuptools import find_packages, setup

library = ["fathom"] + [f"fathom.{p}" for p in find_packages("shared/fathom")]
services = ["fathom.services"] + [f"fathom.services.{p}" for p in find_packages("services")]
orchestration = ["fathom.orchestration"] + [f"fathom.orchestration.{p}" for p in find_packages("orchestration")]

setup(
    packages=library + services + orchestration,
    package_dir={"fathom": "shared/fathom", "fathom.services": "services", "fathom.orchestration": "orchestration"},
    include_package_data=True,
    package_data={"fathom": ["py.typed"], "fathom.services.console": ["web/index.html", "web/dist/console.js"]},
)
