# Benchmarks: built with the project's own flags (-Wall -Wextra, -Werror with
# MESH_GRADATION_WARNINGS_AS_ERRORS). Not run by ctest; see benchmark/README.md.
# compare_versions/ is built by its own script: it compiles two versions of the
# headers, this checkout's and an older one's, into one program.
add_executable(bench_size_field bench_size_field.cpp)
target_include_directories(bench_size_field PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_size_field PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

add_executable(bench_metric_field bench_metric_field.cpp)
target_include_directories(bench_metric_field PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_metric_field PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

add_executable(bench_eigensolver bench_eigensolver.cpp)
target_link_libraries(bench_eigensolver PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

add_executable(bench_local_regrading bench_local_regrading.cpp)
target_include_directories(bench_local_regrading PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_local_regrading PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

add_executable(bench_sizing_field bench_sizing_field.cpp)
target_include_directories(bench_sizing_field PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_sizing_field PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

add_executable(bench_baselines bench_baselines.cpp)
target_include_directories(bench_baselines PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_baselines PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags)

# The general traversal of tensor fields, on cubes, Delaunay and Mesh_3 meshes (TBB for --threads > 1).
add_executable(bench_traversal bench_traversal.cpp)
target_include_directories(bench_traversal PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
target_link_libraries(bench_traversal PRIVATE CGAL::Mesh_gradation $<TARGET_NAME_IF_EXISTS:CGAL::TBB_support> mesh_gradation_project_flags)

# The parallel traversal against the serial one (needs TBB).
if(TARGET CGAL::TBB_support)
  add_executable(bench_parallel bench_parallel.cpp)
  target_include_directories(bench_parallel PRIVATE ${MESH_GRADATION_EXAMPLES_DIR})
  target_link_libraries(bench_parallel PRIVATE CGAL::Mesh_gradation CGAL::TBB_support mesh_gradation_project_flags)
endif()

# What a second core gives on this machine, for arithmetic and for memory (no CGAL).
add_executable(bench_machine bench_machine.cpp)
target_link_libraries(bench_machine PRIVATE mesh_gradation_project_flags)
find_package(Threads REQUIRED)
target_link_libraries(bench_machine PRIVATE Threads::Threads)

# Distributed grading under MPI (run_distributed_benchmark.sh runs it with 1, 2 and 4 processes).
if(MESH_GRADATION_WITH_MPI)
  add_executable(bench_distributed bench_distributed.cpp)
  target_link_libraries(bench_distributed PRIVATE CGAL::Mesh_gradation MPI::MPI_CXX Boost::mpi
                                                  mesh_gradation_project_flags)
endif()

# The figures of benchmark/README.md are measured with large arrays on huge pages, the documented
# opt-in (internal/Large_vector.h): on a machine whose page faults are slow it decides the time of
# a first call.
foreach(program IN ITEMS bench_size_field bench_metric_field bench_local_regrading bench_sizing_field
                         bench_baselines bench_traversal bench_parallel bench_distributed)
  if(TARGET ${program})
    target_compile_definitions(${program} PRIVATE CGAL_MESH_GRADATION_USE_HUGE_PAGES)
  endif()
endforeach()
