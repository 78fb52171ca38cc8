"""Run the README's Python example (its first ```python block) in the current folder, as a user pasting it into
a script would, and print the fields of its flutter result ``res`` as one JSON object (tests/test_readme.py)."""

import json
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"

if __name__ == "__main__":
    code = re.search(r"```python\n(.*?)```", README.read_text(), re.S).group(1)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    res = namespace["res"]
    print(json.dumps({"nodal_diameter": int(res.nodal_diameter), "direction": res.direction,
                      "u_bar": float(res.u_bar)}))
