"""Whether a sweep item's row is committed, so that scripts/field_queue.sh skips it on a re-planned folder.

    committed_row.py MANIFEST INDEX KEPT_DIR [--maps]

Exit 0 when a rows file KEPT_DIR/field_*.csv (as `usc sweep collect` writes them) holds a row with the item's id
(and, with --maps, one whose gradient_mse is filled: the item's cost maps landed too), 1 when none does.
"""
import csv
import glob
import json
import os
import sys


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--maps"):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    manifest, index, kept = argv[0], int(argv[1]), argv[2]
    with open(manifest) as f:
        item_id = json.load(f)["items"][index]["id"]
    for path in sorted(glob.glob(os.path.join(kept, "field_*.csv"))):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("id") == item_id and (len(argv) == 3 or row.get("gradient_mse")):
                    return 0
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
