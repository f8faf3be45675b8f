# gdb_test's subject: lesson 1 compiled again, for the debugger. draw<> and the shader are
# templates instantiated in main.cpp's translation unit, so -O0 -g on this one target makes
# the whole fragment path steppable (locals intact) even when the library itself is Release.
if(TARGET gdb_test)
  add_executable(gdb_subject ${PROJECT_SOURCE_DIR}/examples/01_hello_texture/main.cpp)
  target_include_directories(gdb_subject PRIVATE ${PROJECT_SOURCE_DIR}/examples/01_hello_texture)
  target_link_libraries(gdb_subject PRIVATE glass::glass glass_flags)
  target_compile_definitions(gdb_subject PRIVATE GLASS_IMAGES_DIR="${PROJECT_SOURCE_DIR}/images")
  target_compile_options(gdb_subject PRIVATE -O0 -g)  # after the build type's flags: these win

  add_dependencies(gdb_test gdb_subject)
  # -g on the test too: it asks gdb to print its own globals to check the printers' format.
  target_compile_options(gdb_test PRIVATE -g)
  target_compile_definitions(gdb_test PRIVATE GDB_SUBJECT="$<TARGET_FILE:gdb_subject>"
                             GLASS_GDB_PRINTERS="${PROJECT_SOURCE_DIR}/tools/gdb/glass_printers.py")
endif()
