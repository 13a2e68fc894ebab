"""The one YAML reader: duplicate keys refused, errors name the file and line."""

from __future__ import annotations

import pytest

from vtukit.core.yamlio import parse_yaml, read_yaml


def test_duplicate_key_is_refused_with_file_and_line(tmp_path):
    path = tmp_path / "participant.yaml"
    path.write_text("fps: 30\nhsv: {low: [90, 90, 40]}\nfps: 60\n")
    with pytest.raises(ValueError, match=r"participant\.yaml:\d+: .*duplicate key 'fps'"):
        read_yaml(path)


def test_syntax_error_names_the_line_and_the_error_type_is_the_callers(tmp_path):
    class MyError(Exception):
        pass

    path = tmp_path / "x.yaml"
    path.write_text("a: 1\nb: [1, 2\n")
    with pytest.raises(MyError, match=r"x\.yaml:\d+: invalid YAML"):
        read_yaml(path, MyError)
    with pytest.raises(MyError, match="cannot read"):
        read_yaml(tmp_path / "absent.yaml", MyError)


def test_plain_documents_load_as_safe_yaml():
    assert parse_yaml("a: [1, 2.5, x]\nb: {c: null}\n", "text") == {
        "a": [1, 2.5, "x"],
        "b": {"c": None},
    }
    with pytest.raises(ValueError, match="invalid YAML"):
        parse_yaml("!!python/object:os.system {}", "text")  # safe loading only
