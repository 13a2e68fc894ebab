"""Send a job's output and errors to its Snakemake log file, with a clear last line on failure."""

from __future__ import annotations

import logging
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path


@contextmanager
def job_log(path: str | Path) -> Iterator[logging.Logger]:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as handle, redirect_stdout(handle), redirect_stderr(handle):
        logger = logging.getLogger("vtukit")
        handler = logging.StreamHandler(handle)
        handler.setFormatter(logging.Formatter("%(levelname)s %(message)s"))
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
        try:
            yield logger
        except Exception as exc:
            traceback.print_exc(file=handle)
            print(f"ERROR: {exc}", file=sys.__stderr__)
            raise
        finally:
            logger.removeHandler(handler)
