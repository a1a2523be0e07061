"""Removes timing fields (keys ending in 'seconds') from a JSON file in place, keeping its byte layout otherwise.

Used by scripts/snapshot_outputs.sh to compare outputs of builds whose compare/fuzz JSON still carries timing."""
import re
import sys

path = sys.argv[1]
try:
    text = open(path, encoding="utf-8").read()
except FileNotFoundError:
    sys.exit(0)
text = re.sub(r',"[a-z_]*seconds":-?[0-9.eE+-]+', "", text)
text = re.sub(r'"[a-z_]*seconds":-?[0-9.eE+-]+,', "", text)
open(path, "w", encoding="utf-8").write(text)
