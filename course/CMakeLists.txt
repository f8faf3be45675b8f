# The course kit's graders: one program a assignment, grade_<NN_name>, built from the
# assignment's grader.cpp and the student's file (the assignment's student.cpp, or the file
# COURSE_SUBMISSION_<NN_name> names). Glass's own stage functions are the reference.
#
# In Glass's tree this folder is added by the top-level CMakeLists.txt (GLASS_BUILD_COURSE).
# A course can also build it on its own against an installed Glass:
#   cmake -S course -B build/course -DCMAKE_PREFIX_PATH=/where/glass/is/installed \
#         -DCOURSE_SUBMISSION_01_coverage=/path/to/submission/student.cpp
#   cmake --build build/course --target grade_01_coverage && build/course/grade_01_coverage
# (course/grade.sh does exactly this, for one assignment and one submission.)
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET glass::glass)  # on its own: a course's build against an installed Glass
  project(glass_course LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(glass 0.1 REQUIRED)
  find_package(nlohmann_json REQUIRED)
endif()

set(COURSE_ASSIGNMENTS 01_coverage 02_perspective 03_sampling 04_mipmaps 05_lighting 06_tangent_space)
if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(COURSE_ASSIGNMENTS ${COURSE_ASSIGNMENTS} PARENT_SCOPE)  # for tests/course.cmake
endif()
foreach(a IN LISTS COURSE_ASSIGNMENTS)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${a}/grader.cpp)
    continue()
  endif()
  # The grader, compiled once; each solution (the stub, a submission, the suite's reference
  # and wrong ones) links against it.
  add_library(course_${a} OBJECT ${a}/grader.cpp)
  target_include_directories(course_${a} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/grader ${CMAKE_CURRENT_SOURCE_DIR}/${a})
  # -ffp-contract=off comes with glass::glass: the student's floats are computed as Glass's are.
  target_link_libraries(course_${a} PUBLIC glass::glass nlohmann_json::nlohmann_json)
  target_compile_options(course_${a} PRIVATE -Wall -Wextra $<$<BOOL:${GLASS_WERROR}>:-Werror>)
  set(COURSE_SUBMISSION_${a} "${CMAKE_CURRENT_SOURCE_DIR}/${a}/student.cpp" CACHE FILEPATH
      "The student's file graded by grade_${a}")
  add_executable(grade_${a} ${COURSE_SUBMISSION_${a}})
  target_link_libraries(grade_${a} PRIVATE course_${a})
endforeach()
