"""The package version, written once: pyproject.toml reads it (``[tool.setuptools.dynamic]``).

A leaf module without imports, so any room (the store included) may import it without reaching
up to the package root.
"""

__version__ = "0.1.0"
