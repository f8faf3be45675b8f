#!/bin/sh
# Docs.ABrokenLinkFailsTheBuild: docs/ copied, one link to a page that does not exist added to
# its index, built with mkdocs --strict: the build must fail and name the missing page.
#   sh docs_broken_link.sh MKDOCS SOURCE_DIR WORK_DIR
set -eu
mkdocs=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cp -rL "$source/docs" "$work/docs"  # -L: docs/images/* and docs/course are symlinks
printf '\n[a page that is not there](no-such-page.md)\n' >>"$work/docs/index.md"
sed "s|^docs_dir: .*|docs_dir: $work/docs|" "$source/mkdocs.yml" >"$work/mkdocs.yml"
if "$mkdocs" build --strict -f "$work/mkdocs.yml" -d "$work/site" >"$work/log" 2>&1; then
  echo "mkdocs --strict built a site with a broken link" >&2
  exit 1
fi
grep -q "no-such-page.md" "$work/log" || { echo "mkdocs failed without naming the broken link:" >&2; cat "$work/log" >&2; exit 1; }
echo "mkdocs --strict refused the broken link, as it should"
