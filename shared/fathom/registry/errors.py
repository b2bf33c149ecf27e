"""Error types of the model registry, shared by the store, the service and the client.

All of them subclass ValueError (the project's rule for bad input), except the client's
transport error, which is a TimeoutError: a registry that does not answer is not bad input.
Each error has a stable ``code`` so that it survives a trip through a Zenoh error reply.
"""

from __future__ import annotations


class RegistryError(ValueError):
    """Base of every registry error."""

    code = "error"


class BadRequestError(RegistryError):
    """A malformed name, reference or request."""

    code = "bad_request"


class NotFoundError(RegistryError):
    """No such task, version, alias or model id."""

    code = "not_found"


class InvalidModelError(RegistryError):
    """The bytes offered for publishing are not a valid model file."""

    code = "invalid_model"


class CorruptBlobError(RegistryError):
    """A stored (or received) model's bytes do not match their sha256."""

    code = "corrupt"


class UnauthorizedError(RegistryError):
    """A query or reply without a valid authentication envelope (forged, stale, replayed)."""

    code = "unauthorized"


class RegistryUnavailableError(TimeoutError):
    """No registry answered a query within the timeout."""

    code = "unavailable"


_BY_CODE = {
    cls.code: cls
    for cls in (RegistryError, BadRequestError, NotFoundError, InvalidModelError, CorruptBlobError, UnauthorizedError)
}


def error_from_code(code: str, message: str) -> RegistryError:
    """Rebuild the error a remote registry reported (unknown codes become RegistryError)."""
    return _BY_CODE.get(code, RegistryError)(message)
