"""Data files the package ships (see README.md beside this file)."""
