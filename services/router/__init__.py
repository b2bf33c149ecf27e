"""One Zenoh router per island (``fathom router``)."""
