"""The one exception type of a user's file refused: :class:`FileRefused`, whose message (one line)
names the file, the line, row or column, and the reason. A workflow step that ends with one
logs that line and no traceback (:mod:`fastcdpr.workflow.logs`; set ``FASTCDPR_TRACEBACK=1`` for it)."""


class FileRefused(ValueError):
    """A user's file that cannot be used; the message names the file, where and why."""
