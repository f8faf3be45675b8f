# The documentation site (docs/), built by Debian's mkdocs 1.4: mkdocs build --strict.
# The test suite builds it too (tests/CMakeLists.txt, Docs.*): with --strict, a link to a page
# or a file that does not exist under docs/ fails the build (mkdocs 1.4 does not check anchors).
# docs/images/golden and docs/images/readme are symlinks to the repository's images/golden and
# images/readme: mkdocs follows them, so the pages show the pictures the tests and lessons write.
# docs/course is a symlink to course/: each assignment's handout is a page of the site, with its
# pictures, as the students' folder has it.
site_name: Glass
site_description: A see-through software rasterizer for teaching interactive computer graphics
docs_dir: docs
site_dir: site
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Lessons: lessons.md
  - The pipeline:
      - The pipeline, stage by stage: pipeline.md
      - Textures, geometry, shading and scenes: library.md
      - Seeing inside a pixel: debugging.md
      - glass view: glass-view.md
  - Reference:
      - Reference: reference.md
      - Bad input: bad-input.md
      - Hard cases, by name: hard-cases.md
      - Layout: layout.md
  - For instructors:
      - For instructors: instructors.md
      - The course kit: course/README.md
      - "1: Edge functions and the top-left rule": course/01_coverage/handout.md
      - "2: Perspective-correct interpolation": course/02_perspective/handout.md
      - "3: Texture sampling": course/03_sampling/handout.md
      - "4: Mipmaps": course/04_mipmaps/handout.md
      - "5: Lighting a fragment": course/05_lighting/handout.md
      - "6: The tangent frame and normal mapping": course/06_tangent_space/handout.md
  - Speed and accuracy: speed.md
markdown_extensions:
  - tables
  - toc:
      permalink: true
