# One executable per topic, several cases each (CGAL translation units compile slowly).
function(mesh_gradation_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags ${ARGN})
  target_compile_definitions(${name} PRIVATE MESH_GRADATION_DATA_DIR="${MESH_GRADATION_DATA_DIR}")
  # ${PROJECT_SOURCE_DIR}/test: the fuzz targets' invariant checks ("fuzz/invariant_checks.h").
  target_include_directories(${name} PRIVATE ${MESH_GRADATION_EXAMPLES_DIR} ${PROJECT_SOURCE_DIR}/test)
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

# Medit and VTU files, and the command-line tool run on data/ (when the examples are built).
mesh_gradation_test(test_io)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/examples/Mesh_gradation_tool) # medit_measures.h
target_compile_definitions(test_io PRIVATE MESH_GRADATION_TEST_DATA_DIR="${MESH_GRADATION_TEST_DATA_DIR}"
                                           MESH_GRADATION_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_io_output")
if(MESH_GRADATION_BUILD_EXAMPLES)
  # The target is defined later (examples/Mesh_gradation_tool/), which add_dependencies and $<TARGET_FILE> allow.
  target_compile_definitions(test_io PRIVATE MESH_GRADATION_TOOL="$<TARGET_FILE:mesh_gradation>")
  add_dependencies(test_io mesh_gradation)
endif()
mesh_gradation_test(test_robustness)

# Distributed grading, under mpiexec with 1 to 4 processes (oversubscribed on a 2-core machine).
if(MESH_GRADATION_WITH_MPI)
  add_executable(test_distributed test_distributed.cpp)
  target_link_libraries(test_distributed PRIVATE CGAL::Mesh_gradation mesh_gradation_project_flags MPI::MPI_CXX
                                                 Boost::mpi Boost::serialization)
  target_include_directories(test_distributed PRIVATE ${MESH_GRADATION_EXAMPLES_DIR} ${PROJECT_SOURCE_DIR}/test)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(test_distributed PRIVATE CGAL::TBB_support)
  endif()
  set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_TEST_TARGETS test_distributed)
  foreach(processes 1 2 3 4)
    add_test(NAME test_distributed_${processes}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${processes} ${MESH_GRADATION_MPIEXEC_FLAGS}
                     $<TARGET_FILE:test_distributed> ${MPIEXEC_POSTFLAGS})
    # LeakSanitizer (CI's sanitizer pass): Open MPI's own allocations at start-up are never freed;
    # they are told apart by the libraries on their stacks, which the fast unwinder cannot read
    # through Open MPI's plugins.
    # A process that failed alone would leave the others waiting: the timeout ends such a run.
    set_tests_properties(test_distributed_${processes} PROPERTIES PROCESSORS ${processes} TIMEOUT 900 ENVIRONMENT
      "${MESH_GRADATION_MPIEXEC_ENVIRONMENT};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_open_mpi.supp;ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0")
  endforeach()
endif()

# The .vtu files that test_io writes, opened by VTK's own reader (Debian: python3-vtk9)
# and compared with the package's values that test_io writes beside them.
find_program(MESH_GRADATION_PYTHON3 NAMES python3)
set(MESH_GRADATION_VTK_PYTHON "")
foreach(candidate IN ITEMS ${MESH_GRADATION_PYTHON3} /usr/bin/python3)
  if(NOT MESH_GRADATION_VTK_PYTHON AND EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import vtkmodules.vtkIOXML"
                    RESULT_VARIABLE no_vtk OUTPUT_QUIET ERROR_QUIET)
    if(no_vtk EQUAL 0)
      set(MESH_GRADATION_VTK_PYTHON "${candidate}")
    endif()
  endif()
endforeach()
# The .pvtu of the example distributed_grading (3 processes, the 6 tetrahedra of data/cube.mesh),
# opened as one dataset by VTK's parallel reader, as ParaView does.
if(MESH_GRADATION_VTK_PYTHON AND MESH_GRADATION_WITH_MPI AND MESH_GRADATION_BUILD_EXAMPLES)
  add_test(NAME pvtu_read_by_vtk COMMAND ${MESH_GRADATION_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pvtu.py
                                         ${PROJECT_BINARY_DIR}/examples/Mesh_gradation/distributed_cube.pvtu 6 3)
  set_tests_properties(pvtu_read_by_vtk PROPERTIES FIXTURES_REQUIRED distributed_pvtu LABELS example)
endif()
if(MESH_GRADATION_VTK_PYTHON)
  message(STATUS "Mesh_gradation: VTK's Python reader found (${MESH_GRADATION_VTK_PYTHON}), test vtu_read_by_vtk enabled")
  if(MESH_GRADATION_BUILD_EXAMPLES)
    set(vtu_files 7) # 5 from the writers, 2 from the tool
  else()
    set(vtu_files 5)
  endif()
  set_tests_properties(test_io PROPERTIES FIXTURES_SETUP vtu_files)
  add_test(NAME vtu_read_by_vtk
           COMMAND ${MESH_GRADATION_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtu_files.py
                   ${CMAKE_CURRENT_BINARY_DIR}/test_io_output ${vtu_files})
  set_tests_properties(vtu_read_by_vtk PROPERTIES FIXTURES_REQUIRED vtu_files)
else()
  message(STATUS "Mesh_gradation: no python3 with VTK (apt-get install python3-vtk9), test vtu_read_by_vtk not run")
endif()

# The gmsh MSH writer, then gmsh as a client (examples/Mesh_gradation/gmsh_background_field.cpp): skipped when
# gmsh is not installed.
mesh_gradation_test(test_gmsh_msh)
target_compile_definitions(test_gmsh_msh PRIVATE MESH_GRADATION_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/test_gmsh_msh_output")
if(MESH_GRADATION_BUILD_EXAMPLES)
  add_test(NAME gmsh_pipeline COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:gmsh_background_field>
           -DGEO=${MESH_GRADATION_EXAMPLES_DIR}/gmsh_layer.geo -DWORK=${CMAKE_CURRENT_BINARY_DIR}/gmsh_pipeline
           -P ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_pipeline.cmake)
  set_tests_properties(gmsh_pipeline PROPERTIES SKIP_RETURN_CODE 77 LABELS example)
  set_property(GLOBAL APPEND PROPERTY MESH_GRADATION_RUN_EXAMPLES gmsh_background_field.cpp)
endif()
