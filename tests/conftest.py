"""Test-wide settings.

Under CI (``CI`` set in the environment) hypothesis draws the same examples every run
(``derandomize``), so a submission's result does not depend on the luck of the draw; locally it
keeps exploring new examples.
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")
