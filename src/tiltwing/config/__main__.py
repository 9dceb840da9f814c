"""python -m tiltwing.config docs/configuration.md: regenerate the field reference of that page."""

import sys

from .reference import update_reference_doc

if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m tiltwing.config docs/configuration.md")
    print("updated" if update_reference_doc(sys.argv[1]) else "up to date")
