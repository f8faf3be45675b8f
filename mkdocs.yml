# The documentation site (docs/), built by Debian's mkdocs 1.4: mkdocs build --strict.
# The test suite builds it too (tests/CMakeLists.txt, Docs.*): with --strict, a link to a page
# or a file that does not exist under docs/ fails the build (mkdocs 1.4 does not check anchors).
site_name: Glass
site_description: A see-through software rasterizer for teaching interactive computer graphics
docs_dir: docs
site_dir: site
theme:
  name: mkdocs
nav:
  - Home: index.md
  - glass view: glass-view.md
markdown_extensions:
  - tables
  - toc:
      permalink: true
