#!/usr/bin/env bash
# The documentation holds together (CTest label unit): README.md is a front page of at most 250 lines,
# every page of docs/ is linked from README.md, and every relative link or image in README.md and docs/*.md
# names a file or directory of the source tree (anchors and web addresses are not checked).
# usage: docs_test.sh [source dir]   (default: the tree this script is in)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="${1:-$(cd "$here/../.." && pwd)}"
/usr/bin/python3 - "$root" <<'PY'
import os, re, sys
root = sys.argv[1]
readme = os.path.join(root, "README.md")
docs = os.path.join(root, "docs")
problems = []
lines = open(readme, encoding="utf-8").read().splitlines()
if len(lines) > 250:
    problems.append(f"README.md has {len(lines)} lines (at most 250)")
pages = sorted(p for p in os.listdir(docs) if p.endswith(".md")) if os.path.isdir(docs) else []
if not pages:
    problems.append("docs/ has no pages")
link = re.compile(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)|<img[^>]*\bsrc=\"([^\"]+)\"")
def targets(path):
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks hold commands, not links
    for m in link.finditer(text):
        t = m.group(1) or m.group(2)
        if re.match(r"[a-z]+:", t) or t.startswith("#"):
            continue
        yield t.split("#")[0]
readme_links = set()
for src in [readme] + [os.path.join(docs, p) for p in pages]:
    for t in targets(src):
        full = os.path.normpath(os.path.join(os.path.dirname(src), t))
        if src == readme:
            readme_links.add(os.path.relpath(full, root))
        if not os.path.exists(full):
            problems.append(f"{os.path.relpath(src, root)}: link to '{t}' names no file")
for p in pages:
    if os.path.join("docs", p) not in readme_links:
        problems.append(f"docs/{p} is not linked from README.md")
for p in problems:
    print("FAIL:", p)
print(f"docs_test: README {len(lines)} lines, {len(pages)} docs pages, {len(problems)} problems")
sys.exit(1 if problems else 0)
PY
