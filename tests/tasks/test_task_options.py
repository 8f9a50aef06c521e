"""Every option of every load case does something: a ``Config`` field that no task code reads
would be accepted by ``tasks.load`` and silently ignored (a study sweeping it would report a
flat response)."""

import dataclasses
import importlib
import re
from pathlib import Path

import pytest

from hbm_mujoco.tasks import TASKS

TASK_SOURCES = Path(__file__).resolve().parents[2] / "tasks"


@pytest.mark.parametrize("task", TASKS)
def test_every_config_field_is_read_by_the_task_code(task):
    config = importlib.import_module(f"tasks.{task}").Config
    code = "\n".join(p.read_text() for p in TASK_SOURCES.glob("*.py"))
    unread = [f.name for f in dataclasses.fields(config) if not re.search(rf"\.{f.name}\b", code)]
    assert not unread, f"{task}: Config fields that no code in tasks/ reads: {unread}"
