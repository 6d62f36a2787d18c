"""A strict HTML well-formedness check shared by the report tests."""

from __future__ import annotations

from html.parser import HTMLParser


class StrictHTML(HTMLParser):
    """Checks that every non-void element is closed, in order; ``errors`` lists what is not."""

    VOID = frozenset({"meta", "img", "br", "hr", "link", "input"})

    def __init__(self):
        super().__init__()
        self.stack: list[str] = []
        self.errors: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unexpected </{tag}> with open {self.stack[-3:]}")
        else:
            self.stack.pop()
