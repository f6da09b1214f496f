# The examples the manual cites: each is built and run by CTest.
function(mesh_gradation_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)
  if(BUILD_TESTING)
    add_test(NAME example_${name} COMMAND ${name} ${ARGN})
    set_tests_properties(example_${name} PROPERTIES LABELS example)
    set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_RUN_EXAMPLES ${name}.cpp)
  endif()
endfunction()

mesh_gradation_example(grade_size_field_2 1.5 20000)
mesh_gradation_example(user_mesh_type)
mesh_gradation_example(seed_example_1 20)
if(BUILD_TESTING)
  # Natural mistakes on the demo's command line: the usage line on standard error, exit 2.
  set(bad_demo_arguments "abc" "0" "-5" "201" "30 --write-file" "30 30")
  set(index 0)
  foreach(arguments IN LISTS bad_demo_arguments)
    math(EXPR index "${index} + 1")
    add_test(NAME example_seed_example_1_bad_arguments_${index}
             COMMAND sh -c "\"$0\" ${arguments} 2>&1 >/dev/null | grep -q '^Usage: seed_example_1' && { \"$0\" ${arguments} >/dev/null 2>&1; test $? -eq 2; }"
                     $<TARGET_FILE:seed_example_1>)
    set_tests_properties(example_seed_example_1_bad_arguments_${index} PROPERTIES LABELS example)
  endforeach()
endif()
mesh_gradation_example(compare_gradation_laws)
mesh_gradation_example(mesh_3_graded_sizing ${MESH_GRADATION_DATA_DIR}/elephant.off)
# Run by the test gmsh_pipeline (test/), which needs gmsh.
add_executable(gmsh_background_field gmsh_background_field.cpp)
target_link_libraries(gmsh_background_field PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

# Distributed grading under MPI: 3 processes on the cube of test/data, one .vtu each and a .pvtu.
if(MESH_GRADATION_WITH_MPI)
  add_executable(distributed_grading distributed_grading.cpp)
  target_link_libraries(distributed_grading PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags MPI::MPI_CXX
                                                    Boost::mpi)
  if(BUILD_TESTING)
    add_test(NAME example_distributed_grading
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 ${MESH_GRADATION_MPIEXEC_FLAGS}
                     $<TARGET_FILE:distributed_grading> ${MESH_GRADATION_TEST_DATA_DIR}/cube.mesh
                     ${MESH_GRADATION_TEST_DATA_DIR}/cube_metric.sol -g 1.3 -o ${CMAKE_CURRENT_BINARY_DIR}/distributed_cube)
    set_tests_properties(example_distributed_grading PROPERTIES LABELS example PROCESSORS 3
      ENVIRONMENT "${MESH_GRADATION_MPIEXEC_ENVIRONMENT}"
      PASS_REGULAR_EXPRESSION "graded on 3 processes: [0-9]+ vertices.* bytes exchanged, converged")
    set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_RUN_EXAMPLES distributed_grading.cpp)
    # test/Mesh_gradation/CMakeLists.txt opens the .pvtu it writes with VTK's reader (test pvtu_read_by_vtk).
    set_tests_properties(example_distributed_grading PROPERTIES FIXTURES_SETUP distributed_pvtu)
  endif()
endif()

# Every example that the manual cites (the \example lines of
# doc/Mesh_gradation/examples.txt; doxygen refuses a citation of any other) must be
# built and run above, or, for a header, be included by one that is.
if(BUILD_TESTING AND EXISTS ${PROJECT_SOURCE_DIR}/doc/Mesh_gradation/examples.txt)
  get_property(run_examples GLOBAL PROPERTY MESH_GRADATION_RUN_EXAMPLES)
  if(NOT MESH_GRADATION_WITH_MPI)
    list(APPEND run_examples distributed_grading.cpp) # built and run where MPI is found (CI has it)
  endif()
  file(STRINGS ${PROJECT_SOURCE_DIR}/doc/Mesh_gradation/examples.txt cited REGEX "^\\\\example ")
  foreach(line IN LISTS cited)
    string(REGEX REPLACE "^\\\\example +Mesh_gradation/" "" cited_file "${line}")
    string(STRIP "${cited_file}" cited_file)
    set(run FALSE)
    if(cited_file IN_LIST run_examples)
      set(run TRUE)
    elseif(cited_file MATCHES "\\.h$")
      foreach(source IN LISTS run_examples)
        file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${source} text)
        string(FIND "${text}" "#include \"${cited_file}\"" at)
        if(at GREATER -1)
          set(run TRUE)
        endif()
      endforeach()
    endif()
    if(NOT run)
      message(FATAL_ERROR "doc/Mesh_gradation/examples.txt cites ${cited_file}, which no test builds and runs "
                          "(add it to examples/Mesh_gradation/CMakeLists.txt)")
    endif()
  endforeach()
endif()
