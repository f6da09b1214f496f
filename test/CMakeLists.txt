# One executable per topic, several cases each (CGAL translation units compile slowly).
function(mesh_gradation_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags ${ARGN})
  target_compile_definitions(${name} PRIVATE MESH_GRADATION_DATA_DIR="${MESH_GRADATION_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  add_test(NAME ${name} COMMAND ${name})
  set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_TEST_TARGETS ${name})
endfunction()

mesh_gradation_test(test_size_field)
mesh_gradation_test(test_mesh_types)
mesh_gradation_test(test_metric_kernel)
mesh_gradation_test(test_metric_field)
mesh_gradation_test(test_seed_examples)
mesh_gradation_test(test_gradation_laws)
find_package(Threads REQUIRED)
# The graded fields, and Mesh_3 meshing with them, sequential and parallel:
# three translation units (in one they took 5.3 GB to compile, and the two
# Mesh_3 cases together 4.1 GB).
mesh_gradation_test(test_sizing_fields Threads::Threads)
mesh_gradation_test(test_sizing_fields_mesh_3 Threads::Threads)
if(TARGET CGAL::TBB_support)
  add_executable(test_sizing_fields_mesh_3_parallel test_sizing_fields_mesh_3.cpp)
  target_link_libraries(test_sizing_fields_mesh_3_parallel PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags
                                                                   Threads::Threads CGAL::TBB_support)
  target_compile_definitions(test_sizing_fields_mesh_3_parallel PRIVATE MESH_GRADATION_TEST_PARALLEL_MESH_3
                                                                        MESH_GRADATION_DATA_DIR="${MESH_GRADATION_DATA_DIR}")
  add_test(NAME test_sizing_fields_mesh_3_parallel COMMAND test_sizing_fields_mesh_3_parallel)
  set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_TEST_TARGETS test_sizing_fields_mesh_3_parallel)
  # The parallel traversal (CGAL::Parallel_tag) needs TBB.
  mesh_gradation_test(test_parallel CGAL::TBB_support)
endif()

# Medit and VTU files, and the command-line tool run on test/data (when the examples are built).
mesh_gradation_test(test_io)
target_compile_definitions(test_io PRIVATE MESH_GRADATION_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                           MESH_GRADATION_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_io_output")
if(MESH_GRADATION_BUILD_EXAMPLES)
  # The target is defined later (examples/), which add_dependencies and $<TARGET_FILE> allow.
  target_compile_definitions(test_io PRIVATE MESH_GRADATION_TOOL="$<TARGET_FILE:mesh_gradation>")
  add_dependencies(test_io mesh_gradation)
endif()
mesh_gradation_test(test_robustness)
