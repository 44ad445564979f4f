"""The sweep-reading scripts' output: a Markdown report printed, and written whole to --out if given."""
import os


def emit(text, out=None):
    """Prints `text`; with `out`, writes it to a temporary file first and renames it, so no half-written report."""
    if out:
        with open(out + ".tmp", "w") as f:
            f.write(text)
        os.replace(out + ".tmp", out)
    print(text, end="")
