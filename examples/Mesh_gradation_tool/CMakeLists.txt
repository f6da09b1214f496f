# The command-line tool: grades a Medit .sol on its .mesh (mesh_gradation --help).
# An application rather than an example, installed in bin/.
add_executable(mesh_gradation mesh_gradation_tool.cpp)
target_link_libraries(mesh_gradation PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)
install(TARGETS mesh_gradation RUNTIME DESTINATION bin)
if(BUILD_TESTING)
  set(data ${MESH_GRADATION_TEST_DATA_DIR})
  add_test(NAME tool_help COMMAND mesh_gradation --help)
  set_tests_properties(tool_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: mesh_gradation")
  add_test(NAME tool_report COMMAND mesh_gradation ${data}/cube.mesh ${data}/cube_metric.sol
                                    --gradation-ratio 2 --report-only)
  set_tests_properties(tool_report PROPERTIES PASS_REGULAR_EXPRESSION "modified vertices +[1-9]")
  # Bad input: non-zero exit and one line naming the file and the line.
  add_test(NAME tool_bad_input COMMAND mesh_gradation ${data}/square.mesh ${data}/square_not_positive.sol
                                       --report-only)
  set_tests_properties(tool_bad_input PROPERTIES WILL_FAIL TRUE)
  add_test(NAME tool_bad_input_message COMMAND mesh_gradation ${data}/square.mesh
                                               ${data}/square_not_positive.sol --report-only)
  set_tests_properties(tool_bad_input_message PROPERTIES
    PASS_REGULAR_EXPRESSION "square_not_positive.sol:9: the tensor of vertex 4 of 9 is not positive definite")
endif()
