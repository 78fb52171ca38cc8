"""Chunked runs on an executor (private): moved to ``rotor_ss/_chunks.py``, shared with ``rotor_ss.flutter_map``."""

from .._chunks import run_chunks  # noqa: F401
