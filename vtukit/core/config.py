"""Load and validate the study configuration outside Snakemake (the CLI and tests use this;
the Snakefile validates with the same schema through snakemake.utils.validate)."""

from __future__ import annotations

import copy
import functools
from pathlib import Path
from typing import Any

from vtukit.core.yamlio import read_yaml

PROJECT_DIR = Path(__file__).resolve().parents[2]
SCHEMA = PROJECT_DIR / "schemas" / "config.schema.yaml"
PARTICIPANT_SCHEMA = PROJECT_DIR / "schemas" / "participant.schema.yaml"
ID_PATTERN = r"[A-Za-z0-9][A-Za-z0-9_-]*"


class ConfigError(ValueError):
    """A configuration problem; the message names the file and the key."""


def validate_config(config: dict, source: str = "config") -> dict:
    """Validate against schemas/config.schema.yaml and fill defaults; returns a new dict.
    A ConfigError lists each problem in a line or two: the key, what is wrong, what is allowed."""
    from snakemake.utils import validate

    config = copy.deepcopy(config)
    problems = schema_problems(config, _schema())
    if problems:
        raise ConfigError(f"{source}: invalid config\n  " + "\n  ".join(problems))
    validate(config, str(SCHEMA), set_default=True)  # cannot fail now: only fills defaults
    return config


MAX_PROBLEMS = 10


def schema_problems(data: Any, schema: dict) -> list[str]:
    """Short messages of every schema violation (at most MAX_PROBLEMS, then a count)."""
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: [str(p) for p in e.absolute_path])
    lines = [_problem(error) for error in errors[:MAX_PROBLEMS]]
    if len(errors) > MAX_PROBLEMS:
        lines.append(f"... and {len(errors) - MAX_PROBLEMS} more")
    return lines


def _problem(error) -> str:
    key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    schema = error.schema if isinstance(error.schema, dict) else {}
    if error.validator == "additionalProperties":
        allowed = ", ".join(sorted(schema.get("properties", {}))) or "none"
        unknown = sorted(set(error.instance) - set(schema.get("properties", {})))
        where = f"{key}: " if error.absolute_path else ""
        return f"{where}unknown key(s) {', '.join(map(repr, unknown))}; allowed: {allowed}"
    if error.validator == "enum":
        allowed = ", ".join(map(str, error.validator_value))
        return f"{key}: {error.instance!r} is not allowed; allowed: {allowed}"
    if error.validator == "oneOf":
        options = "; or ".join(_describe(option) for option in error.validator_value)
        return f"{key}: {error.instance!r} is not allowed; allowed: {options}"
    described = f" - {schema['description']}" if "description" in schema else ""
    return f"{key}: {error.message}{described}"[:300]


def _describe(schema: dict) -> str:
    if "enum" in schema:
        return ", ".join(map(str, schema["enum"]))
    items, names = schema.get("items", {}), schema.get("propertyNames", {})
    if schema.get("type") == "array" and "enum" in items:
        return f"a list of {', '.join(map(str, items['enum']))}"
    if schema.get("type") == "object" and "enum" in names:
        return f"a mapping {{{' | '.join(map(str, names['enum']))}: ...}}"
    bounds = [f"{k} {schema[k]}" for k in ("minimum", "maximum", "exclusiveMinimum") if k in schema]
    return " ".join([schema.get("type", "a value"), *bounds])


def load_config(path: str | Path) -> dict:
    path = Path(path)
    data = read_yaml(path, ConfigError)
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


def load_participant(path: str | Path | None) -> dict:
    """A participant.yaml, validated against schemas/participant.schema.yaml ({} when the path is
    None or the file does not exist: the file is optional)."""
    if path is None or not Path(path).is_file():
        return {}
    data = read_yaml(path, ConfigError)
    if data is None:
        return {}
    problems = schema_problems(data, read_yaml(PARTICIPANT_SCHEMA))
    if problems:
        raise ConfigError(f"{path}: invalid participant.yaml\n  " + "\n  ".join(problems))
    return data


@functools.cache
def _schema() -> dict:
    return read_yaml(SCHEMA)


def schema_default(key: str) -> Any:
    """The schema's default of a top-level config key (the one place defaults are written)."""
    return copy.deepcopy(_schema()["properties"][key]["default"])


def section_defaults(section: str) -> dict[str, Any]:
    """{key: default} of a config section's keys, as schemas/config.schema.yaml gives them."""
    keys = _schema()["properties"][section]["properties"]
    return {k: copy.deepcopy(v["default"]) for k, v in keys.items() if "default" in v}


def camera_folders(config: dict) -> dict[str, str]:
    """{role: folder} of the study's cameras (config `cameras`): the list form names each folder
    after its role, the mapping form names them as given. Folders must be unique."""
    cameras = config.get("cameras", schema_default("cameras"))
    folders = dict(cameras) if isinstance(cameras, dict) else {c: c for c in cameras}
    if len(set(folders.values())) != len(folders):
        raise ConfigError(f"config cameras: two roles share one folder ({folders})")
    return {str(role): str(folder) for role, folder in folders.items()}


def stereo_pairs(config: dict) -> list[tuple[str, str]]:
    """(front folder, side folder) for every other camera: the pairs rule stereo calibrates
    (none without a front camera)."""
    folders = camera_folders(config)
    if "front" not in folders:
        return []
    return [(folders["front"], folder) for role, folder in folders.items() if role != "front"]


def camera_role(config: dict, folder: str) -> str:
    """The role (front, left, right) of the camera whose folder is `folder`."""
    roles = {f: r for r, f in camera_folders(config).items()}
    if folder not in roles:
        raise ConfigError(f"config cameras: no camera has the folder {folder!r} ({sorted(roles)})")
    return roles[folder]


def section_settings(config: dict, section: str) -> dict[str, Any]:
    """A config section with the schema's defaults under what the config gives."""
    return {**section_defaults(section), **(config.get(section) or {})}
