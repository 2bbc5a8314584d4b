"""Experiments: the SQLite store of runs, generations and weight sets."""
