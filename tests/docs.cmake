# The documentation site (docs/, mkdocs.yml), built by Debian's mkdocs in --strict mode, as a
# course would publish it: a link to a page or a file that does not exist fails the build.
# Docs.ABrokenLinkFailsTheBuild proves the check can fail: the same pages with one broken link
# must not build. scripts/setup.sh installs mkdocs; without it both tests fail and say so.
find_program(GLASS_MKDOCS mkdocs)
if(GLASS_MKDOCS)
  add_test(NAME Docs.TheSiteBuildsWithStrictLinks
           COMMAND ${GLASS_MKDOCS} build --strict --quiet -f ${PROJECT_SOURCE_DIR}/mkdocs.yml -d ${CMAKE_BINARY_DIR}/site)
  add_test(NAME Docs.ABrokenLinkFailsTheBuild
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_broken_link.sh ${GLASS_MKDOCS} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/docs_broken_link)
else()
  foreach(name IN ITEMS Docs.TheSiteBuildsWithStrictLinks Docs.ABrokenLinkFailsTheBuild)
    add_test(NAME ${name} COMMAND sh -c "echo 'mkdocs is not installed (Debian mkdocs; scripts/setup.sh installs it)' >&2; exit 1")
  endforeach()
endif()
