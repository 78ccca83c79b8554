"""Python client for a SynopSet server's REST API (standard library only; pandas optional)."""

from .client import Client, SynopsetError

__all__ = ["Client", "SynopsetError"]
