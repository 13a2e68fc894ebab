"""vtukit: lip-marker capture to Viseme Transition Units (the library behind vtu-pipeline)."""

__version__ = "0.1.0"
