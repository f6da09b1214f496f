# One executable per topic, several cases each (CGAL translation units compile slowly).
function(mesh_gradation_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags ${ARGN})
  target_compile_definitions(${name} PRIVATE MESH_GRADATION_DATA_DIR="${MESH_GRADATION_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

mesh_gradation_test(test_size_field)
mesh_gradation_test(test_mesh_types)
mesh_gradation_test(test_metric_kernel)
mesh_gradation_test(test_metric_field)
mesh_gradation_test(test_seed_examples)
