"""The report: its data (:mod:`.context`), HTML (:mod:`.render`) and PDF (:mod:`.pdf`)."""

from pathlib import Path

from aerorep.errors import AerorepError


def templates_dir() -> Path:
    """Where the templates are: inside the installed package, or the repository's ``templates/``."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "templates", here.parent.parent / "templates"):
        if (candidate / "report.html.j2").is_file():
            return candidate
    raise AerorepError("the report templates are missing from this installation "
                       f"(looked in {here / 'templates'} and {here.parent.parent / 'templates'})")
