# Every example is built and run by CTest.
function(mesh_gradation_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)
  if(BUILD_TESTING)
    add_test(NAME example_${name} COMMAND ${name} ${ARGN})
  endif()
endfunction()

mesh_gradation_example(grade_size_field_2 1.5 20000)
mesh_gradation_example(user_mesh_type)
mesh_gradation_example(seed_example_1 20)
mesh_gradation_example(compare_gradation_laws)
mesh_gradation_example(mesh_3_graded_sizing ${MESH_GRADATION_DATA_DIR}/elephant.off)
