"""Package discovery: the library lives in shared/fathom, the services in services/.

Both install as one package, `fathom` (services as `fathom.services`), editable or as a wheel.
"""
from setuptools import find_packages, setup

library = ["fathom"] + [f"fathom.{p}" for p in find_packages("shared/fathom")]
services = ["fathom.services"] + [f"fathom.services.{p}" for p in find_packages("services")]

setup(
    packages=library + services,
    package_dir={"fathom": "shared/fathom", "fathom.services": "services"},
    include_package_data=True,
    package_data={"fathom": ["py.typed"], "fathom.services.console": ["web/index.html", "web/dist/console.js"]},
)
