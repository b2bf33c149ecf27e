"""fathom: semi-autonomous teleoperation of an underwater ROV arm over a satellite link.

The library every service imports. Sub-packages tell where they sit in the picture
(see ARCHITECTURE in the docs): ``tphsmm`` (learning and reproduction), ``wire`` (messages,
codec, authentication, key expressions), ``bus`` (Zenoh sessions), ``commands`` (the CLI).
"""

__version__ = "0.1.0"
