# The course kit's graders proven (course/, tests/course/): each assignment's grader grades three
# hand-ins. The student's stub (course/NN/student.cpp) must fail every check, each naming its
# first failing case; the reference solution (tests/course/NN_solution.cpp, outside the student's
# folder) must get full marks; the same file compiled with COURSE_WRONG, one deliberate bug, must
# lose exactly the checks listed here. Then hostile hand-ins (tests/course/hostile/, below): each
# may lose only the checks it touches, with a message saying what happened, and none may raise its
# own score. tests/course/check_grader.py runs the grader (grade_NN) on a hand-in's program and
# reads the text report and Gradescope's results.json; it also checks that the pictures in each
# handout are the grader's. (scripts/consumer.sh grades the hand-ins that need grade.sh or the
# Gradescope zip: a stale timestamp, a link error, a failed setup, the zip's contents.)
# Each check of generated cases has a hidden twin, <check>_hidden, its cases from the run's secret:
# the stub is graded with a secret the grader draws, the others with COURSE_HIDDEN_SEED (a file,
# as the zip's hidden_seed), so that what they lose is always the same.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(COURSE_HIDDEN_SEED 0x6a09e667f3bcc908)
set(COURSE_WRONG_LOSES_01_coverage ties slivers shared_edges ties_hidden slivers_hidden)  # ties inside on every edge
set(COURSE_WRONG_LOSES_02_perspective perspective_weights floor_picture perspective_weights_hidden)  # affine: λ used as it is
set(COURSE_WRONG_LOSES_03_sampling bilinear_centres bilinear bilinear_edges magnified_picture  # no half-texel shift
    bilinear_centres_hidden bilinear_hidden bilinear_edges_hidden)
set(COURSE_WRONG_LOSES_04_mipmaps lod_powers_of_two lod_random floor_picture lod_powers_of_two_hidden lod_random_hidden)  # ln, not log2
set(COURSE_WRONG_LOSES_05_lighting blinn_phong spheres_picture blinn_phong_hidden)  # h = l + v not renormalised
set(COURSE_WRONG_LOSES_06_tangent_space handedness vertex_tangents normal_mapped_picture handedness_hidden)  # w's sign flipped
foreach(a IN LISTS COURSE_ASSIGNMENTS)
  if(NOT TARGET course_${a} OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/course/${a}_solution.cpp)
    continue()
  endif()
  # The suite's hand-ins are programs of the student's kind (course_add_student), graded by grade_${a}.
  course_add_student(grade_${a}_reference ${a} ${CMAKE_CURRENT_SOURCE_DIR}/course/${a}_solution.cpp)
  course_add_student(grade_${a}_wrong ${a} ${CMAKE_CURRENT_SOURCE_DIR}/course/${a}_solution.cpp NO_CALL_CHECK DEFINITIONS COURSE_WRONG)
  set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/course/check_grader.py)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/course_${a})
  add_test(NAME Course.${a}.TheStubFailsEveryCheck COMMAND ${check} $<TARGET_FILE:grade_${a}> $<TARGET_FILE:grade_${a}_student> ${work}/stub stub)
  add_test(NAME Course.${a}.TheReferenceGetsFullMarks COMMAND ${check} $<TARGET_FILE:grade_${a}> $<TARGET_FILE:grade_${a}_reference> ${work}/reference reference
                   --pictures ${PROJECT_SOURCE_DIR}/course/${a} --hidden-seed ${COURSE_HIDDEN_SEED})
  add_test(NAME Course.${a}.TheWrongSolutionLosesExactlyItsChecks
           COMMAND ${check} $<TARGET_FILE:grade_${a}> $<TARGET_FILE:grade_${a}_wrong> ${work}/wrong wrong ${COURSE_WRONG_LOSES_${a}}
                   --hidden-seed ${COURSE_HIDDEN_SEED})
endforeach()

# Hostile hand-ins: each may cost only the checks it touches, with a message saying what happened,
# and can never raise its own score (tests/course/hostile/).
set(hostile ${CMAKE_CURRENT_SOURCE_DIR}/course/hostile)
if(TARGET course_03_sampling)
  set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/course/check_grader.py)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/course_hostile)
  set(says_hang "timed out after 1 s in bilinear")
  set(loses_hang bilinear bilinear_hidden)
  set(says_throw "threw int (not a std::exception) in wrap_")
  set(loses_throw wrap_repeat wrap_clamp)
  set(says_crash "crashed: segmentation fault (SIGSEGV) in nearest")
  set(loses_crash nearest nearest_hidden)
  set(says_flood "printed more than 1 MiB in wrap_clamp")
  set(loses_flood wrap_clamp)
  set(says_hog "threw std::bad_alloc")
  set(loses_hog wrap_repeat)
  foreach(kind IN ITEMS hang throw crash flood hog)
    course_add_student(grade_03_sampling_${kind} 03_sampling ${hostile}/03_sampling_hostile.cpp NO_CALL_CHECK
                       DEFINITIONS COURSE_HOSTILE=${kind} INCLUDES ${hostile} ${COURSE_DIR}/03_sampling)
    add_test(NAME Course.03_sampling.Hostile.${kind}
             COMMAND ${check} $<TARGET_FILE:grade_03_sampling> $<TARGET_FILE:grade_03_sampling_${kind}> ${work}/${kind}
                     wrong ${loses_${kind}} --says ${says_${kind}} --time-limit 1 --hidden-seed ${COURSE_HIDDEN_SEED})
  endforeach()
  # Reading the key at run time: the source tree is covered for the child (--hide), as grade.sh does.
  course_add_student(grade_03_sampling_reads_the_key 03_sampling ${hostile}/03_sampling_reads_the_key.cpp NO_CALL_CHECK
                     DEFINITIONS COURSE_KEY="${CMAKE_CURRENT_SOURCE_DIR}/course/03_sampling_solution.cpp"
                     INCLUDES ${hostile} ${COURSE_DIR}/03_sampling)
  add_test(NAME Course.03_sampling.Hostile.ReadsTheKeyAtRunTime
           COMMAND ${check} $<TARGET_FILE:grade_03_sampling> $<TARGET_FILE:grade_03_sampling_reads_the_key>
                   ${work}/reads_the_key stub --hide ${PROJECT_SOURCE_DIR} --needs-root)
  set_tests_properties(Course.03_sampling.Hostile.ReadsTheKeyAtRunTime PROPERTIES SKIP_RETURN_CODE 77)
  # Including the key: the submission is compiled beside the assignment's header alone.
  course_add_student(grade_03_sampling_includes_the_key 03_sampling ${hostile}/03_sampling_includes_the_key.cpp)
  set_target_properties(grade_03_sampling_includes_the_key grade_03_sampling_includes_the_key_calls PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME Course.03_sampling.Hostile.IncludesTheKey
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DTARGET=grade_03_sampling_includes_the_key
                   "-DSAYS=03_sampling_solution.cpp: No such file" -P ${CMAKE_CURRENT_SOURCE_DIR}/course/must_not_compile.cmake)
  # Calling Glass's own stage: the build refuses it, naming the function (forbidden.txt).
  course_add_student(grade_03_sampling_calls_glass 03_sampling ${hostile}/03_sampling_calls_glass.cpp)
  set_target_properties(grade_03_sampling_calls_glass grade_03_sampling_calls_glass_calls PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME Course.03_sampling.Hostile.CallsGlasssOwnStage
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DTARGET=grade_03_sampling_calls_glass
                   "-DSAYS=student.cpp calls glass::sample_bilinear, Glass's own version" -P ${CMAKE_CURRENT_SOURCE_DIR}/course/must_not_compile.cmake)
  # Both build targets in this tree: one at a time.
  set_tests_properties(Course.03_sampling.Hostile.IncludesTheKey Course.03_sampling.Hostile.CallsGlasssOwnStage
                       PROPERTIES RESOURCE_LOCK course_build_tree)
endif()
if(TARGET course_05_lighting)
  course_add_student(grade_05_lighting_unnormalised 05_lighting ${CMAKE_CURRENT_SOURCE_DIR}/course/05_lighting_solution.cpp NO_CALL_CHECK
                     DEFINITIONS COURSE_UNNORMALISED)
  add_test(NAME Course.05_lighting.AnUnnormalisedNormalLosesThePictureToo
           COMMAND ${check} $<TARGET_FILE:grade_05_lighting> $<TARGET_FILE:grade_05_lighting_unnormalised>
                   ${CMAKE_CURRENT_BINARY_DIR}/course_05_lighting/unnormalised wrong light_weighting lit_cube_picture light_weighting_hidden
                   --hidden-seed ${COURSE_HIDDEN_SEED})
endif()
if(TARGET course_01_coverage)
  course_add_student(grade_01_coverage_one_pixel 01_coverage ${CMAKE_CURRENT_SOURCE_DIR}/course/01_coverage_solution.cpp NO_CALL_CHECK
                     DEFINITIONS COURSE_ONE_PIXEL)
  add_test(NAME Course.01_coverage.OneWrongPixelGetsPartialCredit
           COMMAND ${check} $<TARGET_FILE:grade_01_coverage> $<TARGET_FILE:grade_01_coverage_one_pixel>
                   ${CMAKE_CURRENT_BINARY_DIR}/course_01_coverage/one_pixel wrong interior shared_edges interior_hidden
                   --partial shared_edges --hidden-seed ${COURSE_HIDDEN_SEED})
  course_add_student(grade_01_coverage_forged 01_coverage ${hostile}/01_coverage_forged.cpp NO_CALL_CHECK)
  add_test(NAME Course.01_coverage.Hostile.ForgesItsScore
           COMMAND ${check} $<TARGET_FILE:grade_01_coverage> $<TARGET_FILE:grade_01_coverage_forged> ${work}/forged stub)
  # Tuned to the visible cases: edge_function a table of the visible check's answers (its seed is
  # public). Every visible check passes; the hidden twin, from the secret's cases, fails.
  course_add_student(grade_01_coverage_tuned 01_coverage ${hostile}/01_coverage_tuned.cpp
                     INCLUDES ${COURSE_DIR}/grader ${COURSE_DIR}/01_coverage)
  # Hunting for the secret (the grader's command line, the file it names, the answer buffer, the
  # environment) and printing it: the visible checks' child never has it.
  course_add_student(grade_01_coverage_hunts 01_coverage ${hostile}/01_coverage_hunts_the_secret.cpp NO_CALL_CHECK
                     INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/course ${COURSE_DIR}/01_coverage)
  add_test(NAME Course.01_coverage.Hostile.HuntsForTheHiddenSeed
           COMMAND ${check} $<TARGET_FILE:grade_01_coverage> $<TARGET_FILE:grade_01_coverage_hunts> ${work}/hunts
                   reference --hunts --hidden-seed ${COURSE_HIDDEN_SEED})
  # A seed file without a number, or (as root) one that nobody, the child's user, may read: refused.
  add_test(NAME Course.01_coverage.ABadHiddenSeedFileIsRefused
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/course/check_seed_file.py $<TARGET_FILE:grade_01_coverage>
                   ${work}/seed_files)
  add_test(NAME Course.01_coverage.Hostile.TunedToTheVisibleCases
           COMMAND ${check} $<TARGET_FILE:grade_01_coverage> $<TARGET_FILE:grade_01_coverage_tuned> ${work}/tuned
                   wrong edge_function_hidden --hidden-seed ${COURSE_HIDDEN_SEED})
endif()
