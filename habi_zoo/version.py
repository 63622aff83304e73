"""The package version (a leaf module, so the lowest layers can record it)."""

__version__ = "0.1.0"
