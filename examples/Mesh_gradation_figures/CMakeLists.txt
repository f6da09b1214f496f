# The drawer of the manual's pictures of metric fields (doc/Mesh_gradation/fig/):
# `draw_metric_ellipses [output directory]` writes the SVG files; CTest runs it.
add_executable(draw_metric_ellipses draw_metric_ellipses.cpp)
target_link_libraries(draw_metric_ellipses PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)
if(BUILD_TESTING)
  add_test(NAME example_draw_metric_ellipses COMMAND draw_metric_ellipses ${CMAKE_CURRENT_BINARY_DIR}/fig)
  set_tests_properties(example_draw_metric_ellipses PROPERTIES LABELS example)
endif()
