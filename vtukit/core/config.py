"""Load and validate the study configuration outside Snakemake (the CLI and tests use this;
the Snakefile validates with the same schema through snakemake.utils.validate)."""

from __future__ import annotations

import copy
from pathlib import Path

import yaml

PROJECT_DIR = Path(__file__).resolve().parents[2]
SCHEMA = PROJECT_DIR / "schemas" / "config.schema.yaml"
ID_PATTERN = r"[A-Za-z0-9][A-Za-z0-9_-]*"


class ConfigError(ValueError):
    """A configuration problem; the message names the file and the key."""


def validate_config(config: dict, source: str = "config") -> dict:
    """Validate against schemas/config.schema.yaml and fill defaults; returns a new dict."""
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    config = copy.deepcopy(config)
    try:
        validate(config, str(SCHEMA), set_default=True)
    except WorkflowError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    return config


def load_config(path: str | Path) -> dict:
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read config ({exc})") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: the config must be a mapping of keys")
    return validate_config(data, source=str(path))


def resolve(path: str | Path) -> Path:
    """A config resource (layout, capture script, viseme map): relative paths are looked up in
    the working directory first, then in the project directory that ships config/."""
    path = Path(path)
    if path.is_absolute() or path.exists():
        return path
    return PROJECT_DIR / path
